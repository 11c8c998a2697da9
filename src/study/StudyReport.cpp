#include "study/StudyReport.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/CsvTable.h"
#include "core/Errors.h"
#include "core/Files.h"
#include "io/ConfigFile.h"
#include "sim/Config.h"
#include "core/Format.h"

namespace clogsim::study {
namespace fs = std::filesystem;
namespace {

std::string readWhole(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// The "# program: ..." line clogsim writes on top of every file.
std::string programLine(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("# program: ", 0) == 0) return line.substr(11);
  return "";
}

bool looksLikeStartingRun(const fs::path& d) {
  return fs::exists(d / "units.toml") || fs::exists(d / "timeseries.csv") || fs::is_directory(d / "checkpoints");
}

// "eps2" before "eps10": digit runs compare as numbers.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      const std::string da = a.substr(i, ie - i), db = b.substr(j, je - j);
      const std::size_t za = da.find_first_not_of('0'), zb = db.find_first_not_of('0');
      const std::string na = za == std::string::npos ? "" : da.substr(za), nb = zb == std::string::npos ? "" : db.substr(zb);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::string boxText(const DarcyPoint& p) { return std::to_string(p.lx) + " x " + std::to_string(p.ly); }

const std::vector<double>* optionalColumn(const CsvTable& t, const char* name) {
  return t.has(name) ? &t.column(name) : nullptr;
}

}  // namespace

std::string ReportRun::label() const {
  if (!hasConfig) return name;
  std::string s;
  if (discs == 0) {
    s = "no discs";
  } else {
    s = printfNumber("%g kT", epsCC) + ", " + wall;
  }
  s += peclet > 0.0 ? ", Pe " + printfNumber("%g", peclet) : ", g " + printfNumber("%.3g", bodyForce);
  return s;
}

ReportRun loadReportRun(const std::string& dir, const std::string& name, const OutcomeRule& rule) {
  const fs::path d(dir);
  ReportRun r;
  r.dir = dir;
  r.name = name;
  r.finished = fs::exists(d / "summary.txt");
  const fs::path configPath = d / "config.toml";
  if (!fs::is_regular_file(configPath)) {
    r.note = "starting: no config.toml yet (measuring k0)";
    return r;
  }
  r.hasConfig = true;
  r.configText = readWhole(configPath);
  r.revision = programLine(r.configText);
  Config c;
  try {
    loadConfigFile(c, configPath.string());
  } catch (const ConfigError& e) {
    throw ConfigError("run '" + dir + "': " + e.what());
  }
  try {
    const toml::table t = toml::parse(r.configText, configPath.string());
    r.wall = t.at_path("colloids.wall").value_or(std::string("?"));
  } catch (const toml::parse_error& e) {
    throw ConfigError("'" + configPath.string() + "': " + std::string(e.description()));
  }
  r.epsCC = c.colloids.epsCC;
  try {
    r.bodyForce = bodyForce(c);
    r.peclet = driving(c).peclet;
  } catch (const std::exception&) {
    r.peclet = 0.0;
  }
  r.gradient = c.solvent.density * c.solvent.mass * r.bodyForce;
  r.lx = c.box.lx;
  r.ly = c.box.ly;
  r.diameter = c.colloids.diameter;
  r.discs = colloidCount(c);
  r.steps = c.run.steps;
  r.mdSteps = c.colloids.mdSteps;
  r.seed = c.run.seed;
  r.secondsPerTime = c.output.secondsPerTime;

  const fs::path seriesPath = d / "timeseries.csv";
  if (!fs::is_regular_file(seriesPath)) {
    if (r.finished) throw ConfigError("run '" + dir + "' has summary.txt but no timeseries.csv");
    r.note = "no timeseries.csv yet";
    return r;
  }
  CsvTable t = [&] {
    try {
      return readRunTimeSeries(dir);
    } catch (const IoError& e) {
      throw ConfigError(std::string(e.what()));
    }
  }();
  if (t.rows() == 0) {
    if (r.finished) throw ConfigError("'" + seriesPath.string() + "' has no rows, but the run has summary.txt");
    r.note = "no time-series rows yet";
    return r;
  }
  OutcomeColumns oc;
  try {
    oc = outcomeColumns(t, &r.timeUnit);
  } catch (const IoError& e) {
    throw ConfigError(std::string(e.what()));
  }
  r.time = oc.time;
  r.deposited = oc.deposited;
  if (const auto* k = optionalColumn(t, "k_over_k0")) r.kOverK0 = *k;
  if (const auto* l = optionalColumn(t, "largest_cluster")) r.largestCluster = *l;
  if (const auto* x = optionalColumn(t, "detachments")) r.detachments = *x;
  r.stepsDone = static_cast<std::int64_t>(t.column("step").back());
  try {
    r.outcome = classifyOutcome(oc, rule);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("'" + seriesPath.string() + "': " + e.what());
  }
  r.finalLargestCluster = r.largestCluster.empty() ? 0.0 : r.largestCluster.back();
  r.finalDetachments = r.detachments.empty() ? 0.0 : r.detachments.back();
  return r;
}

std::vector<ReportRun> collectRuns(const std::vector<std::string>& inputs, const OutcomeRule& rule) {
  if (inputs.empty()) throw ConfigError("report needs a study folder or run folders");
  struct Found {
    std::string dir, name, parent;
  };
  std::vector<Found> found;
  for (const std::string& in : inputs) {
    const fs::path p(in);
    if (!fs::exists(p)) throw ConfigError("'" + in + "' does not exist");
    if (!fs::is_directory(p)) throw ConfigError("'" + in + "' is a file, not a run folder or a study folder");
    const std::string own = p.filename().empty() ? p.parent_path().filename().string() : p.filename().string();
    if (fs::is_regular_file(p / "config.toml")) {
      fs::path whole = fs::absolute(p).lexically_normal();
      if (whole.filename().empty()) whole = whole.parent_path();  // "run/" names the folder "run"
      found.push_back({in, own, whole.parent_path().filename().string()});
      continue;
    }
    std::vector<fs::path> subs;
    bool anyEntry = false;
    for (const fs::directory_entry& e : fs::directory_iterator(p)) {
      anyEntry = true;
      if (e.is_directory() && (fs::is_regular_file(e.path() / "config.toml") || looksLikeStartingRun(e.path())))
        subs.push_back(e.path());
    }
    if (subs.empty()) {
      if (!anyEntry) throw ConfigError("'" + in + "' is an empty study folder: no run folders in it yet");
      if (looksLikeStartingRun(p))
        throw ConfigError("'" + in + "' is a run that has not written its config.toml yet (measuring k0?); "
                          "report it when it has rows");
      throw ConfigError("'" + in + "' is not a run folder (no config.toml) and holds no run folders");
    }
    std::sort(subs.begin(), subs.end(), [](const fs::path& a, const fs::path& b) {
      return naturalLess(a.filename().string(), b.filename().string());
    });
    for (const fs::path& s : subs) found.push_back({s.string(), s.filename().string(), own});
  }
  // Unique names: a name used twice gets its study folder's name in front.
  std::map<std::string, int> uses;
  for (const Found& f : found) ++uses[f.name];
  std::set<std::string> taken;
  std::vector<ReportRun> runs;
  for (const Found& f : found) {
    std::string name = uses[f.name] > 1 && !f.parent.empty() ? f.parent + "/" + f.name : f.name;
    for (int k = 2; taken.count(name); ++k) name = f.name + " (" + std::to_string(k) + ")";
    taken.insert(name);
    runs.push_back(loadReportRun(f.dir, name, rule));
  }
  std::set<std::string> seen;
  for (const ReportRun& r : runs)
    if (!seen.insert(fs::weakly_canonical(r.dir).string()).second)
      throw ConfigError("run folder '" + r.dir + "' is given twice");
  return runs;
}

std::vector<DarcySet> darcySets(const std::vector<ReportRun>& runs) {
  // Group by the medium: wall, well depth, disc diameter and count.
  std::map<std::string, std::vector<std::size_t>> groups;
  std::vector<std::string> order;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ReportRun& r = runs[i];
    if (!r.finished || !r.hasConfig || !(r.gradient > 0.0)) continue;
    const std::string key = r.discs == 0 ? "no discs" : r.wall + "|" + printfNumber("%.12g", r.epsCC) + "|" +
                                                            printfNumber("%.12g", r.diameter) + "|" +
                                                            std::to_string(r.discs);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(i);
  }
  std::vector<DarcySet> sets;
  for (const std::string& key : order) {
    std::vector<std::size_t> idx = groups[key];
    std::set<double> gradients;
    for (std::size_t i : idx) gradients.insert(runs[i].gradient);
    if (gradients.size() < 2) continue;
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return runs[a].gradient < runs[b].gradient; });
    DarcySet s;
    const ReportRun& first = runs[idx.front()];
    s.label = first.discs == 0 ? "no discs" : printfNumber("%g kT", first.epsCC) + ", " + first.wall;
    s.runs = idx;
    try {
      for (std::size_t i : idx) s.points.push_back(darcyPoint(runs[i].dir));
      // A Darcy curve is one channel at several gradients: the fluxes of other boxes are not on it.
      for (const DarcyPoint& p : s.points)
        if (p.lx != s.points.front().lx || p.ly != s.points.front().ly)
          throw ConfigError("runs with different box sizes in one Darcy set: '" + s.points.front().run + "' is " +
                            boxText(s.points.front()) + " a0, '" + p.run + "' is " + boxText(p) +
                            " a0; a Darcy curve is one channel at several gradients");
      s.fit = fitDarcy(s.points);
    } catch (const std::exception& e) {
      s.problem = e.what();
      s.fit.reset();
    }
    sets.push_back(std::move(s));
  }
  return sets;
}

LogComparison compareWithLog(const std::string& logPath, const std::vector<ReportRun>& runs,
                             const MatchOptions& options) {
  LogComparison c;
  c.log = ExperimentLog::read(logPath);
  c.options = options;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ReportRun& r = runs[i];
    if (r.rows() == 0) {
      c.notCompared.push_back(r.name + ": no rows yet");
      continue;
    }
    try {
      c.compared.push_back(SimulationRun::load(r.dir));
      c.compared.back().name = r.name;
      c.index.push_back(i);
    } catch (const std::exception& e) {
      c.notCompared.push_back(r.name + ": " + e.what());
    }
  }
  if (!c.compared.empty()) c.ranking = rankRuns(c.log, c.compared, options);
  return c;
}

std::string runsCsv(const std::vector<ReportRun>& runs, const std::optional<LogComparison>& log) {
  std::map<std::size_t, std::pair<int, double>> rank;  // report index -> rank, distance
  if (log) {
    int k = 0;
    for (const MatchResult& m : log->ranking)
      if (m.ranked) rank[log->index[m.run]] = {++k, m.distance};
  }
  std::ostringstream os;
  os << provenanceComment()
     << "# one row per run of the report; status: finished or running; eps_cc: kT; peclet: flow Peclet number; "
        "gradient: dP/dy, kT/a0^3; lx, ly: a0; steps_done, steps: collision steps; duration: in time_unit; "
        "final_k_over_k0, deposited_fraction: means over the final window (study/Outcome.h); largest_cluster, detachments: last row; blocked_time: in time_unit; "
        "outcome: study/Outcome.h; rank, distance: against the log (empty when not ranked)\n"
     << "run,status,wall,eps_cc,peclet,gradient,lx,ly,discs,seed,steps_done,steps,time_unit,duration,"
        "final_k_over_k0,deposited_fraction,largest_cluster,detachments,blocked_time,outcome,rank,distance\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ReportRun& r = runs[i];
    auto csvText = [](std::string s) {
      return s.find_first_of(",\"") == std::string::npos ? s : "\"" + s + "\"";
    };
    os << csvText(r.name) << "," << (r.finished ? "finished" : "running") << "," << r.wall << "," << r.epsCC << ","
       << r.peclet << "," << r.gradient << "," << r.lx << "," << r.ly << "," << r.discs << "," << r.seed << ","
       << r.stepsDone << "," << r.steps << "," << r.timeUnit << ",";
    if (r.rows() > 0) {
      os << r.duration() << "," << r.outcome.finalKOverK0 << "," << r.outcome.finalDepositedFraction << ","
         << r.finalLargestCluster << "," << r.finalDetachments << "," << r.outcome.blockedTime << ","
         << outcomeName(r.outcome.outcome);
    } else {
      os << ",,,,,,";
    }
    os << ",";
    if (rank.count(i)) os << rank[i].first << "," << rank[i].second;
    else os << ",";
    os << "\n";
  }
  return os.str();
}

}  // namespace clogsim::study
