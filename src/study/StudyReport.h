#pragma once
// The data of a study report (`clogsim report`), without any rendering: the
// run folders of a study, each run's parameters, time series and outcome
// (study/Outcome.h), the Darcy sets the runs form (study/Darcy.h) and the
// ranking against a laboratory log (study/Matching.h).
//
// What counts as what:
//   * a RUN FOLDER holds config.toml (clogsim run writes it with the
//     time-series header, after measuring k0); a run is FINISHED when its
//     summary.txt exists, else RUNNING (or stopped: `clogsim study` continues
//     it) and reported with the rows it has so far;
//   * a STUDY FOLDER holds run folders one level down (`clogsim study` writes
//     out/<study>/<run>/); a subfolder with units.toml, timeseries.csv or
//     checkpoints/ but no config.toml yet is a run measuring its k0 (running,
//     no rows); other subfolders (a report inside the study) are ignored;
//   * DARCY SETS: runs that share the wall, eps_cc, the disc diameter and the
//     disc count and are finished, grouped; a group with at least two
//     different pressure gradients is a set. A set whose runs differ in box
//     size is refused with the reason (no curve), the rest of the report stands.
// Bad input is a ConfigError naming the folder: a folder that does not exist,
// is neither a run nor a study folder, an empty study, or no run at all.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "study/Darcy.h"
#include "study/ExperimentLog.h"
#include "study/Matching.h"
#include "study/Outcome.h"

namespace clogsim::study {

struct ReportRun {
  std::string dir;   ///< the folder as found
  std::string name;  ///< unique in the report: the folder name, with its study folder's when two collide
  bool finished = false;
  std::string note;  ///< why a running run has no numbers yet, or ""

  // ---- parameters (config.toml) ----
  bool hasConfig = false;
  std::string configText;    ///< config.toml as written (for the report's copy)
  std::string revision;      ///< the program line of config.toml: "clogsim 0.1.0, revision ..."
  std::string wall;          ///< colloids.wall: "sticky", "coated", ...
  double epsCC = 0.0;        ///< kT
  double peclet = 0.0;       ///< flow Peclet number of the clean channel (0 when D is unknown)
  double bodyForce = 0.0;    ///< g, a0/t0^2 (resolved)
  double gradient = 0.0;     ///< dP/dy = rho g, kT/a0^3
  double lx = 0.0, ly = 0.0; ///< box, a0
  double diameter = 0.0;     ///< disc diameter, a0
  std::size_t discs = 0;     ///< colloids in the run
  std::int64_t steps = 0;    ///< run.steps, collision steps
  int mdSteps = 0;           ///< MD steps per collision
  std::uint64_t seed = 0;
  double secondsPerTime = 0.0;  ///< s per t0; 0 = not calibrated

  // ---- time series (timeseries.csv) ----
  std::string timeUnit = "h";  ///< of `time`: "h" when calibrated, else "t0"
  std::vector<double> time, kOverK0, deposited, largestCluster, detachments;
  std::int64_t stepsDone = 0;  ///< the step of the last row

  // ---- results (valid when rows() > 0) ----
  OutcomeResult outcome;
  double finalLargestCluster = 0.0, finalDetachments = 0.0;

  std::size_t rows() const { return time.size(); }
  /// "5 kT, sticky, Pe 2.5" (legend and grid label).
  std::string label() const;
  /// Physical duration reached, in timeUnit.
  double duration() const { return time.empty() ? 0.0 : time.back() - time.front(); }
};

/// Reads one run folder as `name` (see the rules above). Throws ConfigError /
/// IoError for a folder whose config or time series cannot be read.
ReportRun loadReportRun(const std::string& dir, const std::string& name, const OutcomeRule& rule = {});

/// The runs of `inputs` (run or study folders), in order: a study folder's
/// runs by name. Throws ConfigError for bad input (see above).
std::vector<ReportRun> collectRuns(const std::vector<std::string>& inputs, const OutcomeRule& rule = {});

struct DarcySet {
  std::string label;                ///< "5 kT, sticky"
  std::vector<std::size_t> runs;    ///< indices into the runs, by gradient
  std::vector<DarcyPoint> points;   ///< one per run
  std::optional<DarcyFit> fit;      ///< empty when refused
  std::string problem;              ///< why there is no fit, or ""
};

/// The Darcy sets the runs form (rule above); problems are kept, not thrown.
std::vector<DarcySet> darcySets(const std::vector<ReportRun>& runs);

struct LogComparison {
  ExperimentLog log;
  MatchOptions options;
  std::vector<SimulationRun> compared;  ///< runs that could be read as k/k0 against time
  std::vector<std::size_t> index;       ///< report index of each compared run
  std::vector<MatchResult> ranking;     ///< rankRuns over `compared`
  std::vector<std::string> notCompared; ///< "run: reason"
};

/// Ranks the runs with data against the log (reading errors of a run are
/// notes, not failures). Throws IoError for an unreadable log.
LogComparison compareWithLog(const std::string& logPath, const std::vector<ReportRun>& runs,
                             const MatchOptions& options = {});

/// The table of the runs as CSV, one row per run, with '#' provenance and unit lines.
std::string runsCsv(const std::vector<ReportRun>& runs, const std::optional<LogComparison>& log);

}  // namespace clogsim::study
