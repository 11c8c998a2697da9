#pragma once
// What happened to a capillary, as one of four classes, from a run's time
// series (timeseries.csv): the rule the study report and the blocking map
// share, so that "blocked" means the same thing in every table.
//
// A row counts as BLOCKED when deposits are present (deposited >= 1) and any of
//   * blocked = 1                      a deposit spans the gap, wall to wall;
//   * open_width < blockedOpenWidth    the narrowest cross-section is plugged
//                                      (column used only when present; a0);
//   * k/k0 <= blockedKOverK0           the conductivity has fallen to the
//                                      base permeability of a plug (column
//                                      used only when present and finite).
// The state of a row holds until the next row (sample and hold), so the time
// blocked is the sum of t[i+1] - t[i] over the blocked rows i; the last row
// adds nothing. The FINAL WINDOW is the last finalWindow (a fraction) of the
// run's time span, t >= t_end - finalWindow (t_end - t_start), and always
// holds the last row; "final" values are means over its rows.
//
// Use: classifyRun(runDir) on a run folder (finished, or running: the rows so
// far), or classifyOutcome(columns) on any series. The study report
// (study/StudyReport.h) and the blocking map classify runs this way.
//
// Classes, the first that applies:
//   permanent blockage   the last row is blocked, or the rows of the final
//                        window are blocked for at least permanentFraction of
//                        its time (a plug whose spanning bond flickers);
//   transient blockage   some row was blocked, but not as above: the plug
//                        opened again (eroded, entrained, folded onto the wall);
//   wall layer           never blocked, and the final deposited fraction
//                        deposited / (deposited + free) is >= noDepositFraction;
//   no deposit           never blocked, final deposited fraction below that.
//
// Borderline cases, by this rule:
//   * a blockage that forms only at the last row is permanent: the run cannot
//     tell whether it would hold; run longer to know;
//   * a plug that opens inside the final window but was blocked for at least
//     permanentFraction of it is still permanent;
//   * one blocked row (a momentary bridge) makes a transient blockage;
//   * deposits that formed and all detached again (coated walls) end as "no
//     deposit" unless they blocked on the way;
//   * a run without discs (deposited + free = 0) is "no deposit";
//   * k/k0 at or below blockedKOverK0 while no disc is deposited does not
//     count (a run started from rest has k/k0 near 0 in its first rows).
#include <limits>
#include <string>
#include <vector>

#include "core/CsvTable.h"

namespace clogsim::study {

enum class Outcome { NoDeposit, WallLayer, TransientBlockage, PermanentBlockage };

/// "no deposit", "wall layer", "transient blockage", "permanent blockage".
const char* outcomeName(Outcome o);

/// The thresholds of the rule (defaults are the study's; see the header comment).
struct OutcomeRule {
  static constexpr double kNoDepositFraction = 0.02;  ///< 2 % of the discs: 4 of the study's 191
  static constexpr double kBlockedKOverK0 = 0.1;      ///< a tenth of the clean conductivity
  static constexpr double kBlockedOpenWidth = 1.0;    ///< a0: one SRD cell, a third of a disc diameter
  static constexpr double kFinalWindow = 0.1;         ///< the last tenth of the run's time span
  static constexpr double kPermanentFraction = 0.5;   ///< half of the final window blocked

  double noDepositFraction = kNoDepositFraction;  ///< of the discs, 0..1
  double blockedKOverK0 = kBlockedKOverK0;        ///< dimensionless; <= 0 switches the criterion off
  double blockedOpenWidth = kBlockedOpenWidth;    ///< a0; <= 0 switches the criterion off
  double finalWindow = kFinalWindow;              ///< fraction of the time span, (0, 1]
  double permanentFraction = kPermanentFraction;  ///< fraction of the final window, (0, 1]
};

/// The rule as one paragraph of plain text, with the thresholds filled in
/// (for the report page and the README).
std::string describeOutcomeRule(const OutcomeRule& rule = {});

/// The columns the rule reads, one entry per time-series row, in time order.
struct OutcomeColumns {
  std::vector<double> time;       ///< h (time_h); any increasing time works, durations come out in its unit
  std::vector<double> deposited;  ///< discs on a wall or in a deposit connected to one
  std::vector<double> free;       ///< discs not deposited
  std::vector<double> blocked;    ///< 1 if a deposit spans the gap, else 0
  std::vector<double> kOverK0;    ///< conductivity; empty when the series has none
  std::vector<double> openWidth;  ///< a0, narrowest open width across the channel; empty when absent
};

/// The columns of a timeseries.csv table: time_h when it is finite in every
/// row, else time (t0; `*timeUnit` says which: "h" or "t0"); k_over_k0 and
/// open_width when present. Throws IoError naming a missing required column.
OutcomeColumns outcomeColumns(const CsvTable& timeseries, std::string* timeUnit = nullptr);

struct OutcomeResult {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Outcome outcome = Outcome::NoDeposit;
  std::string reason;                    ///< why, in a few words with the numbers
  int blockedRows = 0;                   ///< rows counted as blocked
  int blockages = 0;                     ///< episodes: runs of consecutive blocked rows
  double blockedTime = 0.0;              ///< total time blocked, in the unit of `time`
  double firstBlockedTime = kNaN;        ///< time of the first blocked row; NaN if never
  double finalWindowStart = 0.0;         ///< time where the final window begins
  double finalBlockedFraction = 0.0;     ///< share of the final window's time blocked, 0..1
  double finalDepositedFraction = 0.0;   ///< mean over the final window, 0..1
  double finalKOverK0 = kNaN;            ///< mean over the final window; NaN without k/k0
  bool endsBlocked = false;              ///< the last row is blocked
};

/// Classifies one run. Throws std::invalid_argument for columns of different
/// lengths, no rows, a time that is not finite or decreases, or a rule
/// threshold out of its range.
OutcomeResult classifyOutcome(const OutcomeColumns& columns, const OutcomeRule& rule = {});

/// The time series of a run folder, runDir/timeseries.csv, as it is now: a
/// last line without its newline is a row the run is still writing and is
/// left out. Throws IoError for a missing or malformed file.
CsvTable readRunTimeSeries(const std::string& runDir);

/// The outcome of the run in `runDir` from its timeseries.csv (a running run:
/// the rows so far); `*timeUnit` as outcomeColumns. Throws IoError for a
/// folder without a readable time series or a missing column, and
/// std::invalid_argument as classifyOutcome (e.g. no rows yet).
OutcomeResult classifyRun(const std::string& runDir, const OutcomeRule& rule = {}, std::string* timeUnit = nullptr);

}  // namespace clogsim::study
