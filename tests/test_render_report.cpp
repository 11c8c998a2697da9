// The study report (`clogsim report`): its two composite figures against PNG
// baselines (drawn from the frozen runs of tests/data/report_study), and the
// whole command on three short runs, the page loaded in headless Chromium.
#include <unistd.h>
#include <vtkImageData.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <regex>
#include <set>

#include "ChromiumPage.h"
#include "HeadlessGL.h"
#include "ImageIO.h"
#include "LinePlot.h"
#include "RenderTestSupport.h"
#include "ReportFigures.h"
#include "TestSupport.h"
#include "study/ExperimentLog.h"
#include "study/StudyReport.h"

using namespace clogsim;
using namespace clogsim::render;
namespace fs = std::filesystem;

namespace {
const std::string kStudy = CLOGSIM_SOURCE_DIR "/tests/data/report_study";
const std::string kLog = CLOGSIM_SOURCE_DIR "/pipelines/experiment/boek2008_10ulmin_reconstructed.csv";

// Three short runs of a small calibrated capillary (a second or two each).
void shortRun(const std::string& dir, const std::string& eps, const std::string& wall, const std::string& pe) {
  const std::string args =
      "run -q -c " CLOGSIM_SOURCE_DIR "/pipelines/study/base.toml -c " CLOGSIM_SOURCE_DIR
      "/pipelines/study/calibration.toml --set box.lx=20 --set box.ly=60 --set colloids.count=12"
      " --set colloids.area_fraction=0 --set flow.k0=analytic --set run.steps=600 --set run.warmup=200"
      " --set output.interval=50 --set output.vtk_interval=200 --set output.checkpoint_interval=0"
      " --set colloids.eps_cc=" + eps + " --set colloids.wall=" + wall + " --set flow.peclet=" + pe + " -o " + dir;
  REQUIRE(test::runClogsim(args) == 0);
}
}  // namespace

TEST_CASE("report figures: the combined k/k0 plot of a study matches its baseline", "[render][report][image]") {
  ::unsetenv("DISPLAY");
  const std::vector<study::ReportRun> runs = study::collectRuns({kStudy});
  const study::ExperimentLog log = study::ExperimentLog::read(kLog);
  const PlotSpec spec = studyPlot(runs, RunColumn::KOverK0, &log, nullptr);
  // Three curves off the legend; the key: three eps_cc, two walls, two Peclet numbers, the log.
  int curves = 0;
  std::vector<std::string> legend;
  for (const PlotSeries& s : spec.series) {
    if (!s.inLegend) ++curves;
    else legend.push_back(s.label);
  }
  CHECK(curves == 3);
  CHECK(legend == std::vector<std::string>{"eps_cc 2 kT", "eps_cc 10 kT", "eps_cc 20 kT", "coated walls",
                                           "sticky walls", "Pe 5", "Pe 10",
                                           "lab: boek2008_10ulmin_reconstructed.csv"});
  CHECK(spec.xTitle == "time (h)");
  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  const BaselineResult r = test::baselines().compare(renderPlot(context, spec), "report_k_over_k0");
  INFO(r.message);
  CHECK(r.passed);
}

TEST_CASE("report figures: the grid of every run's last microscope view matches its baseline",
          "[render][report][image]") {
  ::unsetenv("DISPLAY");
  const std::vector<study::ReportRun> runs = study::collectRuns({kStudy});
  std::vector<GridTile> tiles;
  for (const study::ReportRun& r : runs) tiles.push_back(runGridTile(r));
  REQUIRE(tiles.size() == 3);
  CHECK(tiles[0].hasDiscs);
  CHECK(tiles[0].discs.x.size() == 14);
  CHECK(tiles[1].label == "10 kT, coated, Pe 5   t = 1.3 h");
  CHECK(runGridTile(runs[1], true).label == "eps10: 10 kT, coated, Pe 5   t = 1.3 h");
  const GridLayout lay = runGridLayout(tiles, test::kBaselineWidth, 900);
  CHECK(lay.columns == 1);
  CHECK(lay.rows == 3);
  OffscreenContext context(lay.width, lay.height);
  const BaselineResult r =
      test::baselines().compare(renderRunGrid(context, tiles, lay, "last saved step of every run"), "report_run_grid");
  INFO(r.message);
  CHECK(r.passed);
  // A tile without colloids says so instead of drawing an empty capillary.
  GridTile none;
  none.lx = 20;
  none.ly = 60;
  none.label = "x: no saved colloid step yet";
  tiles.push_back(none);
  const GridLayout four = runGridLayout(tiles, 640, 832);
  OffscreenContext c4(four.width, four.height);
  CHECK(renderRunGrid(c4, tiles, four, "four")->GetDimensions()[1] == four.height);
}

TEST_CASE("report figures: Darcy plot and plots without data", "[render][report]") {
  CHECK_THROWS_AS(darcyPlot({}), std::invalid_argument);
  study::DarcySet s;
  s.label = "5 kT, sticky";
  s.points = {{"a", 0.01, 1.0, 0.01, 20, 60}, {"b", 0.02, 2.0, 0.02, 20, 60}};
  s.fit = study::fitDarcy(s.points);
  const PlotSpec d = darcyPlot({s});
  REQUIRE(d.series.size() == 2);
  CHECK(d.series[1].label == "slope 1.000 +- 0.020");
  CHECK(d.series[1].y[1] - d.series[1].y[0] == Approx(std::log10(2.0)));
  CHECK_THROWS_AS(studyPlot({}, RunColumn::Deposited, nullptr, nullptr), std::invalid_argument);
}

TEST_CASE("report: clogsim report on three short runs writes a page Chromium shows with every image and no error",
          "[render][report]") {
  ::unsetenv("DISPLAY");
  const std::string dir = test::tempDir("report-e2e");
  const std::string study = dir + "/study";
  shortRun(study + "/eps02", "2", "sticky", "5");
  shortRun(study + "/eps10", "10", "coated", "5");
  shortRun(study + "/eps20", "20", "sticky", "10");
  test::writeText(study + "/eps20/movie.mp4", "not really a movie");  // copied and linked, never loaded
  std::string out, err;
  REQUIRE(test::runClogsim("report " + study + " --log " + kLog, &out, &err) == 0);
  INFO(out << err);
  CHECK_THAT(out, Catch::Contains("3 runs (3 finished, 0 running)"));
  const std::string report = study + "/report";
  const std::string html = test::readText(report + "/index.html");
  REQUIRE(!html.empty());
  CHECK(fs::exists(report + "/runs/eps20/movie.mp4"));
  CHECK(fs::exists(report + "/runs/eps02/config.toml"));
  CHECK(fs::exists(report + "/runs.csv"));
  CHECK(fs::exists(report + "/lab_log.csv"));
  // Every image of the page exists and decodes.
  const std::regex img("<img src=\"([^\"]+)\"");
  std::set<std::string> images;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it)
    images.insert((*it)[1]);
  CHECK(images.size() == 7);  // k/k0, deposited, largest cluster, grid, three kymographs
  for (const std::string& src : images) {
    INFO(src);
    const auto png = readPng(report + "/" + src);
    CHECK(png->GetDimensions()[0] >= 640);
  }

  // The page in a browser: nothing fails to load, no error, every image decoded.
  fs::create_directories(CLOGSIM_BINARY_DIR "/report-test");
  const std::string shot = CLOGSIM_BINARY_DIR "/report-test/screenshot.png";
  fs::remove(shot);
  const test::PageCheck page = test::loadInChromium(report + "/index.html", shot);
  INFO(page.failure);
  REQUIRE(page.failure.empty());
  for (const std::string& f : page.failedRequests) FAIL_CHECK("failed request: " << f);
  for (const std::string& e : page.errors) FAIL_CHECK("error: " << e);
  for (const std::string& b : page.brokenImages) FAIL_CHECK("image not decoded: " << b);
  CHECK(page.images == 7);
  CHECK_THAT(page.title, Catch::Contains("clogsim study report"));
  CHECK(page.pageHeight > 2000);
  const auto screenshot = readPng(shot);  // kept in the build folder to look at
  CHECK(screenshot->GetDimensions()[0] == 1400);

  // A run still in progress is reported as running, and the earlier report is replaced.
  fs::remove(study + "/eps10/summary.txt");
  REQUIRE(test::runClogsim("report " + study, &out, &err) == 0);
  CHECK_THAT(out, Catch::Contains("3 runs (2 finished, 1 running)"));
  CHECK_THAT(test::readText(report + "/index.html"), Catch::Contains("<b>running</b>"));
  CHECK_FALSE(fs::exists(report + "/lab_log.csv"));
  for (const auto& e : fs::directory_iterator(study))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("report: bad input on the command line is one error line and writes nothing", "[render][report]") {
  const std::string dir = test::tempDir("report-cli");
  fs::create_directories(dir + "/empty");
  fs::create_directories(dir + "/notrun");
  test::writeText(dir + "/notrun/notes.txt", "x");
  std::string out, err;
  auto refused = [&](const std::string& args, const std::string& message) {
    INFO(args);
    CHECK(test::runClogsim("report " + args, &out, &err) == 2);
    CHECK_THAT(err, Catch::StartsWith("clogsim: error: ") && Catch::Contains(message));
    CHECK(test::lineCount(err) == 1);
  };
  refused(dir + "/notrun", "is not a run folder");
  refused(dir + "/empty", "empty study folder");
  refused(dir + "/absent", "does not exist");
  refused(kStudy + " --log " + dir + "/notrun/notes.txt", "--log");
  refused(kStudy + " -o " + dir + "/notrun", "is not a clogsim report");
  CHECK_FALSE(fs::exists(dir + "/report"));
  CHECK(fs::exists(dir + "/notrun/notes.txt"));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2);  // empty, notrun

  // Runs of different boxes in one Darcy set: the report is written, with one warning naming both.
  const std::string mixed = dir + "/mixed";
  fs::create_directories(mixed);
  fs::copy(kStudy + "/eps20", mixed + "/eps20", fs::copy_options::recursive);
  fs::copy(kStudy + "/eps20", mixed + "/eps20_wide", fs::copy_options::recursive);
  std::string cfg = test::readText(mixed + "/eps20_wide/config.toml");
  cfg.replace(cfg.find("lx = 20"), 7, "lx = 24");
  cfg.replace(cfg.find("peclet = 10.0"), 13, "peclet = 5.0");
  test::writeText(mixed + "/eps20_wide/config.toml", cfg);
  REQUIRE(test::runClogsim("report " + mixed + " -o " + dir + "/mixed_report", &out, &err) == 0);
  CHECK_THAT(err, Catch::StartsWith("clogsim: warning: Darcy set '20 kT, sticky': runs with different box sizes"));
  CHECK(test::lineCount(err) == 1);
  CHECK_THAT(test::readText(dir + "/mixed_report/index.html"), Catch::Contains("no curve: runs with different box"));
}
