// The deposit kymograph of a 3-D slot: four walls (x = 0, Lx above, z = 0, Lz
// below) from coverage.csv, against its baseline; the 2-D two-panel map keeps
// its own baseline (test_render_views.cpp).
#include <unistd.h>
#include <vtkImageData.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "DepositKymograph.h"
#include "HeadlessGL.h"
#include "ImageCompare.h"
#include "RenderTestSupport.h"
#include "RenderViewScene.h"
#include "TestSupport.h"

using namespace clogsim;
using namespace clogsim::render;
using Catch::Matchers::Contains;

namespace {

// The 2-D scene's two walls, and two z walls with deposits of their own.
CoverageHistory slotCoverage() {
  CoverageHistory h = test::sceneCoverage();
  for (std::size_t k = 0; k < h.times.size(); ++k) {
    std::vector<double> w2, w3;
    for (int s = 0; s < 16; ++s) {
      const double y = 5.0 * (s + 0.5), grow = static_cast<double>(k) / 11.0;
      w2.push_back(std::min(1.0, grow * 0.7 * std::exp(-std::pow((y - 45.0) / 12.0, 2))));
      w3.push_back(std::min(1.0, grow * 0.35 * (1.0 + std::sin(y / 6.0))));
    }
    h.wall[2].push_back(w2);
    h.wall[3].push_back(w3);
  }
  return h;
}

}  // namespace

TEST_CASE("deposit kymograph of a 3-D slot: four walls, matches its baseline", "[render][views][image][spheres3d]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  const CoverageHistory h = slotCoverage();
  CHECK(h.walls() == 4);
  const auto image = renderDepositKymograph(context, h);
  const BaselineResult r = test::baselines().compare(image, "deposit_map_slot");
  INFO(r.message);
  CHECK(r.passed);
  // The 2-D map is not the 3-D one: the z walls show.
  const auto two = renderDepositKymograph(context, test::sceneCoverage());
  CHECK(compareImages(image, two, 0).rawError > 1000.0);
  CoverageHistory bad = h;
  bad.wall[3].pop_back();
  CHECK_THROWS_WITH(renderDepositKymograph(context, bad), Contains("wall 3 has 11 rows for 12 times"));
}

TEST_CASE("clogsim render --view deposits of a 3-D run draws four walls", "[render][cli][spheres3d]") {
  const std::string dir = test::tempDir("kymograph-slot");
  const std::string run = dir + "/run";
  REQUIRE(test::runClogsim("run -q --set box.lx=10 --set box.ly=16 --set box.lz=6 --set solvent.density=5 "
                           "--set flow.mean_velocity=0.1 --set colloids.count=3 --set run.steps=60 "
                           "--set output.interval=20 --set output.vtk_interval=0 -o " + run) == 0);
  REQUIRE(test::runClogsim("render " + run + " --view deposits -o " + dir + "/map.png") == 0);
  CHECK(std::filesystem::file_size(dir + "/map.png") > 1000);
  // Only x walls are needed for the map: a slot whose x is periodic is refused with the reason.
  std::ofstream(run + "/coverage.csv") << "step,wall,coverage...\n20,2,0,0.1\n20,3,0,0\n";
  std::string err;
  CHECK(test::runClogsim("render " + run + " --view deposits -o " + dir + "/map2.png", nullptr, &err) != 0);
  CHECK(err.find("box.x_boundary = walls") != std::string::npos);
}
