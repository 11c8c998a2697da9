// The views of a run's colloids and deposits: the flow view with
// discs, the microscope view, the deposit kymograph and the montage, each
// against a 640 x 360 baseline from the hand-made scene of RenderViewScene.h.
// Moving one disc by its radius must fail the comparison; rendering the same
// scene twice must not.
#include <unistd.h>
#include <vtkImageData.h>

#include <catch2/catch.hpp>

#include "DepositKymograph.h"
#include "FlowView.h"
#include "HeadlessGL.h"
#include "ImageCompare.h"
#include "MicroscopeView.h"
#include "Montage.h"
#include "RenderTestSupport.h"
#include "RenderViewScene.h"

using namespace clogsim;
using namespace clogsim::render;
using Catch::Matchers::Contains;

namespace {

FlowViewOptions flowOptions() {
  FlowViewOptions o;
  o.valueMin = 0.0;
  o.valueMax = 0.1;
  o.wallThickness = 1.5;
  return o;
}

double grey(vtkImageData* im, int x, int y) {
  const auto* p = static_cast<const unsigned char*>(im->GetScalarPointer(x, y, 0));
  return (p[0] + p[1] + p[2]) / 3.0;
}

}  // namespace

TEST_CASE("flow view with discs matches its baseline - a disc moved by its radius does not",
          "[render][views][image]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  FlowView view(context, flowOptions());
  const auto image = view.render(test::sceneField(), test::sceneDiscs(), "t = 2500 t0   k/k0 = 0.91");
  const BaselineResult r = test::baselines().compare(image, "flow_view_discs");
  INFO(r.message);
  CHECK(r.passed);
  const double maxError = test::baselines().maxError;
  const ImageComparison again =
      compareImages(view.render(test::sceneField(), test::sceneDiscs(), "t = 2500 t0   k/k0 = 0.91"), image);
  CHECK(again.within(maxError));
  const ImageComparison moved = compareImages(
      view.render(test::sceneField(), test::sceneDiscs(test::kSceneR), "t = 2500 t0   k/k0 = 0.91"), image);
  INFO("one disc moved by its radius: error " << moved.error);
  CHECK_FALSE(moved.within(maxError));
  // Without discs the view is the plain flow view again (no legend, no discs).
  const ImageComparison none =
      compareImages(view.render(test::sceneField(), "t = 2500 t0   k/k0 = 0.91"), image);
  CHECK_FALSE(none.within(maxError));
}

TEST_CASE("flow view refuses a malformed disc set", "[render][views]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(320, 180);
  FlowView view(context, flowOptions());
  DiscSet d = test::sceneDiscs();
  d.state.pop_back();
  CHECK_THROWS_WITH(view.render(test::sceneField(), d, ""), Contains("disc set"));
  d = test::sceneDiscs();
  d.radius[0] = 0.0;
  CHECK_THROWS_WITH(view.render(test::sceneField(), d, ""), Contains("radius"));
}

TEST_CASE("microscope view matches its baseline - a disc moved by its radius does not",
          "[render][views][image]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  MicroscopeView view(context);
  const auto image = view.render(test::kSceneLx, test::kSceneLy, test::sceneDiscs(), "t = 2500 t0");
  const BaselineResult r = test::baselines().compare(image, "microscope_view");
  INFO(r.message);
  CHECK(r.passed);
  const double maxError = test::baselines().maxError;
  CHECK(compareImages(view.render(test::kSceneLx, test::kSceneLy, test::sceneDiscs(), "t = 2500 t0"), image)
            .error == 0.0);
  const ImageComparison moved = compareImages(
      view.render(test::kSceneLx, test::kSceneLy, test::sceneDiscs(test::kSceneR), "t = 2500 t0"), image);
  INFO("one disc moved by its radius: error " << moved.error);
  CHECK_FALSE(moved.within(maxError));
}

TEST_CASE("microscope view reads as a micrograph: dark discs on a bright field", "[render][views]") {
  MicroscopeOptions o;
  o.vignette = 0.0;
  const int w = 640, h = 360;
  const Micrograph m = micrograph(test::kSceneLx, test::kSceneLy, test::sceneDiscs(), o, w, h);
  // 80 a0 across 640 pixels: 8 pixels per a0, the channel 160 pixels high in the middle.
  CHECK(m.pixelsPerA0 == Approx(8.0));
  const double y0 = 0.5 * (h - 160);
  auto at = [&](double x, double y) {  // simulation coordinates
    return grey(m.image, static_cast<int>(y * 8.0), static_cast<int>(y0 + x * 8.0));
  };
  const double field = at(10.0, 38.0);           // open channel
  const double glass = at(-3.0, 38.0);           // the wall glass
  const double rim = at(1.5 + 0.8 * 1.5, 40.0);  // in a disc on the wall, off its centre
  const double deposit = at(1.5 + 5.2, 24.5);    // in the deposit
  INFO("field " << field << " glass " << glass << " disc " << rim << " deposit " << deposit);
  CHECK(field > 200);
  CHECK(glass < field - 8);
  CHECK(glass > 180);
  CHECK(rim < 0.6 * field);
  CHECK(deposit < 0.6 * field);
  // Grey scale, and a seeded grain: the same seed the same pixels, another seed others.
  const auto* p = static_cast<const unsigned char*>(m.image->GetScalarPointer(100, 100, 0));
  CHECK((p[0] == p[1] && p[1] == p[2]));
  o.grain = 0.03;
  const Micrograph g1 = micrograph(test::kSceneLx, test::kSceneLy, test::sceneDiscs(), o, w, h);
  const Micrograph g2 = micrograph(test::kSceneLx, test::kSceneLy, test::sceneDiscs(), o, w, h);
  o.grainSeed = 2;
  const Micrograph g3 = micrograph(test::kSceneLx, test::kSceneLy, test::sceneDiscs(), o, w, h);
  CHECK(compareImages(g1.image, g2.image, 0).rawError == compareImages(g2.image, g1.image, 0).rawError);
  int same12 = 0, same13 = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      same12 += grey(g1.image, x, y) == grey(g2.image, x, y);
      same13 += grey(g1.image, x, y) == grey(g3.image, x, y);
    }
  CHECK(same12 == w * h);
  CHECK(same13 < w * h / 2);
  // A window longer than the capillary is refused.
  o.windowLength = 100.0;
  CHECK_THROWS_WITH(micrograph(test::kSceneLx, test::kSceneLy, test::sceneDiscs(), o, w, h),
                    Contains("longer than"));
}

TEST_CASE("deposit kymograph matches its baseline", "[render][views][image]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  const auto image = renderDepositKymograph(context, test::sceneCoverage());
  const BaselineResult r = test::baselines().compare(image, "deposit_map");
  INFO(r.message);
  CHECK(r.passed);
  CoverageHistory bad = test::sceneCoverage();
  bad.wall[1].pop_back();
  CHECK_THROWS_WITH(renderDepositKymograph(context, bad), Contains("wall 1 has 11 rows for 12 times"));
}

TEST_CASE("montage of a window at four times matches its baseline", "[render][views][image]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  std::vector<MontageFrame> frames;
  for (int k = 0; k < 4; ++k) {
    // The deposit grows: the frame at time k shows the wall row and k layers on it.
    DiscSet all = test::sceneDiscs(), d;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const double layer = std::round((all.x[i] - test::kSceneR) / 2.6);
      if (all.state[i] == 2 && layer > k) continue;
      d.add(all.x[i], all.y[i] + (all.state[i] == 0 ? 4.0 * k : 0.0), all.radius[i],
            static_cast<DiscState>(all.state[i]));
    }
    frames.push_back({d, "t = " + std::to_string(1000 * k) + " t0"});
  }
  MontageOptions o;
  o.microscope.windowStart = 10.0;
  o.microscope.windowLength = 30.0;
  const auto image = renderMontage(context, test::kSceneLx, test::kSceneLy, frames, o);
  const BaselineResult r = test::baselines().compare(image, "montage");
  INFO(r.message);
  CHECK(r.passed);
  const MontageLayout lay = montageLayout(4, 30.0, test::kSceneLx, 640, 360, 20, 3);
  CHECK(lay.columns * lay.rows >= 4);
  CHECK_THROWS_WITH(renderMontage(context, test::kSceneLx, test::kSceneLy, {}, o), Contains("no frames"));
}
