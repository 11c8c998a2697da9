// The microscope view of a 3-D slot (render/SlotMicroscope.h): spheres seen
// through the depth, each blurred by its distance from the focal plane.
// A hand-made run folder (config.toml, spheres.pvd + spheres/*.vtu, written
// here with the simulator's own writers) gives a baseline
// and the sharpness checks; a real tiny slot run goes through the command.
#include <unistd.h>
#include <vtkImageData.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "ImageCompare.h"
#include "ImageIO.h"
#include "RenderTestSupport.h"
#include "RunFolder.h"
#include "SlotMicroscope.h"
#include "TestSupport.h"
#include "colloids/Spheres.h"
#include "deposits/SphereDeposits.h"
#include "io/ConfigFile.h"
#include "io/PvdIndex.h"
#include "vtkio/VtkSphereWriter.h"

using namespace clogsim;
using namespace clogsim::render;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// The hand-made slot: 16 x 40 x 24 a0 (24 a0 = 48 um deep, near the real
// slot's 50 um), spheres of radius 1.5 a0.
constexpr double kLx = 16.0, kLy = 40.0, kLz = 24.0, kR = 1.5;

struct Sphere {
  double x, y, z;
  int state;
};
// In focus at mid-depth (z = 12), 10 a0 below it, on the x = 0 wall (in
// focus), and one 6 a0 above the focus.
const Sphere kInFocus{8.0, 9.0, 12.0, 0}, kFar{8.0, 21.0, 2.0, 0}, kOnWall{1.5, 31.0, 12.0, 1},
    kAbove{11.5, 33.5, 18.0, 0};

// A run folder of the slot with the four spheres saved at step 100 (t = 10
// t0), in the simulator's own format (its config.toml, its sphere writer).
fs::path makeSlotRun(const std::string& name) {
  const fs::path run = test::tempDir(name);
  fs::create_directories(run / "spheres");
  Config config;
  config.box.lx = static_cast<int>(kLx);
  config.box.ly = static_cast<int>(kLy);
  config.box.lz = static_cast<int>(kLz);
  config.solvent.dt = 0.1;
  test::writeText((run / "config.toml").string(), toToml(config));
  Spheres s;
  SphereDepositSummary deposits;  // each sphere its own cluster
  for (const Sphere& p : {kInFocus, kFar, kOnWall, kAbove}) {
    deposits.cluster.push_back(static_cast<int>(s.size()));
    s.add(p.x, p.y, p.z, 1.0, kR);
    s.state.back() = p.state == 1 ? ColloidState::Wall : ColloidState::Free;
    deposits.state.push_back(p.state == 1 ? DepositState::OnWall : DepositState::Free);
  }
  const std::string file = "spheres/" + PvdIndex::fileName("spheres", 100, "vtu");
  writeSphereFile(s, deposits, config, 100, (run / file).string());
  PvdIndex pvd((run / "spheres.pvd").string());
  pvd.add(100, 10.0, file);
  return run;
}

double grey(vtkImageData* im, int x, int y) {
  const auto* p = static_cast<const unsigned char*>(im->GetScalarPointer(x, y, 0));
  return (p[0] + p[1] + p[2]) / 3.0;
}

// The grey row through a sphere's centre, +-5 a0 along the slot around it.
struct Profile {
  std::vector<double> grey;
  double pixelsPerA0;
  double darkest() const { return *std::min_element(grey.begin(), grey.end()); }
  double field() const { return std::max(grey.front(), grey.back()); }
  // The steepest change of grey, levels per a0.
  double steepest() const {
    double s = 0.0;
    for (std::size_t i = 1; i < grey.size(); ++i) s = std::max(s, std::fabs(grey[i] - grey[i - 1]));
    return s * pixelsPerA0;
  }
  // a0 over which the darkening is more than half its depth.
  double halfWidth() const {
    const double half = 0.5 * (field() + darkest());
    return static_cast<double>(std::count_if(grey.begin(), grey.end(), [&](double g) { return g < half; })) /
           pixelsPerA0;
  }
};

Profile profile(const Micrograph& m, const MicrographFrame& f, const Sphere& s) {
  Profile p{{}, f.pixelsPerA0};
  const int row = static_cast<int>(f.channelY0 + s.x * f.pixelsPerA0);
  const double c = f.fieldX0 + (s.y - f.windowStart) * f.pixelsPerA0;
  for (int px = static_cast<int>(c - 5.0 * f.pixelsPerA0); px <= static_cast<int>(c + 5.0 * f.pixelsPerA0); ++px)
    p.grey.push_back(grey(m.image, px, row));
  return p;
}

// The micrograph of the hand-made run's spheres, as the view reads them, without vignette or bar.
Micrograph handMade(const fs::path& run, double focusZ, const MicroscopeOptions& o, int w, int h) {
  const SphereSet s = readSpheres((run / "spheres" / PvdIndex::fileName("spheres", 100, "vtu")).string(), 9.0);
  REQUIRE(s.size() == 4);
  CHECK(s.z == std::vector<double>{kInFocus.z, kFar.z, kOnWall.z, kAbove.z});
  CHECK(s.discs.radius[0] == Approx(kR));
  CHECK(s.discs.state[2] == 1);
  SlotFocus focus;
  focus.focusZ = focusZ;
  return slotMicrograph(kLx, kLy, kLz, s, o, focus, w, h);
}

}  // namespace

TEST_CASE("slot microscope view of a hand-made run matches its baseline - the focus moved does not",
          "[render][views][image][slot]") {
  ::unsetenv("DISPLAY");
  const fs::path run = makeSlotRun("slot-microscope-baseline");
  const std::string size = " --width " + std::to_string(test::kBaselineWidth) + " --height " +
                           std::to_string(test::kBaselineHeight);
  std::string out, err;
  REQUIRE(test::runClogsim("render " + run.string() + " --view microscope" + size, &out, &err) == 0);
  CHECK(out.find("microscope.png (step 100)") != std::string::npos);
  const auto image = readPng((run / "microscope.png").string());
  const BaselineResult r = test::baselines().compare(image, "microscope_view_slot");
  INFO(r.message);
  CHECK(r.passed);
  // The same focus given explicitly is the same picture; the focus on the far sphere is another.
  REQUIRE(test::runClogsim("render " + run.string() + " --view microscope --focus-z 12 -o " +
                           (run / "mid.png").string() + size) == 0);
  CHECK(compareImages(readPng((run / "mid.png").string()), image).error == 0.0);
  REQUIRE(test::runClogsim("render " + run.string() + " --view microscope --focus-z 2 -o " +
                           (run / "low.png").string() + size) == 0);
  const ImageComparison moved = compareImages(readPng((run / "low.png").string()), image);
  INFO("focus moved from z = 12 to 2: error " << moved.error);
  CHECK_FALSE(moved.within(test::baselines().maxError));
}

TEST_CASE("slot microscope: the sphere in focus has the steeper edge, the one 10 a0 away is softer and wider",
          "[render][views][slot]") {
  const fs::path run = makeSlotRun("slot-microscope-focus");
  MicroscopeOptions o;
  o.vignette = 0.0;
  o.scaleBar = false;
  const int w = 800, h = 480;
  const MicrographFrame f = micrographFrame(kLx, kLy, o, w, h);
  const Micrograph mid = handMade(run, 12.0, o, w, h), low = handMade(run, 2.0, o, w, h);
  const Profile a = profile(mid, f, kInFocus), b = profile(mid, f, kFar), c = profile(mid, f, kOnWall);
  INFO("focus 12: in focus steepest " << a.steepest() << " half width " << a.halfWidth() << " darkest "
                                      << a.darkest() << "; far " << b.steepest() << ", " << b.halfWidth() << ", "
                                      << b.darkest() << "; on the wall darkest " << c.darkest());
  CHECK(a.steepest() > 2.0 * b.steepest());
  CHECK(b.halfWidth() > 1.3 * a.halfWidth());
  CHECK(b.darkest() > a.darkest() + 30.0);  // spread out, the far sphere's shadow is paler
  // In focus, Beer-Lambert along the diameter: T = exp(-0.4 x 3) = 0.30 (less a little for the blur).
  CHECK(a.darkest() / a.field() == Approx(std::exp(-1.2)).margin(0.04));
  CHECK(c.darkest() < a.darkest() - 10.0);  // on the wall: denser (depositFactor)
  // Focused on z = 2 the two swap.
  const Profile a2 = profile(low, f, kInFocus), b2 = profile(low, f, kFar);
  INFO("focus 2: sphere at 12 steepest " << a2.steepest() << ", at 2 " << b2.steepest());
  CHECK(b2.steepest() > 2.0 * a2.steepest());
  CHECK(b2.steepest() == Approx(a.steepest()).epsilon(0.1));
  CHECK(b2.darkest() == Approx(a.darkest()).margin(2.0));
  // A bright field outside the spheres, darker glass beyond the walls.
  CHECK(a.field() > 200.0);
  CHECK(grey(mid.image, w / 2, static_cast<int>(f.channelY0) - 10) < a.field() - 8.0);
}

TEST_CASE("slot microscope: spheres overlapping in projection add their optical density", "[render][views][slot]") {
  MicroscopeOptions o;
  o.vignette = 0.0;
  o.scaleBar = false;
  const int w = 640, h = 360;
  const MicrographFrame f = micrographFrame(kLx, kLy, o, w, h);
  auto transmitted = [&](const std::vector<double>& zs) {  // at the centre, of the open field's
    SphereSet d;
    for (double z : zs) d.add(8.0, 20.0, z, kR, DiscState::Free);
    const Micrograph m = slotMicrograph(kLx, kLy, kLz, d, o, SlotFocus{}, w, h);
    const int row = static_cast<int>(f.channelY0 + 8.0 * f.pixelsPerA0);
    return grey(m.image, static_cast<int>(f.fieldX0 + 20.0 * f.pixelsPerA0), row) /
           grey(m.image, static_cast<int>(f.fieldX0 + 5.0 * f.pixelsPerA0), row);
  };
  const double lower = transmitted({6.0}), upper = transmitted({18.0}), both = transmitted({6.0, 18.0});
  INFO("T below " << lower << ", above " << upper << ", both " << both);
  CHECK(lower == Approx(upper).margin(0.01));  // 6 a0 from the focus either side
  CHECK(both == Approx(lower * upper).margin(0.015));
}

TEST_CASE("slot microscope refuses a bad focus, a 2-D run, a mismatched depth list, each in one line",
          "[render][cli][slot]") {
  const fs::path run = makeSlotRun("slot-microscope-refusals");
  std::string err;
  auto fails = [&](const std::string& args, const std::string& expected, int code = 1) {  // 1: a bad argument
    INFO(args);
    CHECK(test::runClogsim("render " + args, nullptr, &err) == code);
    INFO(err);
    CHECK(test::lineCount(err) == 1);
    CHECK(err.find("clogsim: error: " + expected) == 0);
  };
  fails(run.string() + " --view microscope --focus-z 30", "--focus-z 30 is outside the slot's depth (0 to 24 a0)");
  fails(run.string() + " --view microscope --focus-z -0.5",
        "--focus-z -0.5 is outside the slot's depth (0 to 24 a0)");
  fails(run.string() + " --view flow --focus-z 3", "--focus-z is for the microscope view of a 3-D slot");
  CHECK_FALSE(fs::exists(run / "microscope.png"));
  // A 2-D run has no depth.
  const fs::path flat = test::tempDir("slot-microscope-flat");
  std::ofstream(flat / "config.toml") << "[box]\nlx = 16\nly = 40\n";
  fails(flat.string() + " --view microscope --focus-z 3", "--focus-z needs a 3-D run (box.lz > 0)");
  // A slot run without spheres: a missing input (exit 3).
  fs::remove(run / "spheres.pvd");
  fails(run.string() + " --view microscope", "'" + run.string() + "' has no spheres.pvd", 3);
  // The library: a focal plane outside the depth, one depth per sphere.
  SphereSet d;
  d.add(8.0, 20.0, 12.0, kR, DiscState::Free);
  SlotFocus focus;
  focus.focusZ = 25.0;
  CHECK_THROWS_WITH(slotMicrograph(kLx, kLy, kLz, d, {}, focus, 64, 64),
                    Contains("focal plane z = 25 a0 is outside the slot's depth (0 to 24 a0)"));
  CHECK_THROWS_WITH(slotMicrograph(kLx, kLy, 0.0, d, {}, SlotFocus{}, 64, 64), Contains("depth must be > 0"));
  d.z.pop_back();
  CHECK_THROWS_WITH(slotMicrograph(kLx, kLy, kLz, d, {}, SlotFocus{}, 64, 64), Contains("1 spheres and 0 depths"));
}

TEST_CASE("clogsim render --view microscope of a real tiny slot run with spheres", "[render][cli][slot]") {
  ::unsetenv("DISPLAY");
  // 12 x 24 x 8 a0 with six spheres, 20 steps, saved at 10 and 20: about a second.
  const std::string run = test::tempDir("slot-microscope-run") + "/run";
  const std::string slot =
      "--set box.lx=12 --set box.ly=24 --set box.lz=8 --set solvent.density=5 --set flow.mean_velocity=0.1 "
      "--set colloids.count=6 --set run.steps=20 --set output.vtk_interval=10 --set output.field_sample_interval=10";
  REQUIRE(test::runClogsim("run -q " + slot + " --overwrite -o " + run) == 0);
  REQUIRE(fs::exists(run + "/spheres.pvd"));
  std::string out;
  auto render = [&](const std::string& args) {
    return test::runClogsim("render " + run + " --view microscope --width 480 --height 270 " + args, &out);
  };
  REQUIRE(render("-o " + run + "/mid.png") == 0);
  CHECK(out.find("wrote " + run + "/mid.png (step 20)") != std::string::npos);
  REQUIRE(render("--focus-z 0 --step 10 --grain 0.02 -o " + run + "/low.png") == 0);
  CHECK(out.find("(step 10)") != std::string::npos);
  const auto mid = readPng(run + "/mid.png"), low = readPng(run + "/low.png");
  int dims[3];
  mid->GetDimensions(dims);
  CHECK(dims[0] == 480);
  CHECK(dims[1] == 270);
  CHECK(compareImages(low, mid).error > 0.0);
  // Every saved step, for a movie.
  REQUIRE(render("--all") == 0);
  CHECK(out.find("wrote 2 frames to " + run + "/frames_microscope") != std::string::npos);
}
