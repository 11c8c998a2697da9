// Matching runs to a laboratory log: synthetic runs with known k/k0 curves, a
// noisy log made from one of them, and the ranking must find it.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "TestSupport.h"
#include "core/Files.h"
#include "study/ExperimentLog.h"
#include "study/Matching.h"

using namespace clogsim;
using namespace clogsim::study;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// k/k0 of the synthetic run with well depth eps: decays to 0.2 with a time
// constant of 30/eps hours (deeper wells clog faster).
double syntheticK(double eps, double hours) { return 0.2 + 0.8 * std::exp(-hours * eps / 30.0); }

// A run folder as clogsim writes one: config.toml, timeseries.csv (time in t0,
// mean_vy), units.toml with 10 s per t0. `hours`: its length.
std::string writeRun(const fs::path& root, double eps, double hours, bool withUnitsToml = true) {
  std::ostringstream name;
  name << "eps" << eps;
  const fs::path d = root / name.str();
  fs::create_directories(d);
  test::writeText(d / "config.toml", "# clogsim test run\n[run]\nsteps = 100\n\n[colloids]\neps_cc = " +
                                   std::to_string(eps) + "\nmd_steps = 10\n");
  const double spt = 10.0;  // s per t0
  std::ostringstream ts;
  ts << "# units: t0\n# time: t0; mean_vy: a0/t0\nstep,time,mean_vy\n";
  const int n = static_cast<int>(hours * 3600.0 / spt / 36.0);  // a row every 36 t0 = 0.1 h
  for (int i = 0; i <= n; ++i) {
    const double t = 36.0 * i;
    ts << i * 360 << "," << t << "," << 0.02 * syntheticK(eps, t * spt / 3600.0) << "\n";
  }
  test::writeText(d / "timeseries.csv", ts.str());
  if (withUnitsToml) test::writeText(d / "units.toml", "seconds_per_time = 10.0\nsource = \"given\"\n");
  return d.string();
}

// A constant-flow-rate log of the eps run: dP = dP0 / k, with +-2 % uniform
// noise from a fixed seed, every 0.05 h for 8 h.
std::string noisyLog(double eps) {
  std::mt19937 gen(20081234);
  std::ostringstream os;
  os << "# synthetic log of the eps = " << eps << " run\ntime_h,dp_psi,q_ul_min\n";
  for (int i = 0; i <= 160; ++i) {
    const double h = 0.05 * i;
    const double noise = 0.04 * (static_cast<double>(gen()) / 4294967296.0 - 0.5);
    os << h << "," << 0.5 / syntheticK(eps, h) * (1.0 + noise) << ",10\n";
  }
  return os.str();
}

}  // namespace

TEST_CASE("the comparison ranks the run a noisy log was made from first", "[matching]") {
  const fs::path root = test::tempDir("matching-rank");
  std::vector<SimulationRun> runs;
  for (double eps : {2.0, 5.0, 10.0, 20.0, 50.0})
    runs.push_back(SimulationRun::load(writeRun(root, eps, 10.0)));
  CHECK(runs[2].epsCC == 10.0);
  CHECK(runs[2].timeSource == "units.toml");
  CHECK(runs[2].kSource == "mean_vy");
  CHECK(runs[2].kOverK0.front() == Approx(1.0));
  CHECK(runs[2].time.back() == Approx(36000.0));

  const ExperimentLog log = ExperimentLog::parse(noisyLog(10.0), "synthetic.csv");
  const MatchOptions options;
  const std::vector<MatchResult> ranking = rankRuns(log, runs, options);
  REQUIRE(ranking.size() == 5);
  CHECK(runs[ranking[0].run].epsCC == 10.0);
  for (const MatchResult& r : ranking) {
    CHECK(r.ranked);
    CHECK(r.overlapHours == Approx(8.0));
    CHECK(r.samples == 161);
  }
  CHECK(ranking[0].distance < 0.02);  // the noise alone
  CHECK(ranking[1].distance > 3 * ranking[0].distance);
  const auto best = bestEps(ranking, runs);
  REQUIRE(best);
  CHECK(best->best.epsCC == 10.0);
  REQUIRE(best->lower);
  REQUIRE(best->higher);
  CHECK(best->lower->epsCC == 5.0);
  CHECK(best->higher->epsCC == 20.0);

  const std::string text = rankingText(log, ranking, runs, options);
  CHECK_THAT(text, Contains("best eps_cc = 10 kT") && Contains("next smaller eps_cc: 5 kT") &&
                       Contains("next larger eps_cc:  20 kT") && Contains("RMS"));
  const std::string csv = rankingCsv(log, ranking, runs, options);
  CHECK_THAT(csv, Contains("rank,run,eps_cc,distance,overlap_h,samples,time_source,k_source\n1,eps10,10,"));
}

TEST_CASE("runs that overlap the log too little are listed, not ranked", "[matching]") {
  const fs::path root = test::tempDir("matching-overlap");
  const ExperimentLog log = ExperimentLog::parse(noisyLog(10.0), "synthetic.csv");
  std::vector<SimulationRun> runs = {SimulationRun::load(writeRun(root / "short", 10.0, 0.5)),
                                     SimulationRun::load(writeRun(root / "long", 20.0, 10.0))};
  const auto ranking = rankRuns(log, runs, MatchOptions{});
  CHECK(runs[ranking[0].run].epsCC == 20.0);
  CHECK(ranking[1].ranked == false);
  CHECK(ranking[1].overlapHours == Approx(0.5));
  CHECK(std::isnan(ranking[1].distance));
  CHECK_THAT(rankingText(log, ranking, runs, MatchOptions{}), Contains("need 1 h, 3"));
  // Ranked runs with overlaps of different lengths are flagged.
  std::vector<SimulationRun> mixed = {runs[1], SimulationRun::load(writeRun(root / "mid", 5.0, 3.0))};
  CHECK_THAT(rankingText(log, rankRuns(log, mixed, MatchOptions{}), mixed, MatchOptions{}),
             Contains("the overlaps differ (3 to 8 h)"));
  CHECK_THAT(rankingText(log, rankRuns(log, runs, MatchOptions{}), runs, MatchOptions{}),
             !Contains("overlaps differ"));

  // A run that starts after the log ends has no overlap at all.
  SimulationRun late = runs[1];
  for (double& t : late.time) t += 9.0 * 3600.0;
  const MatchResult none = matchRun(log, late, MatchOptions{});
  CHECK_FALSE(none.ranked);
  CHECK(none.overlapHours == 0.0);
  const std::vector<SimulationRun> lateOnly = {late};
  const auto r = rankRuns(log, lateOnly, MatchOptions{});
  CHECK_FALSE(bestEps(r, lateOnly));
  CHECK_THAT(rankingText(log, r, lateOnly, MatchOptions{}),
             Contains("no overlap with the log") && Contains("nothing to rank"));
}

TEST_CASE("a run's time and k/k0 come from time_h and k_over_k0, units.toml or the fallback", "[matching]") {
  const fs::path root = test::tempDir("matching-sources");
  const fs::path a = root / "a";
  fs::create_directories(a);
  test::writeText(a / "config.toml", "[colloids]\neps_cc = 5\n");
  test::writeText(a / "timeseries.csv",
            "step,time,time_h,mean_vy,k_over_k0\n0,0,0,0,1\n10,1,0.5,0.01,0.9\n20,2,1,0.01,0.7\n");
  const SimulationRun ra = SimulationRun::load(a.string());
  CHECK(ra.timeSource == "time_h");
  CHECK(ra.kSource == "k_over_k0");
  CHECK(ra.time == std::vector<double>{0.0, 1800.0, 3600.0});
  CHECK(ra.kOverK0 == std::vector<double>{1.0, 0.9, 0.7});
  CHECK(ra.epsCC == 5.0);

  // No units.toml: the fallback; rows before the first non-zero mean_vy are dropped.
  const std::string b = writeRun(root, 2.0, 1.0, false);
  CHECK_THROWS_WITH(SimulationRun::load(b), Contains("--seconds-per-time"));
  test::writeText(fs::path(b) / "timeseries.csv", "step,time,mean_vy\n0,0,0\n10,100,0.02\n20,200,0.01\n");
  const SimulationRun rb = SimulationRun::load(b, 3.0);
  CHECK(rb.timeSource == "--seconds-per-time");
  CHECK(rb.time == std::vector<double>{300.0, 600.0});
  CHECK(rb.kOverK0 == std::vector<double>{1.0, 0.5});
  // Round-off at rest is not a flow; a reference time skips the start-up.
  test::writeText(fs::path(b) / "timeseries.csv",
            "step,time,mean_vy\n0,0,7e-18\n10,100,0.04\n20,200,0.02\n30,300,0.01\n");
  CHECK(SimulationRun::load(b, 3.0).kOverK0 == std::vector<double>{1.0, 0.5, 0.25});
  const SimulationRun late = SimulationRun::load(b, 3.0, 150.0);
  CHECK(late.time == std::vector<double>{600.0, 900.0});
  CHECK(late.kOverK0 == std::vector<double>{1.0, 0.5});
  CHECK_THROWS_WITH(SimulationRun::load(b, 3.0, 1000.0), Contains("from time 1000 t0 on"));

  // Bad run folders name the file.
  CHECK_THROWS_WITH(SimulationRun::load((root / "none").string()), Contains("does not exist"));
  const fs::path c = root / "c";
  fs::create_directories(c);
  CHECK_THROWS_WITH(SimulationRun::load(c.string()), Contains("config.toml"));
  test::writeText(c / "config.toml", "[colloids]\ncount = 3\n");
  CHECK_THROWS_WITH(SimulationRun::load(c.string()), Contains("has no colloids.eps_cc"));
  test::writeText(c / "config.toml", "[colloids]\neps_cc = 5\n");
  CHECK_THROWS_WITH(SimulationRun::load(c.string()), Contains("timeseries.csv"));
  test::writeText(c / "timeseries.csv", "step,time,mean_vy\n0,0,0\n1,1,0\n");
  CHECK_THROWS_WITH(SimulationRun::load(c.string(), 1.0), Contains("zero in every row"));
  test::writeText(c / "timeseries.csv", "step,time,mean_vy\n0,0,1\n1,0,1\n");
  CHECK_THROWS_WITH(SimulationRun::load(c.string(), 1.0), Contains("line 3: time does not increase"));
  test::writeText(c / "units.toml", "seconds_per_time = 0\n");
  CHECK_THROWS_WITH(SimulationRun::load(c.string(), 1.0), Contains("units.toml"));
}
