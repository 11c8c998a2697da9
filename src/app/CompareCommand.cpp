// clogsim compare: rank runs by the RMS distance of their k/k0 over physical
// time from a laboratory pressure log; the best-matching well depth.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <sstream>

#include "app/Command.h"
#include "app/ExitCodes.h"
#include "app/NumberOptions.h"
#include "core/Errors.h"
#include "core/Files.h"
#include "study/ExperimentLog.h"
#include "study/Matching.h"

namespace clogsim {
namespace {

struct CompareOptions {
  std::string log, secondsPerTime, referenceTime = "0", baselineSamples = "1", minOverlap = "1", minSamples = "3",
      output, logCsv;
  std::vector<std::string> runs;
};

int runCompare(const CompareOptions& o) {
  study::MatchOptions m;
  m.minOverlapHours = numberOption("--min-overlap", o.minOverlap, "h", false);
  if (m.minOverlapHours < 0.0)
    throw ConfigError("--min-overlap (h) must be >= 0, got '" + o.minOverlap + "'");
  m.minSamples = wholeOption("--min-samples", o.minSamples);
  const int baseline = wholeOption("--baseline-samples", o.baselineSamples);
  const double spt =
      o.secondsPerTime.empty() ? 0.0 : numberOption("--seconds-per-time", o.secondsPerTime, "s/t0", true);
  const double reference = numberOption("--reference-time", o.referenceTime, "t0", false);
  if (reference < 0.0) throw ConfigError("--reference-time (t0) must be >= 0, got '" + o.referenceTime + "'");
  const study::ExperimentLog log = study::ExperimentLog::read(o.log, baseline);
  std::vector<study::SimulationRun> runs;
  for (const std::string& dir : o.runs) runs.push_back(study::SimulationRun::load(dir, spt, reference));
  const std::vector<study::MatchResult> ranking = study::rankRuns(log, runs, m);
  if (!o.output.empty()) writeFileAtomic(o.output, study::rankingCsv(log, ranking, runs, m));
  if (!o.logCsv.empty()) {
    // The log as k/k0 against hours, for `clogsim plot series RUN --x time_h --y k_over_k0 --overlay`.
    std::ostringstream os;
    os.precision(8);
    os << provenanceComment() << "# k/k0 of the laboratory log '" << o.log
       << "' (constant flow rate: (dP0/Q0) / (dP/Q), dP0/Q0 from the first " << log.baselineSamples
       << " sample(s))\n# time_h: h; k_over_k0: 1\ntime_h,k_over_k0\n";
    for (std::size_t i = 0; i < log.size(); ++i) os << log.time[i] / 3600.0 << "," << log.kOverK0[i] << "\n";
    writeFileAtomic(o.logCsv, os.str());
  }
  std::fputs(study::rankingText(log, ranking, runs, m).c_str(), stdout);
  if (!study::bestEps(ranking, runs)) {
    std::fprintf(stderr, "clogsim: error: no run overlaps '%s' by %g h with %d samples\n", o.log.c_str(),
                 m.minOverlapHours, m.minSamples);
    return exit_code::kNothing;
  }
  return 0;
}

class CompareCommand : public Command {
 public:
  explicit CompareCommand(CLI::App& app) {
    cmd_ = app.add_subcommand(
        "compare", "rank runs by the RMS distance of their k/k0(t) from a laboratory log; the best eps_cc");
    cmd_
        ->add_option("--log", o_.log,
                     "experiment log CSV: time_<s|min|h>, dp_<Pa|kPa|psi|bar>, "
                     "q_<uL_min|uL_h|mL_min|mL_h|m3_s> (src/study/ExperimentLog.h)")
        ->required();
    cmd_->add_option("runs", o_.runs, "run folders (timeseries.csv, config.toml, units.toml)")
        ->required();
    cmd_->add_option("--seconds-per-time", o_.secondsPerTime,
                           "s per t0 for runs with neither a time_h column nor units.toml")
        ->type_name("NUMBER");
    cmd_
        ->add_option("--reference-time", o_.referenceTime,
                     "runs without k_over_k0: v0 = mean_vy of the first row at or after this time, t0")
        ->type_name("NUMBER")
        ->capture_default_str();
    cmd_
        ->add_option("--baseline-samples", o_.baselineSamples,
                     "dP0/Q0 = mean of dP/Q over this many first samples of the log")
        ->capture_default_str()
        ->type_name("NUMBER");
    cmd_
        ->add_option("--min-overlap", o_.minOverlap,
                     "shortest overlap of run and log that is ranked, h")
        ->capture_default_str()
        ->type_name("NUMBER");
    cmd_
        ->add_option("--min-samples", o_.minSamples,
                     "fewest log samples in the overlap that are ranked")
        ->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option("-o,--output", o_.output, "also write the ranking as CSV to this file");
    cmd_->add_option("--log-csv", o_.logCsv,
                           "also write the log as time_h,k_over_k0 (an overlay for clogsim plot series)");
  }
  bool chosen() const override { return cmd_->parsed(); }
  int run() override { return runCompare(o_); }

 private:
  CLI::App* cmd_;
  CompareOptions o_;
};

}  // namespace

std::unique_ptr<Command> makeCompareCommand(CLI::App& app) { return std::make_unique<CompareCommand>(app); }

}  // namespace clogsim
