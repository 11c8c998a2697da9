// Physical units of the study: the experiment's scales of docs/MODEL.md section 2 to
// two significant figures, the time mapping arithmetic and units.toml.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "TestSupport.h"
#include "sim/Config.h"
#include "core/Files.h"
#include "study/PhysicalUnits.h"
#include "study/UnitsReport.h"

using namespace clogsim;
using namespace clogsim::study;
using Catch::Matchers::Contains;

namespace {

// v rounded to `digits` significant figures.
double roundSig(double v, int digits) {
  if (v == 0.0) return 0.0;
  const double scale = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(v))));
  return std::round(v * scale) / scale;
}

void checkSig2(double value, double expected) {
  INFO("value " << value << ", expected " << expected);
  CHECK(roundSig(value, 2) == Approx(roundSig(expected, 2)).epsilon(1e-12));
}

}  // namespace

TEST_CASE("the default inputs reproduce the experiment table of docs/MODEL.md section 2", "[units]") {
  const ExperimentScales s = computeScales(ExperimentInputs{});
  checkSig2(s.meanShearRate, 200.0);       // 1/s
  checkSig2(s.residenceTime, 30.0);        // s
  checkSig2(s.linearVelocity, 1.0 / 300);  // m/s
  checkSig2(s.diffusion, 7.3e-14);         // m^2/s
  checkSig2(s.peclet, 1.4e5);
  checkSig2(s.reynolds, 0.01);
  checkSig2(s.diffusionTime, 124.0);  // s
  CHECK(s.diffusionTime == Approx(124.0).margin(0.5));
  CHECK(s.volume * 1e9 == Approx(2.5));  // uL
  CHECK(s.halfDepth == Approx(25e-6));
  CHECK(s.halfWidth == Approx(250e-6));
}

TEST_CASE("the scales follow their formulas when the inputs change", "[units]") {
  ExperimentInputs in;
  in.flowRate *= 2.0;  // 10 uL/min
  const ExperimentScales a = computeScales(ExperimentInputs{}), b = computeScales(in);
  CHECK(b.meanShearRate == Approx(2.0 * a.meanShearRate));
  CHECK(b.residenceTime == Approx(a.residenceTime / 2.0));
  CHECK(b.peclet == Approx(2.0 * a.peclet));
  CHECK(b.diffusionTime == Approx(a.diffusionTime));
  in.colloidRadius *= 2.0;
  const ExperimentScales c = computeScales(in);
  CHECK(c.diffusion == Approx(a.diffusion / 2.0));
  CHECK(c.diffusionTime == Approx(8.0 * a.diffusionTime));
}

TEST_CASE("bad experiment inputs are refused by name", "[units]") {
  ExperimentInputs in;
  in.viscosity = 0.0;
  CHECK_THROWS_WITH(computeScales(in), Contains("viscosity"));
  in = ExperimentInputs{};
  in.flowRate = -1.0;
  CHECK_THROWS_AS(computeScales(in), ConfigError);
  in = ExperimentInputs{};
  in.temperature = std::nan("");
  CHECK_THROWS_WITH(computeScales(in), Contains("temperature"));
}

TEST_CASE("the time mapping: tau_D_sim = R^2/D, seconds per t0, per MD step, per run", "[units]") {
  const TimeMapping m = TimeMapping::fromDiffusion(0.0225, 1.5, 100.0, "given");
  CHECK(m.tauDSim == Approx(100.0));
  CHECK(m.secondsPerTime == Approx(1.0));
  CHECK(m.secondsPerStep(0.01) == Approx(0.01));
  CHECK(m.runHours(1e7, 0.01) == Approx(1e5 / 3600.0));

  const double tauD = computeScales(ExperimentInputs{}).diffusionTime;
  const TimeMapping p = TimeMapping::fromDiffusion(0.0025, 1.5, tauD, "measured VACF");
  CHECK(p.tauDSim == Approx(900.0));
  CHECK(p.secondsPerTime == Approx(tauD / 900.0));
  CHECK(p.runHours(1e7, 0.01) == Approx(1e7 * 0.01 * tauD / 900.0 / 3600.0));

  CHECK_THROWS_AS(TimeMapping::fromDiffusion(0.0, 1.5, 124.0, "given"), ConfigError);
  CHECK_THROWS_AS(TimeMapping::fromDiffusion(0.01, -1.5, 124.0, "given"), ConfigError);
  CHECK_THROWS_AS(TimeMapping::fromDiffusion(0.01, 1.5, 0.0, "given"), ConfigError);
}

TEST_CASE("units.toml round-trips and bad ones are refused", "[units]") {
  const TimeMapping m = TimeMapping::fromDiffusion(0.003, 1.5, 123.7, "measured VACF");
  const std::string dir = test::tempDir("units-toml");
  const std::string path = dir + "/units.toml";
  m.writeFile(path);
  const TimeMapping r = TimeMapping::readFile(path);
  CHECK(r.secondsPerTime == m.secondsPerTime);
  CHECK(r.tauDSim == m.tauDSim);
  CHECK(r.dSim == m.dSim);
  CHECK(r.rSim == m.rSim);
  CHECK(r.tauDSeconds == m.tauDSeconds);
  CHECK(r.source == "measured VACF");

  TimeMapping odd = m;
  odd.source = "a \"quoted\" \\ source";
  CHECK(TimeMapping::parseToml(odd.toToml(), "mem").source == odd.source);

  const TimeMapping minimal = TimeMapping::parseToml("seconds_per_time = 2\n", "mem");
  CHECK(minimal.secondsPerTime == 2.0);
  CHECK(std::isnan(minimal.tauDSim));

  CHECK_THROWS_WITH(TimeMapping::parseToml("tau_D_sim = 3.0\n", "u.toml"),
                    Contains("'u.toml' has no 'seconds_per_time'"));
  CHECK_THROWS_WITH(TimeMapping::parseToml("seconds_per_time = \"fast\"\n", "u.toml"),
                    Contains("must be a number"));
  CHECK_THROWS_WITH(TimeMapping::parseToml("seconds_per_time = -1.0\n", "u.toml"), Contains("> 0"));
  CHECK_THROWS_WITH(
      TimeMapping::parseToml("seconds_per_time = 1.0\ntau_D_sim = 100.0\ntau_D_s = 50.0\n", "u.toml"),
      Contains("disagrees"));
  CHECK_THROWS_WITH(TimeMapping::parseToml("seconds_per_time = \n", "u.toml"), Contains("'u.toml' line 1"));
  CHECK_THROWS_AS(TimeMapping::readFile(dir + "/missing.toml"), IoError);
}

TEST_CASE("the units table lists every row, with the mapping rows when D_sim is given", "[units]") {
  const auto plain = unitsRows(ExperimentInputs{}, std::nullopt, RunLength{});
  CHECK(plain.size() == 16);
  const double tauD = computeScales(ExperimentInputs{}).diffusionTime;
  const auto mapped =
      unitsRows(ExperimentInputs{}, TimeMapping::fromDiffusion(0.0025, 1.5, tauD, "given"), RunLength{});
  REQUIRE(mapped.size() == 24);
  CHECK(mapped.back().key == "run_duration");
  CHECK(mapped.back().unit == "h");
  const std::string text = formatText(mapped);
  CHECK_THAT(text, Contains("200 1/s") && Contains("124 s") && Contains("seconds per t0"));
  CHECK_THAT(formatCsv(mapped), Contains("key,quantity,value,unit,formula") && Contains("mean_shear_rate,"));
  CHECK_THAT(formatJson(mapped), Contains("\"key\": \"tau_D_sim\""));
}
