#pragma once
// Matching simulated conductivity curves k/k0(t) to a laboratory log: which
// colloid-colloid well depth eps_cc reproduces the experiment (docs/MODEL.md section 4).
//
// A run folder supplies
//   timeseries.csv  k/k0 from the column `k_over_k0` if present; otherwise
//                   k/k0 = mean_vy / v0 (at constant pressure gradient
//                   k/k0 = v/v0) with v0 = mean_vy of the first row at or
//                   after the reference time (`time` >= referenceTime, t0;
//                   default 0) where it is non-zero, i.e. |mean_vy| >
//                   1e-9 max|mean_vy| (a run from rest starts at round-off,
//                   ~1e-17); the rows before that row are dropped. A run
//                   that starts from rest needs a reference time after the
//                   flow has developed (--reference-time).
//                   Physical time from the column `time_h` (hours) if
//                   present; otherwise `time` (t0) times seconds_per_time
//                   from the folder's units.toml; otherwise times the
//                   fallback given by the caller (--seconds-per-time).
//   config.toml     colloids.eps_cc (kT).
// Times are used as they are: t = 0 of the run is t = 0 of the log.
//
// Distance: the simulated k/k0, linearly interpolated, is compared with the
// experiment's k/k0 at each experiment sample inside the overlap of the two
// time ranges; the distance is the root mean square of the differences,
//   d = sqrt( (1/n) sum_i (k_sim(t_i) - k_exp(t_i))^2 ).
// A run is ranked only when the overlap lasts at least minOverlapHours and
// holds at least minSamples experiment samples; the others are listed after
// the ranked ones, with the reason.
#include <optional>
#include <string>
#include <vector>

#include "study/ExperimentLog.h"

namespace clogsim::study {

struct SimulationRun {
  std::string dir;              ///< the run folder
  std::string name;             ///< its last path component, for tables
  double epsCC = 0.0;           ///< colloids.eps_cc, kT
  std::vector<double> time;     ///< s (strictly increasing)
  std::vector<double> kOverK0;  ///< dimensionless conductivity
  std::string timeSource;       ///< "time_h", "units.toml" or "--seconds-per-time"
  std::string kSource;          ///< "k_over_k0" or "mean_vy"

  /// Reads a run folder (rules above). fallbackSecondsPerTime <= 0: none;
  /// referenceTime (t0) applies to the mean_vy rule only.
  /// Throws IoError naming the file for a missing file, column or key.
  static SimulationRun load(const std::string& dir, double fallbackSecondsPerTime = 0.0,
                            double referenceTime = 0.0);
};

struct MatchOptions {
  double minOverlapHours = 1.0;  ///< shortest overlap that is ranked, h
  int minSamples = 3;            ///< fewest experiment samples in the overlap that are ranked
};

struct MatchResult {
  std::size_t run = 0;        ///< index into the runs
  bool ranked = false;        ///< overlap long enough
  double distance = 0.0;      ///< RMS difference of k/k0 (NaN when not ranked)
  double overlapHours = 0.0;  ///< length of the common time range, h (0 if none)
  int samples = 0;            ///< experiment samples inside it
};

/// Distance of one run from the log.
MatchResult matchRun(const ExperimentLog& log, const SimulationRun& run, const MatchOptions& options);

/// Every run, ranked ones first by increasing distance, then the others in input order.
std::vector<MatchResult> rankRuns(const ExperimentLog& log, const std::vector<SimulationRun>& runs,
                                  const MatchOptions& options);

/// The best eps_cc and, for the next smaller and larger eps_cc among the
/// ranked runs, the smallest distance of a run with that eps_cc.
struct EpsNeighbour {
  double epsCC;
  double distance;
  std::string run;
};
struct BestEps {
  EpsNeighbour best;
  std::optional<EpsNeighbour> lower, higher;
};
/// Empty when no run is ranked.
std::optional<BestEps> bestEps(const std::vector<MatchResult>& ranking,
                               const std::vector<SimulationRun>& runs);

/// The ranking as an aligned text table and the best eps_cc line(s).
std::string rankingText(const ExperimentLog& log, const std::vector<MatchResult>& ranking,
                        const std::vector<SimulationRun>& runs, const MatchOptions& options);
/// The same table as CSV: rank,run,eps_cc,distance,overlap_h,samples,time_source,k_source
/// (rank and distance empty for unranked runs), with '#' provenance lines on top.
std::string rankingCsv(const ExperimentLog& log, const std::vector<MatchResult>& ranking,
                       const std::vector<SimulationRun>& runs, const MatchOptions& options);

}  // namespace clogsim::study
