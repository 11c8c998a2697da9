// Laboratory logs: units converted to SI, k/k0 from the baseline, and one
// clear error (file and line) for every kind of bad log.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/Files.h"
#include "study/ExperimentLog.h"

using namespace clogsim;
using namespace clogsim::study;
using Catch::Matchers::Contains;

namespace {
constexpr double kPsi = 6894.757293168361;  // Pa
}

TEST_CASE("a log with units in the column names is converted to SI", "[experiment-log]") {
  const ExperimentLog log = ExperimentLog::parse(
      "# a hand-made log\ntime_min,dp_kpa,q_ml_h,note\n0,2,0.6,1\n30,4,0.6,2\n60,5,1.2,3\n", "mem");
  REQUIRE(log.size() == 3);
  CHECK(log.time[1] == Approx(1800.0));
  CHECK(log.pressureDrop[2] == Approx(5000.0));
  CHECK(log.flowRate[0] == Approx(0.6e-6 / 3600.0));
  CHECK(log.baselineResistance == Approx(2000.0 / (0.6e-6 / 3600.0)));
  CHECK(log.kOverK0[0] == Approx(1.0));
  CHECK(log.kOverK0[1] == Approx(0.5));
  CHECK(log.kOverK0[2] == Approx((2.0 / 0.6) / (5.0 / 1.2)));  // constant-Q formula does not apply
  CHECK(log.comments.front() == "a hand-made log");
}

TEST_CASE("bare column names take their units from a '# units:' line", "[experiment-log]") {
  const ExperimentLog log =
      ExperimentLog::parse("# units: time=h, dp=psi, q=uL/min\ntime,dp,q\n0,1,10\n1,2,10\n2,4,10\n", "mem");
  CHECK(log.time[2] == Approx(7200.0));
  CHECK(log.pressureDrop[1] == Approx(2.0 * kPsi));
  CHECK(log.flowRate[0] == Approx(10e-9 / 60.0));
  CHECK(log.kOverK0[2] == Approx(0.25));
  const ExperimentLog si = ExperimentLog::parse("time_s,dp_Pa,q_m^3/s\n0,1,1e-10\n1,2,1e-10\n", "mem");
  CHECK(si.kOverK0[1] == Approx(0.5));
  CHECK(ExperimentLog::parse("time_h,dp_bar,q_uL_h\n0,1,1\n", "mem").pressureDrop[0] == Approx(1e5));
}

TEST_CASE("the baseline dP0/Q0 is the mean of the first samples when asked", "[experiment-log]") {
  const std::string text = "time_h,dp_psi,q_ul_min\n0,1,10\n1,3,10\n2,4,10\n";
  CHECK(ExperimentLog::parse(text, "mem", 1).kOverK0[2] == Approx(0.25));
  const ExperimentLog log = ExperimentLog::parse(text, "mem", 2);
  CHECK(log.baselineSamples == 2);
  CHECK(log.kOverK0[0] == Approx(2.0));
  CHECK(log.kOverK0[2] == Approx(0.5));
  CHECK_THROWS_WITH(ExperimentLog::parse(text, "mem", 4), Contains("fewer than the 4"));
  CHECK_THROWS_WITH(ExperimentLog::parse(text, "mem", 0), Contains("at least 1"));
}

TEST_CASE("every kind of bad log is one error naming the file and the line", "[experiment-log]") {
  auto fails = [](const std::string& text, const std::string& expect) {
    INFO(text);
    CHECK_THROWS_AS(ExperimentLog::parse(text, "lab.csv"), IoError);
    CHECK_THROWS_WITH(ExperimentLog::parse(text, "lab.csv"), Contains("'lab.csv'") && Contains(expect));
  };
  // missing columns
  fails("time_h,dp_psi\n0,1\n", "line 1: no flow rate column");
  fails("# c\nq_ul_min\n10\n", "line 2: no time, pressure drop column");
  // unknown units
  fails("time_fortnight,dp_psi,q_ul_min\n0,1,10\n",
        "unknown time unit 'fortnight' in column 'time_fortnight'");
  fails("time_h,dp_atm,q_ul_min\n0,1,10\n", "unknown pressure drop unit 'atm'");
  fails("time_h,dp_psi,q_gal_min\n0,1,10\n", "unknown flow rate unit 'gal_min'");
  fails("# units: time=h, dp=torr, q=uL/min\ntime,dp,q\n0,1,10\n",
        "unknown pressure drop unit 'torr' in the '# units:' line");
  fails("time,dp_psi,q_ul_min\n0,1,10\n", "column 'time' has no unit");
  fails("time_h,time_s,dp_psi,q_ul_min\n0,1,1,10\n", "two time columns");
  // non-monotonic time
  fails("time_h,dp_psi,q_ul_min\n0,1,10\n2,1,10\n1,1,10\n", "line 4: time 1 does not follow 2 (line 3)");
  fails("time_h,dp_psi,q_ul_min\n0,1,10\n0,1,10\n", "line 3: time 0 does not follow 0");
  // zero or negative flow rate, pressure drop
  fails("time_h,dp_psi,q_ul_min\n0,1,10\n1,1,0\n", "line 3: flow rate 0 must be > 0");
  fails("time_h,dp_psi,q_ul_min\n0,1,-5\n", "line 2: flow rate -5 must be > 0");
  fails("time_h,dp_psi,q_ul_min\n0,0,10\n", "line 2: pressure drop 0 must be > 0");
  // non-numeric values
  fails("time_h,dp_psi,q_ul_min\n0,1,10\n1,high,10\n", "line 3: 'high' in column 'dp_psi' is not a number");
  fails("time_h,dp_psi,q_ul_min\n0,nan,10\n", "line 2: pressure drop 'nan' is not a finite number");
  fails("time_h,dp_psi,q_ul_min\n0,1\n", "line 2: 2 values for 3 columns");
  // empty log
  fails("# nothing measured\ntime_h,dp_psi,q_ul_min\n", "has no samples");
  fails("", "no header");
  CHECK_THROWS_WITH(ExperimentLog::read("/nonexistent/lab.csv"),
                    Contains("'/nonexistent/lab.csv': no such file"));
}

TEST_CASE("the committed reconstructed 10 uL/min log has the quoted pressure rates", "[experiment-log]") {
  const ExperimentLog log =
      ExperimentLog::read(CLOGSIM_SOURCE_DIR "/pipelines/experiment/boek2008_10ulmin_reconstructed.csv");
  REQUIRE(log.size() > 50);
  auto dpPsiAt = [&](double hours) {
    for (std::size_t i = 0; i < log.size(); ++i)
      if (std::abs(log.time[i] - hours * 3600.0) < 1.0) return log.pressureDrop[i] / kPsi;
    FAIL("no sample at " << hours << " h");
    return 0.0;
  };
  CHECK((dpPsiAt(6.0) - dpPsiAt(0.0)) / 6.0 == Approx(1.15).epsilon(0.01));
  CHECK((dpPsiAt(9.5) - dpPsiAt(8.5)) / 1.0 == Approx(12.25).epsilon(0.01));
  CHECK(dpPsiAt(10.0) < 0.5 * dpPsiAt(9.5));
  CHECK(log.flowRate.front() == Approx(10e-9 / 60.0));
  CHECK(log.kOverK0.front() == Approx(1.0));
  bool saysReconstructed = false;
  for (const std::string& c : log.comments) saysReconstructed |= c.find("RECONSTRUCTED") != std::string::npos;
  CHECK(saysReconstructed);
}
