// Frames rendered during a run (output.frame_interval, render/FrameWriter):
// the files, their equality with `clogsim render --step N`, a restart, the
// flow view, and bad values of the keys.
#include <vtkImageData.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>

#include "ImageIO.h"
#include "TestSupport.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

// A 20 x 30 capillary with 4 discs and flow, as the ParaView colloid test.
const std::string kSmallRun =
    "run -q --set box.lx=20 --set box.ly=30 --set solvent.body_force=0.001 --set colloids.count=4 "
    "--set colloids.insert_gap=0.05 --set output.vtk_interval=50 --set output.checkpoint_interval=60 ";

bool samePixels(const std::string& a, const std::string& b) {
  const vtkSmartPointer<vtkImageData> ia = render::readPng(a), ib = render::readPng(b);
  int da[3], db[3];
  ia->GetDimensions(da);
  ib->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1]) return false;
  const auto bytes = static_cast<std::size_t>(da[0]) * da[1] * 3;
  return std::memcmp(ia->GetScalarPointer(), ib->GetScalarPointer(), bytes) == 0;
}

int pngCount(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}

}  // namespace

TEST_CASE("output.frame_interval writes microscope frames equal to clogsim render --step",
          "[render][cli][frames]") {
  const fs::path run = test::tempDir("frames-microscope");
  std::string out, err;
  REQUIRE(test::runClogsim(
              kSmallRun + "--set run.steps=100 --set output.frame_interval=25 --overwrite -o " + run.string(),
              &out, &err) == 0);
  const fs::path frames = run / "frames_microscope";
  CHECK(pngCount(frames) == 4);  // steps 25, 50, 75, 100 (none at step 0, as the VTK series)
  for (const char* f : {"frame_000000000025.png", "frame_000000000050.png", "frame_000000000100.png"})
    CHECK(fs::exists(frames / f));
  int dims[3];
  render::readPng((frames / "frame_000000000050.png").string())->GetDimensions(dims);
  CHECK(dims[0] == 1280);
  CHECK(dims[1] == 720);
  // The same picture as the saved colloid series gives after the fact.
  for (const char* step : {"50", "100"}) {
    const fs::path after = run / (std::string("render_") + step + ".png");
    REQUIRE(test::runClogsim(
                "render " + run.string() + " --view microscope --step " + step + " -o " + after.string(),
                &out, &err) == 0);
  }
  CHECK(samePixels((run / "render_50.png").string(), (frames / "frame_000000000050.png").string()));
  CHECK(samePixels((run / "render_100.png").string(), (frames / "frame_000000000100.png").string()));
  CHECK_FALSE(samePixels((run / "render_50.png").string(), (frames / "frame_000000000100.png").string()));

  // A restart (from the final checkpoint, step 100) keeps the frames and continues them.
  const fs::path copy = run / "frame_100_before.png";
  fs::copy_file(frames / "frame_000000000100.png", copy);
  REQUIRE(test::runClogsim("run -q --restart " + run.string() + " --set run.steps=150", &out, &err) == 0);
  CHECK(pngCount(frames) == 6);
  CHECK(fs::exists(frames / "frame_000000000025.png"));
  CHECK(fs::exists(frames / "frame_000000000150.png"));
  CHECK(samePixels(copy.string(), (frames / "frame_000000000100.png").string()));
  // They encode as a movie.
  REQUIRE(test::runClogsim("movie -q " + frames.string() + " --fps 3", &out, &err) == 0);
  CHECK(out.find("6 frames, 1280x720") != std::string::npos);
}

TEST_CASE("output.frame_view = flow writes flow frames, also between VTK steps", "[render][cli][frames]") {
  const fs::path run = test::tempDir("frames-flow");
  std::string out, err;
  REQUIRE(test::runClogsim(kSmallRun +
                               "--set run.steps=80 --set output.frame_interval=40 "
                               "--set output.frame_view=flow --overwrite -o " +
                               run.string(),
                           &out, &err) == 0);
  CHECK(pngCount(run / "frames_flow") == 2);
  CHECK(fs::exists(run / "frames_flow" / "frame_000000000040.png"));
  CHECK_FALSE(fs::exists(run / "frames_microscope"));
  CHECK(test::readText((run / "summary.txt").string()).find("series frames_flow") != std::string::npos);
  // A restart may change the frame keys: it draws the microscope from now on, the flow frames stay.
  REQUIRE(test::runClogsim(
              "run -q --restart " + run.string() + " --set run.steps=120 --set output.frame_view=microscope",
              &out, &err) == 0);
  CHECK(fs::exists(run / "frames_microscope" / "frame_000000000120.png"));
  CHECK(pngCount(run / "frames_flow") == 2);
  // A replaced run takes its frames with it.
  REQUIRE(test::runClogsim(kSmallRun + "--set run.steps=10 --overwrite -o " + run.string(), &out, &err) == 0);
  CHECK_FALSE(fs::exists(run / "frames_flow"));
}

TEST_CASE("bad output.frame_interval and output.frame_view are one line each", "[render][cli][frames]") {
  const fs::path run = test::tempDir("frames-bad");
  std::string out, err;
  CHECK(test::runClogsim(kSmallRun + "--set run.steps=10 --set output.frame_interval=-5 -o " + run.string(),
                         &out, &err) != 0);
  CHECK(err.find("'output.frame_interval' = -5 is out of range: it must be >= 0") != std::string::npos);
  CHECK(test::lineCount(err) == 1);
  CHECK(test::runClogsim(kSmallRun + "--set run.steps=10 --set output.frame_view=side -o " + run.string(),
                         &out, &err) != 0);
  CHECK(err.find("output.frame_view") != std::string::npos);
  CHECK(test::lineCount(err) == 1);
  CHECK_FALSE(fs::exists(run / "config.toml"));
}
