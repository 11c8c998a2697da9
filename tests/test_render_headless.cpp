// Headless rendering: the demo scene renders with no X server, shows what it
// should, renders the same pixels every time, and the image comparison used
// by later regression tests tells a moved disc from an identical frame.
#include <unistd.h>
#include <vtkImageData.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "DemoScene.h"
#include "HeadlessGL.h"
#include "ImageCompare.h"
#include "ImageIO.h"

namespace {
using namespace clogsim::render;
namespace fs = std::filesystem;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

// A developer's DISPLAY must not help: these tests prove rendering without X.
void forgetDisplay() { ::unsetenv("DISPLAY"); }

const unsigned char* pixel(vtkImageData* image, int x, int y) {
  return static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
}

bool near(const unsigned char* p, const std::array<unsigned char, 3>& c, int tolerance) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(int(p[k]) - int(c[k])) > tolerance) return false;
  }
  return true;
}

// Pixels of colour `c` (within `tolerance`) inside the circle of `radius` pixels around (cx, cy).
int countInCircle(vtkImageData* image, double cx, double cy, double radius,
                  const std::array<unsigned char, 3>& c, int tolerance, int* total) {
  int hits = 0;
  *total = 0;
  for (int y = int(cy - radius); y <= int(cy + radius); ++y) {
    for (int x = int(cx - radius); x <= int(cx + radius); ++x) {
      if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) continue;
      if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) > radius * radius) continue;
      ++*total;
      if (near(pixel(image, x, y), c, tolerance)) ++hits;
    }
  }
  return hits;
}

bool samePixels(vtkImageData* a, vtkImageData* b) {
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1] ||
      a->GetNumberOfScalarComponents() != b->GetNumberOfScalarComponents())
    return false;
  const std::size_t bytes = std::size_t(da[0]) * da[1] * a->GetNumberOfScalarComponents();
  return std::memcmp(a->GetScalarPointer(), b->GetScalarPointer(), bytes) == 0;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("clogsim-render-test-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST_CASE("OSMesa gives VTK an OpenGL 3.2+ core context without X", "[render]") {
  forgetDisplay();
  OffscreenContext context(kWidth, kHeight);
  CHECK(context.isCurrent());
  INFO("GL_VERSION " << context.glVersion() << ", GL_RENDERER " << context.glRenderer());
  CHECK(context.glVersion().find("Core Profile") != std::string::npos);
  REQUIRE_NOTHROW(makeRenderWindow(context));
}

TEST_CASE("the demo scene renders headless with discs, walls and text", "[render]") {
  forgetDisplay();
  OffscreenContext context(kWidth, kHeight);
  const DemoScene scene = DemoScene::example();
  const DemoFrame frame = renderDemoScene(context, scene);

  int dims[3];
  frame.image->GetDimensions(dims);
  REQUIRE(dims[0] == kWidth);
  REQUIRE(dims[1] == kHeight);
  REQUIRE(frame.image->GetNumberOfScalarComponents() == 3);
  REQUIRE(frame.discPixels.size() == scene.discs.size());

  // Each disc is a filled circle of exactly its table colour (they are unlit);
  // the inner 90 % of its radius avoids the polygon's edge.
  for (std::size_t i = 0; i < scene.discs.size(); ++i) {
    const DemoDisc& d = scene.discs[i];
    const auto colour = discColour(scene, d.value);
    const double r = 0.9 * d.radius * frame.pixelsPerUnit;
    int total = 0;
    const int hits =
        countInCircle(frame.image, frame.discPixels[i][0], frame.discPixels[i][1], r, colour, 1, &total);
    INFO("disc " << i << " at pixel (" << frame.discPixels[i][0] << ", " << frame.discPixels[i][1]
                 << "), colour " << int(colour[0]) << "," << int(colour[1]) << "," << int(colour[2]));
    CHECK(total > 500);
    CHECK(hits == total);
  }

  // The walls: grey (0.55, 0.55, 0.58) across the middle of each bar.
  const std::array<unsigned char, 3> grey{140, 140, 148};
  const double wallMid = 0.5 * scene.channelWidth + 0.5 * scene.wallThickness;
  for (double y : {wallMid, -wallMid}) {
    const double py = frame.discPixels[0][1] + (y - scene.discs[0].y) * frame.pixelsPerUnit;
    const double px =
        frame.discPixels[0][0] + (scene.channelLength / 2 - scene.discs[0].x) * frame.pixelsPerUnit;
    INFO("wall pixel (" << px << ", " << py << ")");
    CHECK(near(pixel(frame.image, int(px), int(py)), grey, 2));
  }

  // The caption (white, top left) was drawn through FreeType: many bright pixels there.
  int bright = 0;
  for (int y = int(0.88 * kHeight); y < kHeight; ++y) {
    for (int x = 0; x < kWidth / 2; ++x) {
      const unsigned char* p = pixel(frame.image, x, y);
      if (p[0] > 200 && p[1] > 200 && p[2] > 200) ++bright;
    }
  }
  CHECK(bright > 300);
}

TEST_CASE("rendering the same scene twice gives identical pixels", "[render]") {
  forgetDisplay();
  const DemoScene scene = DemoScene::example();
  OffscreenContext context(kWidth, kHeight);
  const DemoFrame first = renderDemoScene(context, scene);
  const DemoFrame again = renderDemoScene(context, scene);  // a new window on the same context
  CHECK(samePixels(first.image, again.image));
  OffscreenContext other(kWidth, kHeight);
  const DemoFrame fresh = renderDemoScene(other, scene);  // and a new context
  CHECK(samePixels(first.image, fresh.image));
}

TEST_CASE("image comparison: identical frames agree, a moved disc does not", "[render]") {
  forgetDisplay();
  constexpr double kMaxError = 10.0;  // about ten pixels entirely wrong
  OffscreenContext context(kWidth, kHeight);
  DemoScene scene = DemoScene::example();
  const DemoFrame reference = renderDemoScene(context, scene);
  scene.discs[2].x += 6.0;  // one disc moved by 1.5 of its radii
  const DemoFrame moved = renderDemoScene(context, scene);

  // Images in memory.
  const ImageComparison same = compareImages(reference.image, reference.image);
  CHECK(same.sameSize);
  CHECK(same.error == 0.0);
  CHECK(same.within(kMaxError));

  // Rounding noise below the tolerance: a block of pixels off by 5 levels.
  auto noisy = vtkSmartPointer<vtkImageData>::New();
  noisy->DeepCopy(reference.image);
  for (int y = 300; y < 340; ++y) {
    for (int x = 600; x < 640; ++x) {
      auto* p = static_cast<unsigned char*>(noisy->GetScalarPointer(x, y, 0));
      for (int k = 0; k < 3; ++k) p[k] = static_cast<unsigned char>(p[k] > 128 ? p[k] - 5 : p[k] + 5);
    }
  }
  CHECK_FALSE(samePixels(noisy, reference.image));
  const ImageComparison rounding = compareImages(noisy, reference.image);
  CHECK(rounding.error == 0.0);
  CHECK(rounding.within(kMaxError));

  const ImageComparison differ = compareImages(moved.image, reference.image);
  INFO("error " << differ.error << " (raw " << differ.rawError << ")");
  CHECK(differ.sameSize);
  CHECK(differ.error > kMaxError);
  CHECK_FALSE(differ.within(kMaxError));
  // Still caught with vtkImageDifference's own, much looser, tolerance.
  CHECK(compareImages(moved.image, reference.image, 105).error > kMaxError);

  // PNG files, which round-trip exactly.
  TempDir dir;
  const std::string a = (dir.path / "reference.png").string();
  const std::string b = (dir.path / "moved.png").string();
  writePng(reference.image, a);
  writePng(moved.image, b);
  CHECK(samePixels(readPng(a), reference.image));
  CHECK(comparePngFiles(a, a).error == 0.0);
  CHECK(comparePngFiles(b, a).error > kMaxError);

  // A frame of another size never matches.
  OffscreenContext small(640, 360);
  const ImageComparison otherSize = compareImages(renderDemoScene(small, scene).image, reference.image);
  CHECK_FALSE(otherSize.sameSize);
  CHECK_FALSE(otherSize.within(kMaxError));
}
