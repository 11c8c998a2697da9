// The README's table of configuration keys is the registry's own
// (`clogsim keys --markdown`), so it cannot drift from the code.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "TestSupport.h"

TEST_CASE("the README's key table is what clogsim keys --markdown prints", "[cli][keys][docs]") {
  std::ifstream in(std::string(CLOGSIM_SOURCE_DIR) + "/README.md");
  REQUIRE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string readme = ss.str();
  const std::string begin = "<!-- keys: begin (clogsim keys --markdown) -->\n", end = "<!-- keys: end -->\n";
  const auto b = readme.find(begin), e = readme.find(end);
  REQUIRE(b != std::string::npos);
  REQUIRE(e != std::string::npos);
  const std::string table = readme.substr(b + begin.size(), e - b - begin.size());
  std::string out;
  REQUIRE(clogsim::test::runClogsim("keys --markdown", &out, nullptr) == 0);
  INFO("regenerate the table with .ci/update-readme-keys");
  CHECK(table == out);
  CHECK(out.find("| `solvent.alpha_deg` | deg | (0, 180) |") != std::string::npos);
}
