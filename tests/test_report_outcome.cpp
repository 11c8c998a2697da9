// The outcome rule of the study report (study/Outcome.h) on synthetic time
// series: one of each class, and the borderline cases the header documents;
// and on a run folder (classifyRun).
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "TestSupport.h"
#include "core/CsvTable.h"
#include "core/Errors.h"
#include "study/Outcome.h"

using namespace clogsim;
using namespace clogsim::study;

namespace {

// 101 rows, 0.1 h apart (0 to 10 h), 191 discs. `deposited(i)`, `blocked(i)`
// and `k(i)` give each row.
OutcomeColumns series(const std::function<double(int)>& deposited, const std::function<bool(int)>& blocked,
                      const std::function<double(int)>& k) {
  OutcomeColumns c;
  for (int i = 0; i <= 100; ++i) {
    c.time.push_back(0.1 * i);
    c.deposited.push_back(deposited(i));
    c.free.push_back(191.0 - deposited(i));
    c.blocked.push_back(blocked(i) ? 1.0 : 0.0);
    // A little noise of the size of the thermal scatter of k/k0 (1.4 %).
    c.kOverK0.push_back(k(i) + 0.014 * std::sin(1.7 * i));
  }
  return c;
}

auto never = [](int) { return false; };
auto clean = [](int) { return 1.0; };
// Deposits growing to 80 discs by 5 h, then steady.
auto growing = [](int i) { return std::min(80.0, 16.0 * 0.1 * i); };

}  // namespace

TEST_CASE("report outcome: one synthetic run of each class is classified as it should be", "[report][outcome]") {
  SECTION("never deposited: no deposit") {
    const OutcomeResult r = classifyOutcome(series([](int) { return 0.0; }, never, clean));
    CHECK(r.outcome == Outcome::NoDeposit);
    CHECK(r.blockedRows == 0);
    CHECK(r.blockedTime == 0.0);
    CHECK(std::isnan(r.firstBlockedTime));
    CHECK(r.finalDepositedFraction == 0.0);
    CHECK(r.finalKOverK0 == Approx(1.0).margin(0.01));
  }
  SECTION("a steady layer that never blocks: wall layer") {
    const OutcomeResult r = classifyOutcome(series(growing, never, [](int i) { return 1.0 - 0.002 * i; }));
    CHECK(r.outcome == Outcome::WallLayer);
    CHECK(r.finalDepositedFraction == Approx(80.0 / 191.0));
    // The final window is 9 to 10 h: k/k0 = 1 - 0.02 t averaged there, 0.81.
    CHECK(r.finalWindowStart == Approx(9.0));
    CHECK(r.finalKOverK0 == Approx(0.81).margin(0.01));
  }
  SECTION("blocked from 4 to 6 h, then free again: transient blockage") {
    const auto blocked = [](int i) { return i >= 40 && i < 60; };
    const OutcomeResult r =
        classifyOutcome(series(growing, blocked, [&](int i) { return blocked(i) ? 0.3 : 0.7; }));
    CHECK(r.outcome == Outcome::TransientBlockage);
    CHECK(r.blockages == 1);
    CHECK(r.blockedRows == 20);
    CHECK(r.blockedTime == Approx(2.0));  // rows 40..59 each hold 0.1 h
    CHECK(r.firstBlockedTime == Approx(4.0));
    CHECK_FALSE(r.endsBlocked);
    CHECK(r.finalBlockedFraction == 0.0);
  }
  SECTION("blocked from 7 h to the end: permanent blockage") {
    const OutcomeResult r = classifyOutcome(series(growing, [](int i) { return i >= 70; }, clean));
    CHECK(r.outcome == Outcome::PermanentBlockage);
    CHECK(r.endsBlocked);
    CHECK(r.blockedTime == Approx(3.0));  // rows 70..99; the last row adds nothing
    CHECK(r.finalBlockedFraction == Approx(1.0));
  }
}

TEST_CASE("report outcome: borderline cases go where the rule says", "[report][outcome]") {
  SECTION("a blockage at the very last row is permanent") {
    const OutcomeResult r = classifyOutcome(series(growing, [](int i) { return i == 100; }, clean));
    CHECK(r.outcome == Outcome::PermanentBlockage);
    CHECK(r.blockedTime == 0.0);
  }
  SECTION("a plug whose spanning flag flickers in the final window, open at the last row, is permanent") {
    // From 9 h on: blocked, blocked, open, ... (two of every three rows), open at 10 h.
    const OutcomeResult r =
        classifyOutcome(series(growing, [](int i) { return i >= 90 && i < 100 && i % 3 != 2; }, clean));
    CHECK_FALSE(r.endsBlocked);
    CHECK(r.finalBlockedFraction >= OutcomeRule::kPermanentFraction);
    CHECK(r.outcome == Outcome::PermanentBlockage);
  }
  SECTION("blocked for less than half of the final window and open at the end is transient") {
    const OutcomeResult r = classifyOutcome(series(growing, [](int i) { return i >= 92 && i < 96; }, clean));
    CHECK(r.finalBlockedFraction == Approx(0.4));
    CHECK(r.outcome == Outcome::TransientBlockage);
  }
  SECTION("one blocked row early on is a transient blockage") {
    const OutcomeResult r = classifyOutcome(series(growing, [](int i) { return i == 30; }, clean));
    CHECK(r.outcome == Outcome::TransientBlockage);
    CHECK(r.blockedTime == Approx(0.1));
  }
  SECTION("k/k0 at a tenth counts as blocked when discs are deposited, even without a spanning deposit") {
    const OutcomeResult r = classifyOutcome(series(growing, never, [](int i) { return i >= 80 ? 0.05 : 0.9; }));
    CHECK(r.outcome == Outcome::PermanentBlockage);
    CHECK(r.firstBlockedTime == Approx(8.0));
    // Switched off, the same series is a wall layer.
    OutcomeRule rule;
    rule.blockedKOverK0 = 0.0;
    CHECK(classifyOutcome(series(growing, never, [](int i) { return i >= 80 ? 0.05 : 0.9; }), rule).outcome ==
          Outcome::WallLayer);
  }
  SECTION("low k/k0 without deposits (a run started from rest) does not count") {
    const OutcomeResult r =
        classifyOutcome(series([](int) { return 0.0; }, never, [](int i) { return std::min(1.0, 0.1 * i); }));
    CHECK(r.outcome == Outcome::NoDeposit);
    CHECK(r.blockedRows == 0);
  }
  SECTION("a narrowest open width below one cell counts as blocked; the column is optional") {
    OutcomeColumns c = series(growing, never, clean);
    for (int i = 0; i <= 100; ++i) c.openWidth.push_back(i >= 50 && i < 60 ? 0.4 : 20.0);
    const OutcomeResult r = classifyOutcome(c);
    CHECK(r.outcome == Outcome::TransientBlockage);
    CHECK(r.blockedTime == Approx(1.0));
    c.openWidth.clear();
    CHECK(classifyOutcome(c).outcome == Outcome::WallLayer);
  }
  SECTION("deposits that all detach again end as no deposit") {
    const OutcomeResult r =
        classifyOutcome(series([](int i) { return i < 50 ? 0.4 * i : std::max(0.0, 20.0 - 0.5 * (i - 50)); },
                               never, clean));
    CHECK(r.outcome == Outcome::NoDeposit);
  }
  SECTION("just below and at the deposit threshold") {
    // 3 of 191 discs = 1.6 %: no deposit; 4 = 2.1 %: wall layer.
    CHECK(classifyOutcome(series([](int) { return 3.0; }, never, clean)).outcome == Outcome::NoDeposit);
    CHECK(classifyOutcome(series([](int) { return 4.0; }, never, clean)).outcome == Outcome::WallLayer);
  }
  SECTION("a run without discs is no deposit") {
    OutcomeColumns c = series([](int) { return 0.0; }, never, clean);
    for (double& f : c.free) f = 0.0;
    CHECK(classifyOutcome(c).outcome == Outcome::NoDeposit);
  }
  SECTION("a single row") {
    OutcomeColumns c;
    c.time = {0.0};
    c.deposited = {5.0};
    c.free = {5.0};
    c.blocked = {1.0};
    const OutcomeResult r = classifyOutcome(c);
    CHECK(r.outcome == Outcome::PermanentBlockage);
    CHECK(r.finalDepositedFraction == 0.5);
    CHECK(std::isnan(r.finalKOverK0));
  }
}

TEST_CASE("report outcome: bad columns and thresholds are refused, and the rule text names its thresholds",
          "[report][outcome]") {
  OutcomeColumns c = series(growing, never, clean);
  c.free.pop_back();
  CHECK_THROWS_WITH(classifyOutcome(c), Catch::Contains("column free has 100 rows"));
  CHECK_THROWS_WITH(classifyOutcome(OutcomeColumns{}), Catch::Contains("no rows"));
  c = series(growing, never, clean);
  c.time[10] = 0.0;
  CHECK_THROWS_WITH(classifyOutcome(c), Catch::Contains("must not decrease"));
  OutcomeRule bad;
  bad.finalWindow = 0.0;
  CHECK_THROWS_AS(classifyOutcome(series(growing, never, clean), bad), std::invalid_argument);

  const std::string text = describeOutcomeRule();
  CHECK_THAT(text, Catch::Contains("below 1 a0"));
  CHECK_THAT(text, Catch::Contains("at or below 0.1"));
  CHECK_THAT(text, Catch::Contains("last 10 %"));
  CHECK_THAT(text, Catch::Contains("at least 50 %"));
  CHECK_THAT(text, Catch::Contains("at least 2 %"));
  CHECK(std::string(outcomeName(Outcome::TransientBlockage)) == "transient blockage");
}

TEST_CASE("report outcome: the columns of a timeseries.csv, in hours when calibrated", "[report][outcome]") {
  const std::string head = "step,time,time_h,k_over_k0,deposited,free,largest_cluster,blocked,detachments\n";
  std::string unit;
  const OutcomeColumns h =
      outcomeColumns(CsvTable::parse(head + "0,0,0,1,0,4,1,0,0\n10,1,0.5,0.9,2,2,2,0,0\n", "a.csv"), &unit);
  CHECK(unit == "h");
  CHECK(h.time == std::vector<double>{0.0, 0.5});
  CHECK(h.openWidth.empty());
  const OutcomeColumns t =
      outcomeColumns(CsvTable::parse(head + "0,0,nan,1,0,4,1,0,0\n10,1,nan,0.9,2,2,2,0,0\n", "b.csv"), &unit);
  CHECK(unit == "t0");
  CHECK(t.time == std::vector<double>{0.0, 1.0});
  const OutcomeColumns w = outcomeColumns(
      CsvTable::parse("time,deposited,free,blocked,open_width\n0,0,4,0,30\n1,2,2,0,0.5\n", "c.csv"), &unit);
  CHECK(w.openWidth.size() == 2);
  CHECK(w.kOverK0.empty());
  CHECK_THROWS_WITH(outcomeColumns(CsvTable::parse("time,free\n0,1\n", "d.csv")), Catch::Contains("deposited"));
}

TEST_CASE("report outcome: a run folder, finished or still writing its time series", "[report][outcome]") {
  const std::string study = CLOGSIM_SOURCE_DIR "/tests/data/report_study";
  std::string unit;
  const OutcomeResult coated = classifyRun(study + "/eps10", {}, &unit);
  CHECK(unit == "h");
  CHECK(coated.outcome == Outcome::WallLayer);
  CHECK(coated.blockedRows == 0);
  CHECK(coated.finalKOverK0 > 0.3);
  // A copy with a row being written: the partial last line is left out.
  const std::string dir = test::tempDir("outcome-run");
  const std::string full = test::readText(study + "/eps10/timeseries.csv");
  test::writeText(dir + "/timeseries.csv", full + "15250,1525,1.3");
  CHECK(readRunTimeSeries(dir).rows() == readRunTimeSeries(study + "/eps10").rows());
  CHECK(classifyRun(dir).finalDepositedFraction == Approx(coated.finalDepositedFraction));
  // A run with only its header so far has nothing to classify; a folder without a series is an IoError.
  test::writeText(dir + "/timeseries.csv", full.substr(0, full.find("\n0,") + 1));
  CHECK(readRunTimeSeries(dir).rows() == 0);
  CHECK_THROWS_AS(classifyRun(dir), std::invalid_argument);
  CHECK_THROWS_AS(classifyRun(dir + "/absent"), IoError);
}
