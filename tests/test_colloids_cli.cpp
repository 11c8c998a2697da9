// Bad colloid input: one clear line, non-zero exit, nothing written.
#include <catch2/catch.hpp>
#include <filesystem>

#include "TestSupport.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

void expectRejected(const std::string& args, const std::string& expect) {
  const fs::path out = fs::path(test::tempDir("colloids-rejected")) / "run";
  std::string err;
  const int rc = test::runClogsim("run -q -o " + out.string() + " " + args, nullptr, &err);
  INFO("args: " << args << "\nstderr: " << err);
  CHECK(rc != 0);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  CHECK(err.find("clogsim: error:") == 0);
  CHECK(err.find(expect) != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

}  // namespace

TEST_CASE("bad colloid input is rejected with one clear line", "[colloids][cli]") {
  expectRejected("--set colloids.area_fraction=0.6", "too high to insert");
  expectRejected("--set colloids.area_fraction=0.04 --set colloids.k_repulsive=4", "has no minimum");
  expectRejected("--set colloids.area_fraction=0.04 --set colloids.k_attractive=12", "has no minimum");
  expectRejected("--set colloids.count=1 --set colloids.diameter=80", "does not fit in the channel");
  expectRejected("--set colloids.count=1 --set box.lx=10 --set colloids.diameter=9.5", "does not fit in the channel");
  expectRejected("--set colloids.area_fraction=0.04 --set colloids.wall=glue", "must be one of sticky, sticky_sliding, coated, repulsive");
  expectRejected("--set colloids.area_fraction=0.04 --set colloids.md_steps=0", "colloids.md_steps");
}

TEST_CASE("the colloid subcommands have --help", "[colloids][cli]") {
  std::string out;
  for (const char* sub : {"bench colloids", "measure vacf"}) {
    INFO(sub);
    CHECK(test::runClogsim(std::string(sub) + " --help", &out) == 0);
    CHECK(out.find("Usage") != std::string::npos);
  }
}
