// Replays, in the ordinary build, every input the fuzz targets (fuzz/) must
// survive: the seeds of fuzz/seeds/, and every finding saved in
// test/data/fuzz/<target>/ (a crash, hang, sanitizer report or wrong mesh
// that libFuzzer found, kept once fixed). Each goes through the same function
// as the fuzz target, so a finding that comes back fails here with its file.
#include "../fuzz/fuzz_targets.h"
#include "support/domain_table.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Target = std::string (*)(const std::uint8_t*, std::size_t);

std::string bytes_of(const fs::path& file) {
  std::ifstream is(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
}

/// Runs every file of the folders through `target`; returns how many there were.
std::size_t replay(Target target, const std::vector<fs::path>& folders) {
  std::size_t n = 0;
  for (const fs::path& dir : folders) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
      INFO(e.path().string());
      const std::string b = bytes_of(e.path());
      CHECK(target(reinterpret_cast<const std::uint8_t*>(b.data()), b.size()) == "");
      ++n;
    }
  }
  return n;
}

const fs::path source = NONOBTUSE_SOURCE_DIR;
const fs::path findings = fs::path(nonobtuse::test::test_data_dir()) / "fuzz";

}  // namespace

TEST_CASE("fuzz regressions: .poly reader and validation", "[io][fuzz]") {
  const fs::path domains = fs::path(nonobtuse::test::test_data_dir()) / "domains";
  CHECK(replay(nonobtuse_fuzz::read_poly_one, {domains, domains / "pslg", findings / "read_poly"}) >= 28);
}

TEST_CASE("fuzz regressions: WKT reader and validation", "[io][fuzz]") {
  CHECK(replay(nonobtuse_fuzz::read_wkt_one, {source / "fuzz" / "seeds" / "read_wkt", findings / "read_wkt"}) >= 4);
}

TEST_CASE("fuzz regressions: exact OFF reader and checker", "[io][fuzz]") {
  CHECK(replay(nonobtuse_fuzz::read_eoff_one, {source / "fuzz" / "seeds" / "read_eoff", findings / "read_eoff"}) >= 3);
}

TEST_CASE("fuzz regressions: the whole pipeline", "[mesh][fuzz]") {
  std::size_t n = replay(nonobtuse_fuzz::pipeline_one, {findings / "pipeline"});
  // The pipeline's seeds: small domains with the precision byte in front (0 = exact, 4 = 2^-7).
  for (const char* f : {"cgshop2025/ortho_10_d2723dcc.poly", "p2t_deadly_quad.poly", "cgal_lettre_A_2.poly"})
    for (const char byte : {char(0), char(4)}) {
      INFO(f << " with precision byte " << int(byte));
      const std::string b = byte + bytes_of(nonobtuse::test::domain_path(f));
      CHECK(nonobtuse_fuzz::pipeline_one(reinterpret_cast<const std::uint8_t*>(b.data()), b.size()) == "");
      ++n;
    }
  CHECK(n >= 6);
}

TEST_CASE("fuzz regressions: a finding is reported, not swallowed", "[io][fuzz]") {
  // The harness itself: an exception that is not a nonobtuse::Error is a finding.
  CHECK(nonobtuse_fuzz::guarded([]() -> std::string { throw std::logic_error("internal"); }) ==
        "an exception that is not a nonobtuse::Error: internal");
  CHECK(nonobtuse_fuzz::guarded([]() -> std::string { throw nonobtuse::Domain_error("bad ring"); }) == "");
  const std::string bow_tie = "4 2 0 0\n1 0 0\n2 8 8\n3 8 0\n4 0 8\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n";
  CHECK(nonobtuse_fuzz::read_poly_one(reinterpret_cast<const std::uint8_t*>(bow_tie.data()), bow_tie.size()) == "");
}
