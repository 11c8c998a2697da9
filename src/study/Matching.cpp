#include "study/Matching.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "core/CsvTable.h"
#include "core/Files.h"
#include "study/PhysicalUnits.h"
#include "core/Format.h"

namespace clogsim::study {
namespace fs = std::filesystem;
namespace {

double readEpsCC(const fs::path& configPath) {
  const std::string p = configPath.string();
  if (!fs::is_regular_file(configPath))
    throw IoError("cannot read '" + p + "': no such file (eps_cc comes from it)");
  toml::table t;
  try {
    t = toml::parse_file(p);
  } catch (const toml::parse_error& e) {
    throw IoError("'" + p + "' line " + std::to_string(e.source().begin.line) + ": " +
                  std::string(e.description()));
  }
  const toml::node* n = t.at_path("colloids.eps_cc").node();
  if (!n) throw IoError("'" + p + "' has no colloids.eps_cc");
  if (!n->is_number()) throw IoError("'" + p + "': colloids.eps_cc must be a number");
  return n->value<double>().value_or(0.0);
}

std::string pad(const std::string& s, std::size_t w) {
  return s + std::string(w > s.size() ? w - s.size() : 0, ' ');
}

// Why a run is not ranked, or "".
std::string unrankedReason(const MatchResult& r, const MatchOptions& o) {
  if (r.ranked) return "";
  if (r.overlapHours <= 0.0) return "no overlap with the log";
  return "overlap " + printfNumber("%.3g", r.overlapHours) + " h, " + std::to_string(r.samples) + " samples (need " +
         printfNumber("%g", o.minOverlapHours) + " h, " + std::to_string(o.minSamples) + ")";
}

std::string header(const ExperimentLog& log, const MatchOptions& o, const std::string& prefix) {
  std::ostringstream os;
  os << prefix << "experiment log: " << log.source << " (" << log.size() << " samples, "
     << printfNumber("%.3g", log.time.front() / 3600.0) << " to " << printfNumber("%.3g", log.time.back() / 3600.0)
     << " h; k/k0 = (dP0/Q0)/(dP/Q), dP0/Q0 = mean of the first " << log.baselineSamples << " sample"
     << (log.baselineSamples == 1 ? "" : "s") << ")\n"
     << prefix
     << "distance: RMS of k/k0(simulation, interpolated) - k/k0(experiment) at the log's times in the "
     << "overlap; ranked when the overlap is >= " << printfNumber("%g", o.minOverlapHours)
     << " h and >= " << o.minSamples << " samples\n";
  return os.str();
}

}  // namespace

SimulationRun SimulationRun::load(const std::string& dir, double fallbackSecondsPerTime,
                                  double referenceTime) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw IoError("run folder '" + dir + "' does not exist");
  SimulationRun run;
  run.dir = dir;
  run.name = d.filename().empty() ? d.parent_path().filename().string() : d.filename().string();
  run.epsCC = readEpsCC(d / "config.toml");
  const CsvTable t = CsvTable::read((d / "timeseries.csv").string());
  const std::string series = t.source();

  // Physical time, s.
  std::vector<double> time;
  if (t.has("time_h")) {
    time = t.column("time_h");
    for (double& v : time) v *= 3600.0;
    run.timeSource = "time_h";
  } else {
    double spt = 0.0;
    const fs::path unitsFile = d / "units.toml";
    if (fs::exists(unitsFile)) {
      spt = TimeMapping::readFile(unitsFile.string()).secondsPerTime;
      run.timeSource = "units.toml";
    } else if (fallbackSecondsPerTime > 0.0) {
      spt = fallbackSecondsPerTime;
      run.timeSource = "--seconds-per-time";
    } else {
      throw IoError("run '" + dir +
                    "': no time_h column in timeseries.csv, no units.toml; give --seconds-per-time");
    }
    time = t.column("time");
    for (double& v : time) v *= spt;
  }

  // Conductivity.
  std::vector<double> k;
  std::size_t first = 0;
  if (t.has("k_over_k0")) {
    k = t.column("k_over_k0");
    run.kSource = "k_over_k0";
  } else {
    const std::vector<double>& v = t.column("mean_vy");
    const std::vector<double>& t0 = t.column("time");
    double vmax = 0.0;
    for (double x : v) vmax = std::max(vmax, std::abs(x));
    while (first < v.size() && (t0[first] < referenceTime || !(std::abs(v[first]) > 1e-9 * vmax))) ++first;
    if (first == v.size())
      throw IoError(
          "'" + series + "': mean_vy is zero in every row" +
          (referenceTime > 0.0 ? " from time " + printfNumber("%g", referenceTime) + " t0 on" : std::string()) +
          "; k/k0 is undefined");
    for (double x : v) k.push_back(x / v[first]);
    run.kSource = "mean_vy";
  }
  for (std::size_t i = first; i < t.rows(); ++i) {
    if (!std::isfinite(time[i]) || !std::isfinite(k[i]))
      throw IoError("'" + series + "' line " + std::to_string(t.line(i)) + ": time or k/k0 is not finite");
    if (!run.time.empty() && !(time[i] > run.time.back()))
      throw IoError("'" + series + "' line " + std::to_string(t.line(i)) + ": time does not increase");
    run.time.push_back(time[i]);
    run.kOverK0.push_back(k[i]);
  }
  if (run.time.size() < 2) throw IoError("'" + series + "' needs at least 2 rows with k/k0 to compare");
  return run;
}

MatchResult matchRun(const ExperimentLog& log, const SimulationRun& run, const MatchOptions& options) {
  MatchResult r;
  r.distance = std::numeric_limits<double>::quiet_NaN();
  const double t0 = std::max(log.time.front(), run.time.front());
  const double t1 = std::min(log.time.back(), run.time.back());
  if (!(t1 > t0)) return r;
  r.overlapHours = (t1 - t0) / 3600.0;
  double sum = 0.0;
  std::size_t j = 0;  // run.time[j] <= te < run.time[j + 1]
  for (std::size_t i = 0; i < log.size(); ++i) {
    const double te = log.time[i];
    if (te < t0 || te > t1) continue;
    while (j + 2 < run.time.size() && run.time[j + 1] <= te) ++j;
    const double f = (te - run.time[j]) / (run.time[j + 1] - run.time[j]);
    const double ks = run.kOverK0[j] + f * (run.kOverK0[j + 1] - run.kOverK0[j]);
    const double diff = ks - log.kOverK0[i];
    sum += diff * diff;
    ++r.samples;
  }
  r.ranked = r.overlapHours >= options.minOverlapHours && r.samples >= options.minSamples && r.samples > 0;
  if (r.ranked) r.distance = std::sqrt(sum / r.samples);
  return r;
}

std::vector<MatchResult> rankRuns(const ExperimentLog& log, const std::vector<SimulationRun>& runs,
                                  const MatchOptions& options) {
  std::vector<MatchResult> all;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    all.push_back(matchRun(log, runs[i], options));
    all.back().run = i;
  }
  std::stable_sort(all.begin(), all.end(), [](const MatchResult& a, const MatchResult& b) {
    if (a.ranked != b.ranked) return a.ranked;
    return a.ranked && a.distance < b.distance;
  });
  return all;
}

std::optional<BestEps> bestEps(const std::vector<MatchResult>& ranking,
                               const std::vector<SimulationRun>& runs) {
  std::map<double, EpsNeighbour> perEps;  // smallest distance per eps_cc
  for (const MatchResult& r : ranking) {
    if (!r.ranked) continue;
    const SimulationRun& run = runs[r.run];
    auto it = perEps.find(run.epsCC);
    if (it == perEps.end() || r.distance < it->second.distance)
      perEps[run.epsCC] = {run.epsCC, r.distance, run.name};
  }
  if (perEps.empty()) return std::nullopt;
  auto best = perEps.begin();
  for (auto it = perEps.begin(); it != perEps.end(); ++it)
    if (it->second.distance < best->second.distance) best = it;
  BestEps b{best->second, std::nullopt, std::nullopt};
  if (best != perEps.begin()) b.lower = std::prev(best)->second;
  if (std::next(best) != perEps.end()) b.higher = std::next(best)->second;
  return b;
}

std::string rankingText(const ExperimentLog& log, const std::vector<MatchResult>& ranking,
                        const std::vector<SimulationRun>& runs, const MatchOptions& options) {
  std::vector<std::vector<std::string>> rows = {
      {"rank", "run", "eps_cc/kT", "distance", "overlap/h", "samples", "time from", "note"}};
  int rank = 0;
  for (const MatchResult& r : ranking) {
    const SimulationRun& run = runs[r.run];
    rows.push_back({r.ranked ? std::to_string(++rank) : "-", run.name, printfNumber("%g", run.epsCC),
                    r.ranked ? printfNumber("%.4g", r.distance) : "-", printfNumber("%.3g", r.overlapHours),
                    std::to_string(r.samples), run.timeSource, unrankedReason(r, options)});
  }
  std::vector<std::size_t> w(rows[0].size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) w[c] = std::max(w[c], row[c].size());
  std::ostringstream os;
  os << header(log, options, "");
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) line += (c ? "  " : "") + pad(row[c], w[c]);
    os << line.substr(0, line.find_last_not_of(' ') + 1) << "\n";
  }
  double shortest = 0.0, longest = 0.0;
  for (const MatchResult& r : ranking)
    if (r.ranked) {
      shortest = shortest == 0.0 ? r.overlapHours : std::min(shortest, r.overlapHours);
      longest = std::max(longest, r.overlapHours);
    }
  if (longest > 1.01 * shortest)
    os << "note: the overlaps differ (" << printfNumber("%.3g", shortest) << " to " << printfNumber("%.3g", longest)
       << " h), so the distances cover different stretches of the log\n";
  if (const auto b = bestEps(ranking, runs)) {
    auto one = [](const EpsNeighbour& e) {
      return printfNumber("%g", e.epsCC) + " kT: distance " + printfNumber("%.4g", e.distance) + " (run " + e.run + ")";
    };
    os << "best eps_cc = " << one(b->best) << "\n";
    os << "  next smaller eps_cc: " << (b->lower ? one(*b->lower) : std::string("none ranked")) << "\n";
    os << "  next larger eps_cc:  " << (b->higher ? one(*b->higher) : std::string("none ranked")) << "\n";
  } else {
    os << "no run overlaps the log by " << printfNumber("%g", options.minOverlapHours) << " h and "
       << options.minSamples << " samples: nothing to rank\n";
  }
  return os.str();
}

std::string rankingCsv(const ExperimentLog& log, const std::vector<MatchResult>& ranking,
                       const std::vector<SimulationRun>& runs, const MatchOptions& options) {
  std::ostringstream os;
  os << provenanceComment() << header(log, options, "# ")
     << "# eps_cc: kT; distance: dimensionless (k/k0); overlap_h: h\n"
     << "rank,run,eps_cc,distance,overlap_h,samples,time_source,k_source\n";
  int rank = 0;
  for (const MatchResult& r : ranking) {
    const SimulationRun& run = runs[r.run];
    std::string name = run.name;
    if (name.find_first_of(",\"") != std::string::npos) {
      std::string q = "\"";
      for (char c : name) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
      name = q + "\"";
    }
    os << (r.ranked ? std::to_string(++rank) : "") << "," << name << "," << printfNumber("%.10g", run.epsCC) << ","
       << (r.ranked ? printfNumber("%.10g", r.distance) : "") << "," << printfNumber("%.10g", r.overlapHours) << ","
       << r.samples << "," << run.timeSource << "," << run.kSource << "\n";
  }
  return os.str();
}

}  // namespace clogsim::study
