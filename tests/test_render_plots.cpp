// Plots: drawn from the tiny CSVs in tests/data/, compared with PNG baselines,
// and a visible change (a moved point, another colour) is caught.
#include <unistd.h>
#include <vtkImageData.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "HeadlessGL.h"
#include "ImageCompare.h"
#include "LinePlot.h"
#include "RenderTestSupport.h"
#include "RunPlots.h"
#include "core/CsvTable.h"

using namespace clogsim;
using namespace clogsim::render;
using Catch::Matchers::Contains;

namespace {
const std::string kData = CLOGSIM_SOURCE_DIR "/tests/data/";

PlotSpec seriesWithOverlay() {
  SeriesPlotOptions o;
  o.y = {"mean_vy"};
  PlotSpec spec = seriesPlot(CsvTable::read(kData + "timeseries_small.csv"), o);
  addOverlay(spec, CsvTable::read(kData + "experiment_small.csv"), "time", "mean_vy", "experiment");
  return spec;
}
}  // namespace

TEST_CASE("plot specs take their units from the CSV comments", "[render][plot]") {
  const CsvTable series = CsvTable::read(kData + "timeseries_small.csv");
  CHECK(unitOf(series, "time") == "t0");
  CHECK(unitOf(series, "mean_vy") == "a0/t0");
  CHECK(unitOf(series, "step") == "collision steps");
  CHECK(axisTitle(series, "temperature") == "temperature (kT)");
  const CsvTable profile = CsvTable::read(kData + "profile_small.csv");
  CHECK(unitOf(profile, "x") == "a0");
  CHECK(unitOf(profile, "vy_fit") == "a0/t0");

  const PlotSpec p = profilePlot(profile);
  REQUIRE(p.series.size() == 3);
  // The parabolas are drawn on a fine grid through the same values.
  REQUIRE(p.series[0].x.size() == 200);
  CHECK(p.series[0].x.front() == 0.5);
  CHECK(p.series[0].x.back() == Approx(11.5));
  CHECK(p.series[0].y.front() == Approx(profile.column("vy_analytic").front()).epsilon(1e-4));
  CHECK(p.series[2].x.size() == 12);  // the measurement as it is
  CHECK(p.xTitle.find("(a0)") != std::string::npos);
  CHECK(p.yTitle.find("(a0/t0)") != std::string::npos);
  const PlotSpec s = seriesWithOverlay();
  REQUIRE(s.series.size() == 2);
  CHECK(s.series[1].label == "experiment");
  CHECK(s.series[1].x.size() == 6);  // the overlay keeps its own x values

  SeriesPlotOptions bad;
  bad.y = {"k_over_k0"};
  CHECK_THROWS_WITH(seriesPlot(series, bad), Contains("no column 'k_over_k0'"));
}

TEST_CASE("profile plot matches its baseline - a moved point does not", "[render][plot][image]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  PlotSpec spec = profilePlot(CsvTable::read(kData + "profile_small.csv"));
  const auto image = renderPlot(context, spec);
  const BaselineResult r = test::baselines().compare(image, "plot_profile");
  INFO(r.message);
  CHECK(r.passed);

  // Drawing it again gives the same pixels.
  CHECK(compareImages(renderPlot(context, spec), image).error == 0.0);

  // One simulation point raised by a tenth of the peak velocity fails the
  // baseline, and the failure leaves the rendered and the difference image.
  spec.series[2].y[3] += 0.006;
  const std::string failures = CLOGSIM_BINARY_DIR "/image-failures/expected-to-fail";
  std::filesystem::remove_all(failures);
  BaselineCheck readOnly(CLOGSIM_SOURCE_DIR "/tests/baselines", failures);
  readOnly.update = false;  // even under CLOGSIM_UPDATE_BASELINES=1
  const BaselineResult moved = readOnly.compare(renderPlot(context, spec), "plot_profile");
  INFO(moved.message);
  CHECK_FALSE(moved.passed);
  CHECK(moved.error > readOnly.maxError);
  CHECK(std::filesystem::exists(failures + "/plot_profile.png"));
  CHECK(std::filesystem::exists(failures + "/plot_profile.diff.png"));
}

TEST_CASE("series plot with an overlay matches its baseline - another colour does not", "[render][plot][image]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  PlotSpec spec = seriesWithOverlay();
  const auto image = renderPlot(context, spec);
  const BaselineResult r = test::baselines().compare(image, "plot_series");
  INFO(r.message);
  CHECK(r.passed);

  spec.series[0].colour = paletteColour(3);
  const auto recoloured = renderPlot(context, spec);
  const ImageComparison c = compareImages(recoloured, image);
  INFO("error " << c.error);
  CHECK_FALSE(c.within(test::baselines().maxError));
}

TEST_CASE("a plot of nothing is refused", "[render][plot]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  PlotSpec empty;
  CHECK_THROWS_AS(renderPlot(context, empty), std::invalid_argument);
  PlotSpec ragged;
  ragged.add("r", {1, 2, 3}, {1, 2});
  CHECK_THROWS_WITH(renderPlot(context, ragged), Contains("3 x and 2 y"));
}
