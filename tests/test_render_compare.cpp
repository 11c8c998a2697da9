// clogsim compare-image (render/MicrographCompare): the dark-fraction measure
// on hand-made images, the side-by-side composition against a baseline, a
// synthetic micrograph (the run's own render, with grain) against the run,
// and bad input.
#include <unistd.h>
#include <vtkImageData.h>
#include <vtkJPEGWriter.h>
#include <vtkNew.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "HeadlessGL.h"
#include "ImageIO.h"
#include "MicrographCompare.h"
#include "MicroscopeView.h"
#include "RenderTestSupport.h"
#include "RenderViewScene.h"
#include "TestSupport.h"
#include "core/CsvTable.h"

using namespace clogsim;
using namespace clogsim::render;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// A 200 x 100 field of `bright` with 6 x 6 squares of `dark` every 20 pixels
// (9 % of the area), times `light(x, y)` (uneven illumination).
template <class Light>
GreyImage spots(double dark, double bright, Light light) {
  GreyImage g;
  g.width = 200;
  g.height = 100;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const bool spot = x % 20 >= 7 && x % 20 < 13 && y % 20 >= 7 && y % 20 < 13;
      g.value.push_back((spot ? dark : bright) * light(x, y));
    }
  return g;
}

double even(int, int) { return 1.0; }

}  // namespace

TEST_CASE("dark fraction: Otsu after a flat field counts small dark spots, whatever the light",
          "[render][compare]") {
  const DarkFraction d = darkFraction(spots(0.2, 0.8, even));
  CHECK(d.fraction == Approx(0.09));
  CHECK(d.threshold > 0.25);
  CHECK(d.threshold <= 1.0);
  CHECK_FALSE(d.uniform);
  // Exposure, a vignette and a darker band (glass) do not change it.
  CHECK(darkFraction(spots(0.05, 0.35, even)).fraction == Approx(0.09));
  const auto vignette = [](int x, int y) {
    const double r2 = ((x - 100.0) * (x - 100.0) + (y - 50.0) * (y - 50.0)) / (100.0 * 100.0 + 50.0 * 50.0);
    return 1.0 - 0.3 * r2;
  };
  CHECK(darkFraction(spots(0.2, 0.8, vignette)).fraction == Approx(0.09));
  const auto glass = [](int, int y) { return y < 20 || y >= 80 ? 0.9 : 1.0; };
  CHECK(darkFraction(spots(0.2, 0.8, glass)).fraction == Approx(0.09));
  // Faint spots are no coverage: the two classes differ by less than 0.1.
  const DarkFraction u = darkFraction(spots(0.76, 0.8, even));
  CHECK(u.uniform);
  CHECK(u.fraction == 0.0);
  CHECK_THROWS(darkFraction(GreyImage{}));
}

TEST_CASE("compare-image side by side matches its baseline", "[render][compare][image]") {
  ::unsetenv("DISPLAY");
  MicroscopeOptions lab;
  lab.grain = 0.03;
  lab.defocus = 0.6;
  lab.scaleBar = false;
  MicroscopeOptions sim;
  sim.scaleBar = false;
  const GreyImage left =
      toGrey(micrograph(test::kSceneLx, test::kSceneLy, test::sceneDiscs(), lab, 400, 300).image);
  const GreyImage right = toGrey(
      micrograph(test::kSceneLx, test::kSceneLy, test::sceneDiscs(test::kSceneR), sim, 400, 300).image);
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  SideBySideText text;
  text.leftTitle = "experiment: scene.png";
  text.rightTitle = "simulation: t = 1.2 h (step 2000)";
  text.leftNote = "dark fraction (Otsu) 0.123";
  text.rightNote = "dark fraction (Otsu) 0.119";
  const auto image = sideBySide(context, left, right, text);
  const BaselineResult r = test::baselines().compare(image, "compare_side_by_side");
  INFO(r.message);
  CHECK(r.passed);
}

namespace {

// 20 x 40 capillary, 10 discs, 1 t0 = 36 s (0.01 h): 100 steps = 10 t0 = 0.1 h.
const std::string kRun =
    "run -q --set box.lx=20 --set box.ly=40 --set solvent.body_force=0.001 --set colloids.count=10 "
    "--set colloids.insert_gap=0.05 --set output.vtk_interval=50 --set output.seconds_per_time=36 --set "
    "run.steps=100 ";

const fs::path& colloidRun() {
  static const fs::path run = [] {
    const fs::path dir = fs::path(test::tempDir("compare-image")) / "run";
    std::string out, err;
    if (test::runClogsim(kRun + "--overwrite -o " + dir.string(), &out, &err) != 0)
      throw std::runtime_error("the compare-image test run failed: " + err);
    return dir;
  }();
  return run;
}

}  // namespace

TEST_CASE("compare-image: the run's own micrograph with grain gives the run's dark fraction",
          "[render][compare][cli]") {
  const fs::path& run = colloidRun();
  const fs::path dir = run.parent_path();
  std::string out, err;
  // The "micrograph": the microscope view of step 100 with film grain (and its labels).
  const fs::path synth = dir / "synthetic.png";
  REQUIRE(test::runClogsim("render " + run.string() +
                               " --view microscope --step 100 --grain 0.03 --seed 7 -o " + synth.string(),
                           &out, &err) == 0);
  const fs::path cmp = dir / "side.png";
  REQUIRE(test::runClogsim("compare-image --image " + synth.string() + " " + run.string() +
                               " --time-h 0.09 -o " + cmp.string() + " --width 640 --height 360",
                           &out, &err) == 0);
  INFO(out << err);
  CHECK(out.find("simulation step 100") != std::string::npos);  // 0.09 h is nearest to 0.1 h, not 0.05 h
  REQUIRE(fs::exists(cmp));
  REQUIRE(fs::exists(dir / "side.csv"));
  const CsvTable t = CsvTable::read((dir / "side.csv").string());
  REQUIRE(t.rows() == 2);
  const double e = t.column("dark_fraction")[0], s = t.column("dark_fraction")[1];
  INFO("experiment " << e << ", simulation " << s);
  CHECK(s > 0.02);  // ten discs of 1.5 a0 in 20 x 40 a0 are not nothing
  // Within 0.01 absolute (the synthetic image also has its time stamp and scale bar on it).
  CHECK(std::fabs(e - s) < 0.01);
  CHECK(t.column("step")[1] == 100.0);
  CHECK(t.column("time_h")[1] == Approx(0.1));
  // --step picks the step itself; an earlier one has fewer deposited discs but the same kind of picture.
  REQUIRE(test::runClogsim("compare-image --image " + synth.string() + " " + run.string() + " --step 50 -o " +
                               (dir / "side50.png").string() + " --width 640 --height 360",
                           &out, &err) == 0);
  CHECK(out.find("simulation step 50") != std::string::npos);
  // A grey JPEG of the same picture measures the same within the tolerance.
  const GreyImage g = toGrey(readPng(synth.string()));
  vtkNew<vtkImageData> grey;
  grey->SetDimensions(g.width, g.height, 1);
  grey->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(grey->GetScalarPointer());
  for (std::size_t i = 0; i < g.value.size(); ++i)
    p[i] = static_cast<unsigned char>(std::lround(255.0 * g.value[i]));
  vtkNew<vtkJPEGWriter> jpeg;
  jpeg->SetInputData(grey);
  jpeg->SetQuality(85);
  jpeg->SetFileName((dir / "synthetic.jpg").string().c_str());
  jpeg->Write();
  REQUIRE(test::runClogsim("compare-image --image " + (dir / "synthetic.jpg").string() + " " + run.string() +
                               " --step 100 --width 640 --height 360",
                           &out, &err) == 0);
  const CsvTable j = CsvTable::read((run / "compare_synthetic.csv").string());
  INFO("grey JPEG " << j.column("dark_fraction")[0]);
  CHECK(std::fabs(j.column("dark_fraction")[0] - s) < 0.01);
  CHECK(fs::exists(run / "compare_synthetic.png"));
}

TEST_CASE("compare-image: bad input is one line and a non-zero exit", "[render][compare][cli]") {
  const fs::path& run = colloidRun();
  const fs::path dir = run.parent_path();
  std::string out, err;
  const fs::path synth = dir / "bad-input.png";
  REQUIRE(test::runClogsim("render " + run.string() + " --view microscope -o " + synth.string(), &out,
                           &err) == 0);
  auto fails = [&](const std::string& args, const std::string& what) {
    INFO(args);
    CHECK(test::runClogsim("compare-image " + args, &out, &err) != 0);
    CHECK_THAT(err, Contains(what));
    CHECK(test::lineCount(err) == 1);
  };
  fails("--image " + (dir / "missing.png").string() + " " + run.string(), "no such file");
  test::writeText((dir / "text.png").string(), "not a picture\n");
  fails("--image " + (dir / "text.png").string() + " " + run.string(), "is not a readable PNG");
  test::writeText((dir / "text.jpg").string(), "not a picture\n");
  fails("--image " + (dir / "text.jpg").string() + " " + run.string(), "not an image");
  fails("--image " + synth.string() + " " + run.string() + " --time-h 5", "outside the run");
  fails("--image " + synth.string() + " " + run.string() + " --time-h -1", "outside the run");
  fails("--image " + synth.string() + " " + run.string() + " --step 70", "70");
  fails("--image " + synth.string() + " " + (dir / "nowhere").string(), "does not exist");
  // A run without colloids has no colloid series.
  const fs::path solvent = dir / "solvent";
  REQUIRE(test::runClogsim("run -q --set box.lx=10 --set box.ly=12 --set run.steps=20 --set "
                           "output.vtk_interval=10 --set output.field_sample_interval=5 "
                           "--overwrite -o " +
                               solvent.string(),
                           &out, &err) == 0);
  fails("--image " + synth.string() + " " + solvent.string(), "colloid series");
  CHECK_FALSE(fs::exists(run / "compare_missing.png"));
}
