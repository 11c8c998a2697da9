// The flow view: a hand-made speed field (a Poiseuille parabola with a slow
// patch, like a deposit's wake) against its baseline; another colour map and
// a moved patch are caught; bad fields and colour maps are refused.
#include <unistd.h>
#include <vtkImageData.h>

#include <catch2/catch.hpp>

#include "FlowView.h"
#include "HeadlessGL.h"
#include "ImageCompare.h"
#include "RenderTestSupport.h"

using namespace clogsim;
using namespace clogsim::render;
using Catch::Matchers::Contains;

namespace {

// 60 x 12 cells: v = 4 s (1 - s) across, slowed to a fifth in a 6 x 3 patch at the lower wall.
FlowField testField(int patchColumn = 20) {
  FlowField f;
  f.nx = 60;
  f.ny = 12;
  f.values.resize(static_cast<std::size_t>(f.nx * f.ny));
  for (int j = 0; j < f.ny; ++j) {
    const double s = (j + 0.5) / f.ny;
    for (int i = 0; i < f.nx; ++i) {
      const bool patch = i >= patchColumn && i < patchColumn + 6 && j < 3;
      f.values[static_cast<std::size_t>(i + f.nx * j)] = 0.1 * 4 * s * (1 - s) * (patch ? 0.2 : 1.0);
    }
  }
  return f;
}

FlowViewOptions fixedRange(const std::string& map = "viridis") {
  FlowViewOptions o;
  o.colourMap = map;
  o.valueMin = 0.0;
  o.valueMax = 0.1;
  o.wallThickness = 1.5;
  return o;
}

const char* kAnnotation = "t = 12.5 t0   k/k0 = 0.83";

}  // namespace

TEST_CASE("flow view matches its baseline - another colour map or a moved patch does not", "[render][flow][image]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  FlowView view(context, fixedRange());
  const auto image = view.render(testField(), kAnnotation);
  const BaselineResult r = test::baselines().compare(image, "flow_view");
  INFO(r.message);
  CHECK(r.passed);

  // The same view again, and a fresh view, give the same pixels.
  CHECK(compareImages(view.render(testField(), kAnnotation), image).error == 0.0);
  FlowView again(context, fixedRange());
  CHECK(compareImages(again.render(testField(), kAnnotation), image).error == 0.0);

  const double maxError = test::baselines().maxError;
  FlowView cool(context, fixedRange("coolwarm"));
  const ImageComparison otherMap = compareImages(cool.render(testField(), kAnnotation), image);
  INFO("other colour map: error " << otherMap.error);
  CHECK_FALSE(otherMap.within(maxError));

  const ImageComparison moved = compareImages(view.render(testField(23), kAnnotation), image);
  INFO("patch moved by half its length: error " << moved.error);
  CHECK_FALSE(moved.within(maxError));
  // Not tested: a changed annotation ("12.5" -> "13.0") scores about 0.1,
  // because vtkImageDifference's 2-pixel shift search matches thin glyph
  // strokes to their neighbours; the comparison is for shapes and colours.
}

TEST_CASE("flow view shows the field's colours between grey walls", "[render][flow]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  FlowView view(context, fixedRange("grey"));
  FlowField uniform = testField();
  std::fill(uniform.values.begin(), uniform.values.end(), 0.1);  // white in the grey map
  const auto image = view.render(uniform, "");
  int white = 0, wall = 0;
  int dims[3];
  image->GetDimensions(dims);
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0] * 3 / 4; ++x) {
      const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
      if (p[0] > 250 && p[1] > 250 && p[2] > 250) ++white;
      if (p[0] == 140 && p[1] == 140 && p[2] == 148) ++wall;
    }
  }
  // 60 x 12 cells fill 82 % of the width: about 525 x 105 pixels, walls 1.5 cells each.
  CHECK(white > 45000);
  CHECK(wall > 10000);
}

TEST_CASE("flow view refuses a mis-sized field and an unknown colour map", "[render][flow]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(320, 180);
  CHECK_THROWS_WITH(FlowView(context, fixedRange("jet")), Contains("unknown colour map 'jet'") && Contains("viridis"));
  FlowView view(context);
  FlowField f = testField();
  f.values.pop_back();
  CHECK_THROWS_WITH(view.render(f, ""), Contains("60 x 12 cells has 719 values"));
}
