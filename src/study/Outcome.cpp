#include "study/Outcome.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/CsvTable.h"
#include "core/Errors.h"
#include "core/Format.h"

namespace clogsim::study {
namespace {

void checkRule(const OutcomeRule& r) {
  if (!(r.noDepositFraction >= 0.0 && r.noDepositFraction <= 1.0))
    throw std::invalid_argument("outcome rule: noDepositFraction must be in [0, 1]");
  if (!(r.finalWindow > 0.0 && r.finalWindow <= 1.0))
    throw std::invalid_argument("outcome rule: finalWindow must be in (0, 1]");
  if (!(r.permanentFraction > 0.0 && r.permanentFraction <= 1.0))
    throw std::invalid_argument("outcome rule: permanentFraction must be in (0, 1]");
  if (std::isnan(r.blockedKOverK0) || std::isnan(r.blockedOpenWidth))
    throw std::invalid_argument("outcome rule: thresholds must be numbers");
}

}  // namespace

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::NoDeposit: return "no deposit";
    case Outcome::WallLayer: return "wall layer";
    case Outcome::TransientBlockage: return "transient blockage";
    case Outcome::PermanentBlockage: return "permanent blockage";
  }
  return "?";
}

std::string describeOutcomeRule(const OutcomeRule& r) {
  std::string s =
      "A row of the time series counts as blocked when a disc is deposited and a deposit spans the gap "
      "(blocked = 1)";
  if (r.blockedOpenWidth > 0.0)
    s += ", or the narrowest open width across the channel (open_width, when the series has it) is below " +
         printfNumber("%g", r.blockedOpenWidth) + " a0";
  if (r.blockedKOverK0 > 0.0) s += ", or k/k0 is at or below " + printfNumber("%g", r.blockedKOverK0);
  s += ". A row's state holds until the next row; the time blocked is the sum of those intervals. The final "
       "window is the last " +
       printfNumber("%g", 100.0 * r.finalWindow) +
       " % of the run's time; final values are means over it. Outcome, the first that applies: "
       "permanent blockage if the last row is blocked or the final window is blocked for at least " +
       printfNumber("%g", 100.0 * r.permanentFraction) +
       " % of its time; transient blockage if any other row was blocked; wall layer if the final "
       "deposited fraction, deposited / (deposited + free), is at least " +
       printfNumber("%g", 100.0 * r.noDepositFraction) + " %; no deposit otherwise.";
  return s;
}

OutcomeColumns outcomeColumns(const CsvTable& t, std::string* timeUnit) {
  OutcomeColumns c;
  bool hours = t.has("time_h");
  if (hours)
    for (double v : t.column("time_h")) hours = hours && std::isfinite(v);
  c.time = t.column(hours ? "time_h" : "time");
  if (timeUnit) *timeUnit = hours ? "h" : "t0";
  c.deposited = t.column("deposited");
  c.free = t.column("free");
  c.blocked = t.column("blocked");
  if (t.has("k_over_k0")) c.kOverK0 = t.column("k_over_k0");
  if (t.has("open_width")) c.openWidth = t.column("open_width");
  return c;
}

OutcomeResult classifyOutcome(const OutcomeColumns& c, const OutcomeRule& rule) {
  checkRule(rule);
  const std::size_t n = c.time.size();
  if (n == 0) throw std::invalid_argument("outcome: the time series has no rows");
  auto sameLength = [&](const std::vector<double>& v, bool optional, const char* name) {
    if (v.size() != n && !(optional && v.empty()))
      throw std::invalid_argument(std::string("outcome: column ") + name + " has " + std::to_string(v.size()) +
                                  " rows, time has " + std::to_string(n));
  };
  sameLength(c.deposited, false, "deposited");
  sameLength(c.free, false, "free");
  sameLength(c.blocked, false, "blocked");
  sameLength(c.kOverK0, true, "k_over_k0");
  sameLength(c.openWidth, true, "open_width");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(c.time[i]) || (i > 0 && c.time[i] < c.time[i - 1]))
      throw std::invalid_argument("outcome: time must be finite and must not decrease (row " + std::to_string(i) +
                                  ")");

  auto blockedRow = [&](std::size_t i) {
    if (!(c.deposited[i] >= 1.0)) return false;
    if (c.blocked[i] >= 0.5) return true;
    if (!c.openWidth.empty() && rule.blockedOpenWidth > 0.0 && std::isfinite(c.openWidth[i]) &&
        c.openWidth[i] < rule.blockedOpenWidth)
      return true;
    return !c.kOverK0.empty() && rule.blockedKOverK0 > 0.0 && std::isfinite(c.kOverK0[i]) &&
           c.kOverK0[i] <= rule.blockedKOverK0;
  };

  OutcomeResult r;
  const double t0 = c.time.front(), t1 = c.time.back();
  r.finalWindowStart = t1 - rule.finalWindow * (t1 - t0);
  double windowBlocked = 0.0, depositSum = 0.0, kSum = 0.0;
  int windowRows = 0, kRows = 0;
  bool previous = false;
  for (std::size_t i = 0; i < n; ++i) {
    const bool b = blockedRow(i);
    const double hold = i + 1 < n ? c.time[i + 1] - c.time[i] : 0.0;
    if (b) {
      ++r.blockedRows;
      if (!previous) ++r.blockages;
      if (std::isnan(r.firstBlockedTime)) r.firstBlockedTime = c.time[i];
      r.blockedTime += hold;
    }
    previous = b;
    // The part of this row's interval inside the final window (the row before
    // the window's start reaches into it).
    if (b && i + 1 < n) windowBlocked += std::max(0.0, c.time[i + 1] - std::max(c.time[i], r.finalWindowStart));
    if (c.time[i] >= r.finalWindowStart || i + 1 == n) {
      ++windowRows;
      const double discs = c.deposited[i] + c.free[i];
      depositSum += discs > 0.0 ? c.deposited[i] / discs : 0.0;
      if (!c.kOverK0.empty() && std::isfinite(c.kOverK0[i])) {
        kSum += c.kOverK0[i];
        ++kRows;
      }
    }
  }
  r.endsBlocked = blockedRow(n - 1);
  const double window = t1 - r.finalWindowStart;
  r.finalBlockedFraction = window > 0.0 ? windowBlocked / window : (r.endsBlocked ? 1.0 : 0.0);
  r.finalDepositedFraction = depositSum / windowRows;
  if (kRows > 0) r.finalKOverK0 = kSum / kRows;

  if (r.endsBlocked || (r.blockedRows > 0 && r.finalBlockedFraction >= rule.permanentFraction)) {
    r.outcome = Outcome::PermanentBlockage;
    r.reason = r.endsBlocked ? "blocked at the end" : "blocked for " + printfNumber("%.0f", 100.0 * r.finalBlockedFraction) +
                                                          " % of the final window";
  } else if (r.blockedRows > 0) {
    r.outcome = Outcome::TransientBlockage;
    r.reason = std::to_string(r.blockages) + (r.blockages == 1 ? " blockage" : " blockages") +
               ", open again at the end";
  } else if (r.finalDepositedFraction >= rule.noDepositFraction) {
    r.outcome = Outcome::WallLayer;
    r.reason = printfNumber("%.0f", 100.0 * r.finalDepositedFraction) + " % of the discs deposited, never blocked";
  } else {
    r.outcome = Outcome::NoDeposit;
    r.reason = printfNumber("%.1f", 100.0 * r.finalDepositedFraction) + " % of the discs deposited (below " +
               printfNumber("%g", 100.0 * rule.noDepositFraction) + " %)";
  }
  return r;
}

CsvTable readRunTimeSeries(const std::string& runDir) {
  const std::filesystem::path p = std::filesystem::path(runDir) / "timeseries.csv";
  std::ifstream in(p, std::ios::binary);
  if (!in) throw IoError("'" + runDir + "' has no readable timeseries.csv");
  std::ostringstream os;
  os << in.rdbuf();
  std::string text = os.str();
  // A run may be writing its time series while we read it: a last line
  // without its newline is a row being written, not a damaged file.
  if (!text.empty() && text.back() != '\n') {
    const std::size_t nl = text.rfind('\n');
    text.erase(nl == std::string::npos ? 0 : nl + 1);
  }
  return CsvTable::parse(text, p.string());
}

OutcomeResult classifyRun(const std::string& runDir, const OutcomeRule& rule, std::string* timeUnit) {
  return classifyOutcome(outcomeColumns(readRunTimeSeries(runDir), timeUnit), rule);
}

}  // namespace clogsim::study
