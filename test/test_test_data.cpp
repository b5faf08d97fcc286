// Where the tests find their domains (support/domain_table.h): the default
// tests read only the repository's copy in test/data/, so a clone anywhere
// runs them; a missing optional (large, slow-only) domain fails the test that
// needs it with the file and the option named.
#include "support/domain_table.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using nonobtuse::test::domain_path;
using nonobtuse::test::Missing_test_data;

TEST_CASE("test data: every domain of the default tests is in the repository", "[io][data]") {
  const std::string bundled = nonobtuse::test::test_data_dir() + "/domains/";
  // An empty folder stands for "no shared folder beside the clone": nothing may come from there.
  const std::string nowhere = (fs::temp_directory_path() / "nonobtuse_no_shared_data").string();
  std::size_t fast = 0;
  for (const auto& d : nonobtuse::test::shared_polygon_domains()) {
    INFO(d.file);
    if (d.slow) {
      CHECK_FALSE(fs::exists(bundled + d.file));  // large files stay out of the repository
      continue;
    }
    CHECK(domain_path(d.file, nonobtuse::test::test_data_dir(), nowhere) == bundled + d.file);
    ++fast;
  }
  CHECK(fast == 20);
  for (const std::string& n : nonobtuse::test::cgshop2025_names())
    CHECK(fs::is_regular_file(bundled + "cgshop2025/" + n + ".poly"));
  CHECK(fs::is_regular_file(bundled + "SOURCES.md"));  // origins and licences travel with the files
}

TEST_CASE("test data: a domain in neither folder fails with both places and the option named", "[io][data]") {
  const std::string data = nonobtuse::test::test_data_dir();
  const std::string nowhere = "/nonexistent/nonobtuse-shared";
  CHECK_THROWS_AS(domain_path("p2t_debug2.poly", data, nowhere), Missing_test_data);
  CHECK_THROWS_WITH(domain_path("p2t_debug2.poly", data, nowhere),
                    Catch::StartsWith("test domain p2t_debug2.poly is missing: it is not in the repository (" + data +
                                      "/domains/p2t_debug2.poly) and the optional large domains are not at "
                                      "/nonexistent/nonobtuse-shared/domains/p2t_debug2.poly") &&
                        Catch::Contains("-DNONOBTUSE_SHARED_DIR="));
}

TEST_CASE("test data: an optional domain is read from the shared folder", "[io][data]") {
  const fs::path shared = fs::temp_directory_path() / "nonobtuse_test_shared";
  fs::create_directories(shared / "domains");
  const fs::path file = shared / "domains" / "only_here.poly";
  { std::ofstream(file) << "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n"; }
  CHECK(domain_path("only_here.poly", nonobtuse::test::test_data_dir(), shared.string()) == file.string());
  // The repository's copy wins over the shared one.
  CHECK(domain_path("triangle_A.poly", nonobtuse::test::test_data_dir(), shared.string()) ==
        nonobtuse::test::test_data_dir() + "/domains/triangle_A.poly");
  fs::remove_all(shared);
}

TEST_CASE("test data: the large optional domains of the slow tests are there", "[io][data][slow]") {
  // Under the "slow" label these are needed: without the shared folder this fails, naming it.
  for (const auto& d : nonobtuse::test::shared_polygon_domains())
    if (d.slow) CHECK(fs::is_regular_file(domain_path(d.file)));
}
