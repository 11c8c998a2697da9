// The flow view: a hand-made speed field (a Poiseuille parabola with a slow
// patch, like a deposit's wake) against its baseline; another colour map and
// a moved patch are caught; bad fields and colour maps are refused. A 3-D
// slot's field file gives its layers one at a time (--slice-z).
#include <unistd.h>
#include <vtkImageData.h>

#include <catch2/catch.hpp>

#include "FlowView.h"
#include "HeadlessGL.h"
#include "ImageCompare.h"
#include "RenderTestSupport.h"
#include "RunFolder.h"
#include "TestSupport.h"
#include "geometry/DuctFlow.h"
#include "vtkio/VtkSlotWriter.h"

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

TEST_CASE("flow view of a 3-D slot's slice matches its baseline - another layer does not", "[render][flow][image][srd3d]") {
  // A 3-D field file of the clean 12 x 60 x 8 duct's series solution (slowed in
  // a band of rows), written as a 3-D run writes it, then read back layer by layer.
  ::unsetenv("DISPLAY");
  const int lx = 12, ly = 60, lz = 8;
  SlotFields f;
  f.nx = lx, f.ny = ly, f.nz = lz, f.samples = 1;
  const std::size_t n = static_cast<std::size_t>(lx) * ly * lz;
  for (auto* a : {&f.vx, &f.vy, &f.vz, &f.speed, &f.density, &f.temperature}) a->assign(n, 0.0);
  for (int iz = 0; iz < lz; ++iz)
    for (int iy = 0; iy < ly; ++iy)
      for (int ix = 0; ix < lx; ++ix) {
        const std::size_t c = (static_cast<std::size_t>(iz) * ly + iy) * lx + ix;
        f.vy[c] = f.speed[c] = duct_flow::velocity(ix + 0.5, iz + 0.5, lx, lz, 0.01, 1.0) * (iy >= 20 && iy < 26 ? 0.2 : 1.0);
        f.density[c] = 10.0;
        f.temperature[c] = 1.0;
      }
  const std::string dir = test::tempDir("slot-slice");
  const std::string path = dir + "/fields_000000000100.vti";
  Config config;
  config.box.lx = lx, config.box.ly = ly, config.box.lz = lz;
  writeSlotFieldFile(f, config, 100, path);

  const FlowField mid = readSpeedField(path), wall = readSpeedField(path, 0);
  REQUIRE(mid.nx == ly);
  REQUIRE(mid.ny == lx);
  // The mid-depth layer is layer lz / 2; its cells are the file's, in the view's order.
  for (int i : {0, 23, 59})
    for (int j : {0, 5, 11})
      CHECK(mid.values[static_cast<std::size_t>(i + ly * j)] ==
            Approx(f.speed[(static_cast<std::size_t>(lz / 2) * ly + i) * lx + j]).epsilon(1e-6));
  CHECK(wall.values[static_cast<std::size_t>(30 + ly * 6)] < 0.5 * mid.values[static_cast<std::size_t>(30 + ly * 6)]);
  CHECK_THROWS_WITH(readSpeedField(path, lz), Contains("outside the slot's depth"));

  FlowViewOptions o = fixedRange();
  o.valueMax = duct_flow::velocity(0.5 * lx, 0.5 * lz, lx, lz, 0.01, 1.0);
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  FlowView view(context, o);
  const auto image = view.render(mid, "t = 10 t0   slice z = 4.5 of 8 a0");
  const BaselineResult r = test::baselines().compare(image, "flow_view_slot_slice");
  INFO(r.message);
  CHECK(r.passed);
  const ImageComparison other = compareImages(view.render(wall, "t = 10 t0   slice z = 4.5 of 8 a0"), image);
  INFO("the wall layer: error " << other.error);
  CHECK_FALSE(other.within(test::baselines().maxError));
}
