// The rendering commands end to end: clogsim plot and clogsim movie, the
// files they write (checked with ffprobe for movies), and their errors.
#include <vtkImageData.h>
#include <vtkNew.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ImageIO.h"
#include "TestSupport.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

const std::string kData = CLOGSIM_SOURCE_DIR "/tests/data/";

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// A moving bright square on a gradient, `n` frames of w x h (odd sizes test the even-size rule).
void writeFrames(const fs::path& dir, int n, int w, int h) {
  fs::create_directories(dir);
  for (int k = 0; k < n; ++k) {
    vtkNew<vtkImageData> im;
    im->SetDimensions(w, h, 1);
    im->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        auto* p = static_cast<unsigned char*>(im->GetScalarPointer(x, y, 0));
        const bool square = std::abs(x - 10 - 5 * k) < 8 && std::abs(y - h / 2) < 8;
        p[0] = square ? 255 : static_cast<unsigned char>(255 * x / w);
        p[1] = square ? 255 : 60;
        p[2] = square ? 255 : static_cast<unsigned char>(255 * y / h);
      }
    }
    char name[32];
    std::snprintf(name, sizeof name, "frame_%d.png", k);  // unpadded: natural order matters
    render::writePng(im, (dir / name).string());
  }
}

// ffprobe's key=value lines for the first video stream and the container.
std::map<std::string, std::string> probe(const fs::path& movie) {
  const fs::path out = movie.string() + ".probe";
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=codec_name,pix_fmt,width,height,nb_read_frames:format=duration "
                          "-of default=noprint_wrappers=1 '" + movie.string() + "' > '" + out.string() + "' 2>&1";
  std::map<std::string, std::string> values;
  if (std::system(cmd.c_str()) != 0) return values;
  std::ifstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) values[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return values;
}

}  // namespace

TEST_CASE("clogsim movie encodes H.264 that plays everywhere", "[render][movie]") {
  const fs::path dir = test::tempDir("movie-h264");
  writeFrames(dir / "run" / "frames", 24, 161, 91);
  std::string out, err;
  // A run folder with frames/; 24 frames at 12 per second: 2 s.
  REQUIRE(test::runClogsim("movie " + (dir / "run").string() + " --fps 12 -o " + (dir / "m.mp4").string(), &out,
                           &err) == 0);
  INFO(out << err);
  CHECK(err.find("movie: frame 24 / 24") != std::string::npos);  // progress
  auto p = probe(dir / "m.mp4");
  CHECK(p.count("codec_name"));
  CHECK(p["codec_name"] == "h264");
  CHECK(p["pix_fmt"] == "yuv420p");
  CHECK(p["width"] == "160");
  CHECK(p["height"] == "90");
  CHECK(p["nb_read_frames"] == "24");
  CHECK(std::abs(std::stod(p.count("duration") ? p["duration"] : "0") - 2.0) < 1e-3);
  CHECK_FALSE(fs::exists(dir / "m.mp4.partial"));
}

TEST_CASE("clogsim movie falls back to Ogg Theora without ffmpeg", "[render][movie]") {
  const fs::path dir = test::tempDir("movie-theora");
  writeFrames(dir / "frames", 10, 120, 80);
  std::string out, err;
  // No ffmpeg on PATH and none named (a named one must exist: test_hardening_images.cpp).
  REQUIRE(test::runClogsim("movie " + (dir / "frames").string() + " -q --fps 5 -o " + (dir / "m.mp4").string(),
                           &out, &err, "env -u CLOGSIM_FFMPEG PATH=/nonexistent") == 0);
  INFO(out << err);
  CHECK(err.find("ffmpeg not found") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "m.mp4"));
  auto p = probe(dir / "m.ogv");
  CHECK(p["codec_name"] == "theora");
  CHECK(p["width"] == "120");
  CHECK(p["height"] == "80");
  CHECK(p["nb_read_frames"] == "10");
  // A damaged frame without ffmpeg: the error is the only line.
  fs::resize_file(dir / "frames" / "frame_4.png", 40);
  CHECK(test::runClogsim("movie " + (dir / "frames").string() + " -q --fps 5 -o " + (dir / "n.mp4").string(),
                         &out, &err, "env -u CLOGSIM_FFMPEG PATH=/nonexistent") == 3);
  INFO(err);
  CHECK(test::lineCount(err) == 1);
  CHECK(err.rfind("clogsim: error: ", 0) == 0);
}

TEST_CASE("clogsim movie: no frames, an unreadable frame, a bad option are clear errors", "[render][movie]") {
  const fs::path dir = test::tempDir("movie-errors");
  std::string err;
  fs::create_directories(dir / "empty");
  CHECK(test::runClogsim("movie " + (dir / "empty").string(), nullptr, &err) != 0);
  CHECK(lines(err) == 1);
  CHECK(err.find("clogsim: error: no PNG frames") != std::string::npos);

  writeFrames(dir / "bad", 3, 64, 64);
  std::ofstream(dir / "bad" / "frame_1.png") << "not a png";
  CHECK(test::runClogsim("movie -q " + (dir / "bad").string(), nullptr, &err) != 0);
  CHECK(lines(err) == 1);
  CHECK(err.find("frame_1.png' is not a readable PNG: no PNG signature") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "bad" / "movie.mp4"));

  writeFrames(dir / "sizes", 2, 64, 64);
  writeFrames(dir / "sizes2", 1, 80, 64);
  fs::copy_file(dir / "sizes2" / "frame_0.png", dir / "sizes" / "frame_2.png");
  CHECK(test::runClogsim("movie -q " + (dir / "sizes").string(), nullptr, &err) != 0);
  CHECK(err.find("is 80x64, the first frame is 64x64") != std::string::npos);

  CHECK(test::runClogsim("movie " + (dir / "bad").string() + " --speed 3", nullptr, &err) != 0);
  CHECK(err.find("--speed") != std::string::npos);
  CHECK(test::runClogsim("movie " + (dir / "bad").string() + " --fps 0", nullptr, &err) != 0);
}

TEST_CASE("clogsim plot draws a run's profile and series, bad input is one line", "[render][plot]") {
  const fs::path dir = test::tempDir("plot-cli");
  fs::create_directories(dir / "run");
  fs::copy_file(kData + "profile_small.csv", dir / "run" / "profile.csv");
  fs::copy_file(kData + "timeseries_small.csv", dir / "run" / "timeseries.csv");
  std::string out, err;
  REQUIRE(test::runClogsim("plot profile " + (dir / "run").string(), &out, &err) == 0);
  const auto profile = render::readPng((dir / "run" / "profile.png").string());
  int dims[3];
  profile->GetDimensions(dims);
  CHECK(dims[0] == 1280);
  CHECK(dims[1] == 720);
  REQUIRE(test::runClogsim("plot series " + (dir / "run").string() + " --y mean_vy --y mean_vx --overlay " + kData +
                               "experiment_small.csv --legend top-left --width 800 --height 450 -o " + (dir / "s.png").string(),
                           &out, &err) == 0);
  CHECK(fs::exists(dir / "s.png"));

  CHECK(test::runClogsim("plot series " + (dir / "run").string() + " --y k_over_k0", nullptr, &err) != 0);
  CHECK(lines(err) == 1);
  CHECK(err.find("clogsim: error: '") != std::string::npos);
  CHECK(err.find("has no column 'k_over_k0'") != std::string::npos);
  fs::create_directories(dir / "empty-run");
  CHECK(test::runClogsim("plot profile " + (dir / "empty-run").string(), nullptr, &err) != 0);
  CHECK(lines(err) == 1);
  CHECK(err.find("profile.csv': no such file") != std::string::npos);
  CHECK(test::runClogsim("plot series " + (dir / "run").string(), nullptr, &err) != 0);  // --y is required
  CHECK(test::runClogsim("plot series " + (dir / "run").string() + " --y mean_vy --legend middle", nullptr, &err) != 0);
  CHECK(test::runClogsim("plot histogram " + (dir / "run").string(), nullptr, &err) != 0);

  // The benchmark runs every view (tiny and short here; figures are not checked).
  REQUIRE(test::runClogsim("bench render -n 1 --width 320 --height 180", &out, &err) == 0);
  CHECK(out.find("flow view") != std::string::npos);
  CHECK(out.find("profile plot") != std::string::npos);
  CHECK(out.find("time-series plot") != std::string::npos);
  CHECK(out.find("flow view with 191 discs") != std::string::npos);
  CHECK(out.find("microscope view") != std::string::npos);
  CHECK(out.find("deposit map") != std::string::npos);
  CHECK(out.find("montage") != std::string::npos);

  for (const char* sub : {"plot", "plot profile", "plot series", "movie", "bench render"}) {
    INFO(sub);
    CHECK(test::runClogsim(std::string(sub) + " --help", &out) == 0);
    CHECK(out.find("Usage") != std::string::npos);
  }
}
