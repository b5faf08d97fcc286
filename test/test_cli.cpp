// nonobtuse-mesh as a user runs it: a run writes only what its options name
// (no picture in the working folder unless asked for), and a broken domain is
// refused with exit status 1, a message in the file's coordinates, and
// nothing written.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct Run {
  int status = -1;     ///< exit status
  std::string output;  ///< stdout and stderr together
};

/// Runs the program `exe` with `args` in folder `dir`.
Run run(const char* exe, const fs::path& dir, const std::string& args) {
  const std::string cmd = "cd '" + dir.string() + "' && '" + exe + "' " + args + " 2>&1";
  Run r;
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int w = ::pclose(p);
  r.status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  return r;
}

Run mesh(const fs::path& dir, const std::string& args) { return run(NONOBTUSE_MESH_EXE, dir, args); }
Run check(const fs::path& dir, const std::string& args) { return run(NONOBTUSE_CHECK_EXE, dir, args); }

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

/// A fresh folder holding only `domain.poly` with the given text.
fs::path folder_with(const std::string& name, const std::string& poly) {
  const fs::path dir = fs::temp_directory_path() / ("nonobtuse_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "domain.poly") << poly;
  return dir;
}

const char* const square = "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n";
const char* const bow_tie = "4 2 0 0\n1 0 0\n2 8 8\n3 8 0\n4 0 8\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n";

}  // namespace

TEST_CASE("nonobtuse-mesh: a run without output options writes nothing", "[cli]") {
  const fs::path dir = folder_with("nothing", square);
  const Run r = mesh(dir, "domain.poly");
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("checked exactly: no angle above 90"));
  CHECK(files_in(dir) == std::set<std::string>{"domain.poly"});  // no quadtree.svg
  fs::remove_all(dir);
}

TEST_CASE("nonobtuse-mesh: each output option writes its file and no other", "[cli]") {
  const fs::path dir = folder_with("named", square);
  const Run r = mesh(dir, "domain.poly --quiet --svg tree.svg -o mesh.eoff --stats s.json");
  CHECK(r.status == 0);
  CHECK(r.output.empty());  // --quiet
  CHECK(files_in(dir) == std::set<std::string>{"domain.poly", "tree.svg", "mesh.eoff", "s.json"});
  fs::remove_all(dir);
}

TEST_CASE("nonobtuse-mesh: a bow-tie is refused in file coordinates, exit 1, nothing written", "[cli]") {
  const fs::path dir = folder_with("bow_tie", bow_tie);
  const Run r = mesh(dir, "domain.poly --svg tree.svg -o mesh.eoff");
  CHECK(r.status == 1);
  CHECK(r.output ==
        "nonobtuse-mesh: domain.poly: ring 0 crosses itself: segment from vertex 1 (line 2) at (0, 0) to vertex 2 "
        "(line 3) at (8, 8) and segment from vertex 3 (line 4) at (8, 0) to vertex 4 (line 5) at (0, 8) cross at "
        "(4, 4)\n");
  CHECK(files_in(dir) == std::set<std::string>{"domain.poly"});
  fs::remove_all(dir);
}

TEST_CASE("nonobtuse-mesh: a bad option value and an unknown format exit 1 with the reason", "[cli]") {
  const fs::path dir = folder_with("options", square);
  Run r = mesh(dir, "domain.poly --precision many");
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::StartsWith("nonobtuse-mesh: --precision expects an integer, got 'many'"));
  r = mesh(dir, "domain.poly -o mesh.xyz");
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("unknown output format '.xyz' for mesh.xyz"));
  r = mesh(dir, "missing.poly");
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::StartsWith("nonobtuse-mesh: ") && Catch::Contains("missing.poly"));
  CHECK(files_in(dir) == std::set<std::string>{"domain.poly"});
  fs::remove_all(dir);
}

TEST_CASE("nonobtuse-check: 0 for a mesh that passes, 1 for one that fails, 2 when it cannot check", "[cli]") {
  const fs::path dir = folder_with("check", square);
  REQUIRE(mesh(dir, "domain.poly --quiet -o mesh.eoff").status == 0);
  Run r = check(dir, "mesh.eoff domain.poly");
  CHECK(r.status == 0);
  CHECK_THAT(r.output,
             Catch::StartsWith("OK mesh.eoff: ") && Catch::Contains("tiles the domain of domain.poly exactly"));
  // One obtuse triangle: (0,0), (1,0), (0.5,0.1) has a 157-degree angle.
  std::ofstream(dir / "obtuse.eoff") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0.5 0.1 0\n3 0 1 2\n";
  r = check(dir, "obtuse.eoff domain.poly");
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::StartsWith("FAIL obtuse.eoff: "));
  r = check(dir, "mesh.eoff domain.poly --precision x");
  CHECK(r.status == 2);
  CHECK(r.output == "nonobtuse-check: --precision expects an integer, got 'x'\n");
  r = check(dir, "mesh.eoff domain.poly --max-depth");
  CHECK(r.status == 2);
  CHECK(r.output == "nonobtuse-check: --max-depth needs a value\n");
  fs::remove_all(dir);
}
