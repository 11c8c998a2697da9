// The data of the study report (study/StudyReport.h, study/ReportPage.h) on
// the three small runs of tests/data/report_study: runs found and read,
// running and starting runs, bad input, Darcy sets, the table and the page.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "TestSupport.h"
#include "core/Errors.h"
#include "core/CsvTable.h"
#include "study/ReportPage.h"
#include "study/StudyReport.h"

using namespace clogsim;
using namespace clogsim::study;
namespace fs = std::filesystem;

namespace {
const std::string kStudy = CLOGSIM_SOURCE_DIR "/tests/data/report_study";
const std::string kLog = CLOGSIM_SOURCE_DIR "/pipelines/experiment/boek2008_10ulmin_reconstructed.csv";

// A copy of the test study to change.
std::string studyCopy(const std::string& name) {
  const std::string dir = test::tempDir(name);
  for (const char* run : {"eps02", "eps10", "eps20"})
    fs::copy(fs::path(kStudy) / run, fs::path(dir) / run, fs::copy_options::recursive);
  return dir;
}

void replaceIn(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = test::readText(file.string());
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  test::writeText(file.string(), text);
}
}  // namespace

TEST_CASE("report data: a study folder's runs, their parameters and outcomes", "[report]") {
  const std::vector<ReportRun> runs = collectRuns({kStudy});
  REQUIRE(runs.size() == 3);
  CHECK(runs[0].name == "eps02");
  CHECK(runs[1].name == "eps10");
  CHECK(runs[2].name == "eps20");
  for (const ReportRun& r : runs) {
    INFO(r.name);
    CHECK(r.finished);
    CHECK(r.hasConfig);
    CHECK(r.rows() == 61);
    CHECK(r.timeUnit == "h");
    CHECK(r.discs == 14);
    CHECK(r.lx == 20.0);
    CHECK(r.stepsDone == 15000);
    CHECK(r.duration() == Approx(1.298).epsilon(1e-3));
    CHECK(r.revision.rfind("clogsim ", 0) == 0);
    CHECK(r.outcome.finalKOverK0 > 0.3);
  }
  CHECK(runs[1].wall == "coated");
  CHECK(runs[1].epsCC == 10.0);
  CHECK(runs[2].peclet == Approx(10.0));
  CHECK(runs[0].label() == "2 kT, sticky, Pe 5");
  // The same runs given one by one, in the order given.
  const std::vector<ReportRun> two = collectRuns({kStudy + "/eps20", kStudy + "/eps02"});
  REQUIRE(two.size() == 2);
  CHECK(two[0].name == "eps20");
  // Two runs of one name from two studies are told apart by their study folder.
  const std::string other = test::tempDir("report-other-study");
  fs::copy(fs::path(kStudy) / "eps02", fs::path(other) / "eps02", fs::copy_options::recursive);
  const std::vector<ReportRun> both = collectRuns({kStudy + "/eps02/", other + "/eps02"});
  REQUIRE(both.size() == 2);
  CHECK(both[0].name == "report_study/eps02");
  CHECK(both[1].name == "report-other-study/eps02");
}

TEST_CASE("report data: a running run is reported with its rows, a starting one without, a report is ignored",
          "[report]") {
  const std::string dir = studyCopy("report-running");
  fs::remove(fs::path(dir) / "eps10" / "summary.txt");
  {  // a row being written: no newline yet
    std::ofstream f(fs::path(dir) / "eps10" / "timeseries.csv", std::ios::app);
    f << "15250,1525,1.3";
  }
  fs::create_directories(fs::path(dir) / "eps50");
  test::writeText(dir + "/eps50/units.toml", "seconds_per_time = 3.1\n");
  fs::create_directories(fs::path(dir) / "report" / "figures");
  test::writeText(dir + "/report/index.html", "<html></html>");
  const std::vector<ReportRun> runs = collectRuns({dir});
  REQUIRE(runs.size() == 4);
  CHECK(runs[1].name == "eps10");
  CHECK_FALSE(runs[1].finished);
  CHECK(runs[1].rows() == 61);
  CHECK(runs[3].name == "eps50");
  CHECK_FALSE(runs[3].hasConfig);
  CHECK_THAT(runs[3].note, Catch::Contains("no config.toml yet"));
  // A running run is in no Darcy set.
  CHECK(darcySets(runs).empty());
}

TEST_CASE("report data: bad input is one clear error", "[report]") {
  const std::string dir = test::tempDir("report-bad");
  fs::create_directories(dir + "/empty");
  fs::create_directories(dir + "/notrun/sub");
  test::writeText(dir + "/notrun/notes.txt", "x");
  test::writeText(dir + "/file.txt", "x");
  CHECK_THROWS_WITH(collectRuns({dir + "/absent"}), Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(collectRuns({dir + "/file.txt"}), Catch::Contains("is a file, not a run folder"));
  CHECK_THROWS_WITH(collectRuns({dir + "/empty"}), Catch::Contains("empty study folder"));
  CHECK_THROWS_WITH(collectRuns({dir + "/notrun"}), Catch::Contains("is not a run folder (no config.toml)"));
  CHECK_THROWS_WITH(collectRuns({}), Catch::Contains("needs a study folder or run folders"));
  CHECK_THROWS_WITH(collectRuns({kStudy + "/eps02", kStudy + "/eps02/"}), Catch::Contains("given twice"));
  CHECK_THROWS_AS(collectRuns({dir + "/empty"}), ConfigError);
}

TEST_CASE("report data: Darcy sets are one medium at several gradients, and mixed boxes are refused", "[report]") {
  const std::string dir = studyCopy("report-darcy");
  // eps20 again at half its Peclet number (the time series stays the Pe 10 one: the fit only needs two gradients).
  fs::copy(fs::path(dir) / "eps20", fs::path(dir) / "eps20_pe05", fs::copy_options::recursive);
  replaceIn(fs::path(dir) / "eps20_pe05" / "config.toml", "peclet = 10.0", "peclet = 5.0");
  std::vector<DarcySet> sets = darcySets(collectRuns({dir}));
  REQUIRE(sets.size() == 1);
  CHECK(sets[0].label == "20 kT, sticky");
  REQUIRE(sets[0].runs.size() == 2);
  REQUIRE(sets[0].fit);
  CHECK(sets[0].problem.empty());
  // Same flux at half the gradient: slope 0 (no Darcy flow, but a fit).
  CHECK(sets[0].fit->slope == Approx(0.0).margin(1e-9));

  // A third run of the same medium in a wider box: the set is refused, with both boxes named.
  fs::copy(fs::path(dir) / "eps20", fs::path(dir) / "eps20_wide", fs::copy_options::recursive);
  replaceIn(fs::path(dir) / "eps20_wide" / "config.toml", "lx = 20", "lx = 24");
  replaceIn(fs::path(dir) / "eps20_wide" / "config.toml", "peclet = 10.0", "peclet = 2.5");
  sets = darcySets(collectRuns({dir}));
  REQUIRE(sets.size() == 1);
  CHECK_FALSE(sets[0].fit);
  CHECK_THAT(sets[0].problem, Catch::Contains("different box sizes"));
  CHECK_THAT(sets[0].problem, Catch::Contains("24 x 60"));
}

TEST_CASE("report data: the table as CSV and the page, relative links only and no script", "[report]") {
  const std::vector<ReportRun> runs = collectRuns({kStudy});
  const LogComparison log = compareWithLog(kLog, runs);
  CHECK(log.compared.size() == 3);
  CHECK(log.ranking.size() == 3);
  // The table: '#' lines, a header of 22 columns, one row per run, ranked runs with their rank.
  const std::string csv = runsCsv(runs, log);
  std::istringstream lines(csv);
  std::vector<std::string> rows;
  for (std::string l; std::getline(lines, l);)
    if (!l.empty() && l[0] != '#') rows.push_back(l);
  REQUIRE(rows.size() == 4);
  CHECK(std::count(rows[0].begin(), rows[0].end(), ',') == 21);
  CHECK_THAT(rows[0], Catch::StartsWith("run,status,wall,eps_cc,peclet"));
  CHECK_THAT(rows[2], Catch::StartsWith("eps10,finished,coated,10,5,"));
  CHECK_THAT(rows[2], Catch::Contains(",wall layer,"));
  for (const std::string& r : rows) CHECK(std::count(r.begin(), r.end(), ',') == 21);

  ReportPageInput page;
  page.title = "test study";
  page.program = "clogsim test";
  page.runs = runs;
  page.log = log;
  page.logFile = "lab_log.csv";
  page.kPlot = ReportFigure{"figures/k_over_k0.png", "k", 1280, 720};
  page.grid = ReportFigure{"figures/runs_grid.png", "grid", 1280, 600};
  page.files.resize(runs.size());
  page.files[0].config = "runs/eps02/config.toml";
  page.files[0].movie = "runs/eps02/movie.mp4";
  const std::string html = reportHtml(page);
  CHECK_THAT(html, Catch::StartsWith("<!DOCTYPE html>"));
  CHECK_THAT(html, Catch::Contains("<img src=\"figures/k_over_k0.png\""));
  CHECK_THAT(html, Catch::Contains("href=\"runs/eps02/movie.mp4\""));
  CHECK_THAT(html, Catch::Contains("wall layer"));
  CHECK_THAT(html, Catch::Contains(describeOutcomeRule()));
  CHECK_THAT(html, Catch::Contains("RECONSTRUCTED"));
  CHECK(html.find("<script") == std::string::npos);
  const std::regex link("(src|href)=\"([^\"]*)\"");
  int links = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[2];
    INFO(target);
    CHECK(target.find("://") == std::string::npos);
    CHECK(target.front() != '/');
    ++links;
  }
  CHECK(links > 10);
  CHECK(htmlEscape("a<b & \"c\">") == "a&lt;b &amp; &quot;c&quot;&gt;");
}
