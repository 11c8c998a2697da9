// A 2-D run beside a 3-D one (clogsim render --view montage --beside): the
// comparison picture of hand-made discs and spheres against its baseline,
// and the command on two tiny real runs.
#include <unistd.h>
#include <vtkImageData.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "HeadlessGL.h"
#include "ImageCompare.h"
#include "MicroscopeView.h"
#include "Montage.h"
#include "RenderTestSupport.h"
#include "RenderViewScene.h"
#include "SlotMicroscope.h"
#include "TestSupport.h"

using namespace clogsim;
using namespace clogsim::render;
using Catch::Matchers::Contains;

namespace {

// The 2-D scene's discs, and spheres at three depths of an 8 a0 deep slot of the same section.
SphereSet sceneSpheres() {
  SphereSet s;
  const DiscSet d = test::sceneDiscs();
  for (std::size_t i = 0; i < d.size(); ++i)
    s.add(d.x[i], d.y[i], 1.5 + 2.5 * static_cast<double>(i % 3), d.radius[i], static_cast<DiscState>(d.state[i]));
  return s;
}

std::vector<ComparisonTile> sceneTiles() {
  MicroscopeOptions mo;
  const DiscSet discs = test::sceneDiscs();
  const SphereSet spheres = sceneSpheres();
  return {{[=](int w, int h) { return micrograph(test::kSceneLx, test::kSceneLy, discs, mo, w, h); }, "2-D"},
          {[=](int w, int h) {
             return slotMicrograph(test::kSceneLx, test::kSceneLy, 8.0, spheres, mo, SlotFocus{}, w, h);
           },
           "3-D, through the depth"}};
}

}  // namespace

TEST_CASE("a 2-D and a 3-D micrograph beside each other match their baseline", "[render][views][image][spheres3d]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  const auto image = renderComparison(context, sceneTiles(), "the same well");
  const BaselineResult r = test::baselines().compare(image, "beside_2d_3d");
  INFO(r.message);
  CHECK(r.passed);
  // The 3-D tile is not the 2-D one drawn twice: the depth blurs its spheres.
  std::vector<ComparisonTile> twice = sceneTiles();
  twice[1] = twice[0];
  CHECK(compareImages(image, renderComparison(context, twice, "the same well"), 0).rawError > 100.0);
  CHECK_THROWS_WITH(renderComparison(context, {}, "x"), Contains("no runs"));
}

TEST_CASE("clogsim render --view montage --beside: a 2-D run beside a 3-D one", "[render][cli][spheres3d]") {
  const std::string dir = test::tempDir("beside");
  REQUIRE(test::runClogsim("run -q --set box.lx=12 --set box.ly=24 --set colloids.count=4 --set run.steps=20 "
                           "--set output.vtk_interval=10 --set output.field_sample_interval=5 -o " + dir + "/two") == 0);
  REQUIRE(test::runClogsim("run -q --set box.lx=12 --set box.ly=24 --set box.lz=8 --set solvent.density=5 "
                           "--set flow.mean_velocity=0.05 --set colloids.count=4 --set run.steps=20 "
                           "--set output.vtk_interval=10 --set output.field_sample_interval=5 -o " + dir + "/three") == 0);
  std::string out, err;
  REQUIRE(test::runClogsim("render " + dir + "/two --view montage --beside " + dir + "/three", &out, &err) == 0);
  CHECK(std::filesystem::file_size(dir + "/two/beside.png") > 1000);
  CHECK(err.find("different eps_cc") == std::string::npos);
  // Different wells are said, and a solvent-only run is refused with the reason.
  REQUIRE(test::runClogsim("run -q --set box.lx=12 --set box.ly=24 --set box.lz=8 --set solvent.density=5 "
                           "--set flow.mean_velocity=0.05 --set colloids.count=4 --set colloids.eps_cc=5 "
                           "--set run.steps=20 --set output.vtk_interval=10 --set output.field_sample_interval=5 -o " + dir + "/weak") == 0);
  REQUIRE(test::runClogsim("render " + dir + "/two --view montage --beside " + dir + "/weak -o " + dir + "/b2.png",
                           &out, &err) == 0);
  CHECK(err.find("different eps_cc (10 and 5 kT)") != std::string::npos);
  REQUIRE(test::runClogsim("run -q --set box.lx=12 --set box.ly=24 --set box.lz=8 --set solvent.density=5 "
                           "--set flow.mean_velocity=0.05 --set run.steps=20 --set output.vtk_interval=10 --set output.field_sample_interval=5 -o " + dir +
                           "/solvent") == 0);
  CHECK(test::runClogsim("render " + dir + "/two --view montage --beside " + dir + "/solvent -o " + dir + "/b3.png",
                         &out, &err) != 0);
  CHECK(err.find("--beside needs runs with colloids") != std::string::npos);
}

TEST_CASE("the flow view of a 3-D run draws the spheres its slice cuts", "[render][cli][spheres3d]") {
  const std::string dir = test::tempDir("flow-cut");
  REQUIRE(test::runClogsim("run -q --set box.lx=12 --set box.ly=24 --set box.lz=8 --set solvent.density=5 "
                           "--set flow.mean_velocity=0.05 --set colloids.count=6 --set run.steps=20 "
                           "--set output.vtk_interval=10 --set output.field_sample_interval=5 -o " + dir + "/run") == 0);
  int cut = 0;
  for (int k = 0; k < 8; ++k) {
    const std::string layer = " --slice-z " + std::to_string(k);
    REQUIRE(test::runClogsim("render " + dir + "/run --view flow" + layer + " -o " + dir + "/with.png") == 0);
    std::filesystem::rename(dir + "/run/spheres.pvd", dir + "/run/hidden.pvd");
    REQUIRE(test::runClogsim("render " + dir + "/run --view flow" + layer + " -o " + dir + "/without.png") == 0);
    std::filesystem::rename(dir + "/run/hidden.pvd", dir + "/run/spheres.pvd");
    cut += test::readText(dir + "/with.png") != test::readText(dir + "/without.png");
  }
  // Six spheres of diameter 3 in 8 layers: some layers cut one, and not every layer cuts the same.
  CHECK(cut > 0);
}
