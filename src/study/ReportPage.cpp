#include "study/ReportPage.h"
#include "core/Format.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace clogsim::study {
namespace {

// Pixel size of a figure shown at most `maxWidth` wide.
std::string imgTag(const ReportFigure& f, int maxWidth, const std::string& alt) {
  int w = f.width, h = f.height;
  if (w > maxWidth && w > 0) {
    h = static_cast<int>(std::lround(static_cast<double>(h) * maxWidth / w));
    w = maxWidth;
  }
  std::ostringstream os;
  os << "<a href=\"" << htmlEscape(f.file) << "\"><img src=\"" << htmlEscape(f.file) << "\" alt=\""
     << htmlEscape(alt) << "\"";
  if (w > 0 && h > 0) os << " width=\"" << w << "\" height=\"" << h << "\"";
  os << "></a>";
  return os.str();
}

std::string figure(const std::optional<ReportFigure>& f, const std::string& alt, int maxWidth = 1280) {
  if (!f) return "";
  return "<figure>" + imgTag(*f, maxWidth, alt) + "<figcaption>" + htmlEscape(f->caption) +
         "</figcaption></figure>\n";
}

std::string anchor(const std::string& name) {
  std::string a = "run-";
  for (char c : name) a += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return a;
}

const char* outcomeClass(Outcome o) {
  switch (o) {
    case Outcome::NoDeposit: return "o-none";
    case Outcome::WallLayer: return "o-layer";
    case Outcome::TransientBlockage: return "o-transient";
    case Outcome::PermanentBlockage: return "o-permanent";
  }
  return "";
}

std::string timeText(double t, const std::string& unit) {
  if (unit == "h") return printfNumber("%.3g h", t);
  return printfNumber("%.4g t0", t);
}

const char* kStyle = R"(
body { font-family: "DejaVu Sans", Arial, sans-serif; margin: 1.5em auto; max-width: 1500px; padding: 0 1em;
       color: #1a1a1a; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { margin-top: 1.6em; border-bottom: 1px solid #ccc; }
p.prov, p.note { color: #444; font-size: 0.92em; }
nav a { margin-right: 1em; }
table { border-collapse: collapse; font-size: 0.84em; margin: 0.6em 0; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; text-align: right; }
td.nw { white-space: nowrap; }
div.wide { overflow-x: auto; }
th { background: #eee; }
td.l, th.l { text-align: left; }
tr.running td { background: #fff8dc; }
.o-none { background: #e8f4ea; }
.o-layer { background: #fff2c6; }
.o-transient { background: #ffd9b0; }
.o-permanent { background: #f4b6b0; }
figure { margin: 1em 0; }
figcaption { font-size: 0.9em; color: #333; max-width: 1280px; }
img { border: 1px solid #ddd; max-width: 100%; height: auto; }
div.run { display: inline-block; vertical-align: top; width: 620px; margin: 0 1em 1.2em 0; }
div.run h3 { font-size: 1.05em; margin: 0.3em 0; }
code { background: #f3f3f3; padding: 0 0.2em; }
)";

}  // namespace

std::string htmlEscape(const std::string& text) {
  std::string s;
  s.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': s += "&amp;"; break;
      case '<': s += "&lt;"; break;
      case '>': s += "&gt;"; break;
      case '"': s += "&quot;"; break;
      default: s += c;
    }
  }
  return s;
}

std::string reportHtml(const ReportPageInput& p) {
  std::ostringstream os;
  const auto& runs = p.runs;
  int finished = 0;
  for (const ReportRun& r : runs) finished += r.finished ? 1 : 0;
  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
     << "<meta name=\"generator\" content=\"" << htmlEscape(p.program) << "\">\n"
     << "<link rel=\"icon\" href=\"data:,\">\n"  // no favicon request
     << "<title>clogsim study report: " << htmlEscape(p.title) << "</title>\n<style>" << kStyle
     << "</style>\n</head>\n<body>\n";
  os << "<h1>Study report: " << htmlEscape(p.title) << "</h1>\n";
  os << "<p class=\"prov\">Made by " << htmlEscape(p.program) << " on " << htmlEscape(p.created) << " with <code>"
     << htmlEscape(p.command) << "</code>, from " << runs.size() << " run" << (runs.size() == 1 ? "" : "s") << " ("
     << finished << " finished, " << runs.size() - finished << " running). Each run's configuration as it ran "
     << "(every key, with the revision that ran it) is linked in its row of the table";
  if (!p.csvFile.empty()) os << "; the table as CSV: <a href=\"" << htmlEscape(p.csvFile) << "\">" << htmlEscape(p.csvFile) << "</a>";
  os << ".</p>\n";
  os << "<nav><a href=\"#runs\">Runs</a><a href=\"#conductivity\">Conductivity</a><a href=\"#deposits\">Deposits</a>"
     << "<a href=\"#final\">Final state</a><a href=\"#darcy\">Darcy</a>";
  if (p.log) os << "<a href=\"#log\">Laboratory log</a>";
  os << "<a href=\"#each\">Each run</a><a href=\"#rule\">Outcome rule</a></nav>\n";

  // ---- the table ----
  std::map<std::size_t, std::pair<int, double>> rank;
  if (p.log) {
    int k = 0;
    for (const MatchResult& m : p.log->ranking)
      if (m.ranked) rank[p.log->index[m.run]] = {++k, m.distance};
  }
  os << "<h2 id=\"runs\">Runs</h2>\n<div class=\"wide\"><table>\n<tr><th class=\"l\">run</th><th class=\"l\">status</th>"
     << "<th class=\"l\">wall</th><th>eps_cc (kT)</th><th>Pe</th><th>dP/dy (kT/a0<sup>3</sup>)</th>"
     << "<th>box (a0)</th><th>discs</th><th>steps done</th><th>time reached</th><th>final k/k0</th>"
     << "<th>deposited</th><th>largest cluster</th><th>detachments</th><th>time blocked</th>"
     << "<th class=\"l\">outcome</th>";
  if (p.log) os << "<th>rank vs log (RMS)</th>";
  os << "<th class=\"l\">config</th></tr>\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ReportRun& r = runs[i];
    os << "<tr" << (r.finished ? "" : " class=\"running\"") << "><td class=\"l\"><a href=\"#" << anchor(r.name)
       << "\">" << htmlEscape(r.name) << "</a></td><td class=\"l\">" << (r.finished ? "finished" : "<b>running</b>")
       << "</td>";
    if (!r.hasConfig) {
      os << "<td class=\"l\" colspan=\"" << (p.log ? 16 : 15) << "\">" << htmlEscape(r.note) << "</td></tr>\n";
      continue;
    }
    os << "<td class=\"l\">" << htmlEscape(r.discs ? r.wall : "no discs") << "</td><td>" << printfNumber("%g", r.epsCC)
       << "</td><td>" << (r.peclet > 0.0 ? printfNumber("%.3g", r.peclet) : "&ndash;") << "</td><td>"
       << printfNumber("%.3g", r.gradient) << "</td><td class=\"nw\">" << printfNumber("%g", r.lx) << " &times; " << printfNumber("%g", r.ly)
       << "</td><td>" << r.discs << "</td><td class=\"nw\">" << r.stepsDone << " / " << r.steps << "</td>";
    if (r.rows() == 0) {
      os << "<td class=\"l\" colspan=\"7\">" << htmlEscape(r.note) << "</td>";
    } else {
      const OutcomeResult& o = r.outcome;
      os << "<td>" << timeText(r.duration(), r.timeUnit) << "</td><td>"
         << (std::isnan(o.finalKOverK0) ? "&ndash;" : printfNumber("%.3f", o.finalKOverK0)) << "</td><td>"
         << printfNumber("%.1f %%", 100.0 * o.finalDepositedFraction) << "</td><td>" << printfNumber("%g", r.finalLargestCluster)
         << "</td><td>" << printfNumber("%g", r.finalDetachments) << "</td><td>" << timeText(o.blockedTime, r.timeUnit)
         << "</td><td class=\"l nw " << outcomeClass(o.outcome) << "\" title=\"" << htmlEscape(o.reason) << "\">"
         << outcomeName(o.outcome) << (r.finished ? "" : " (so far)") << "</td>";
    }
    if (p.log) {
      const auto it = rank.find(i);
      os << "<td>" << (it == rank.end() ? "&ndash;" : std::to_string(it->second.first) + " (" +
                                                         printfNumber("%.3f", it->second.second) + ")")
         << "</td>";
    }
    os << "<td class=\"l\">";
    if (i < p.files.size() && !p.files[i].config.empty())
      os << "<a href=\"" << htmlEscape(p.files[i].config) << "\">config.toml</a>";
    os << "</td></tr>\n";
  }
  os << "</table></div>\n<p class=\"note\">Final k/k0 and deposited: means over the final window (the last "
     << printfNumber("%g", 100.0 * p.rule.finalWindow) << " % of the run's time); deposited: the share of the discs on a "
     << "wall or in a deposit connected to one; largest cluster: discs in the largest bonded "
     << "cluster at the last row; detachments: deposited discs found free at the next row, over the run; time "
     << "blocked and outcome: <a href=\"#rule\">the outcome rule</a>. A running run is reported with the rows it "
        "has so far (it may also have been stopped: <code>clogsim study</code> continues it).</p>\n";

  // ---- figures ----
  os << "<h2 id=\"conductivity\">Conductivity</h2>\n" << figure(p.kPlot, "k/k0 of every run against time");
  os << "<h2 id=\"deposits\">Deposits</h2>\n"
     << figure(p.depositedPlot, "deposited discs of every run against time")
     << figure(p.clusterPlot, "largest cluster of every run against time");
  for (const std::string& n : p.notes) os << "<p class=\"note\">" << htmlEscape(n) << "</p>\n";
  os << "<h2 id=\"final\">Final state</h2>\n" << figure(p.grid, "the last saved step of every run");

  os << "<h2 id=\"darcy\">Darcy</h2>\n";
  if (p.darcy.empty()) {
    os << "<p>The runs form no Darcy set: no group of finished runs with the same wall, eps_cc, disc size and "
          "disc count at two or more pressure gradients.</p>\n";
  } else {
    os << figure(p.darcyPlot, "Darcy curves");
    os << "<table>\n<tr><th class=\"l\">set</th><th class=\"l\">runs (by gradient)</th><th>log-log slope</th>"
       << "<th>chi2/dof</th><th class=\"l\">note</th></tr>\n";
    for (const DarcySet& s : p.darcy) {
      os << "<tr><td class=\"l\">" << htmlEscape(s.label) << "</td><td class=\"l\">";
      for (std::size_t k = 0; k < s.runs.size(); ++k)
        os << (k ? ", " : "") << htmlEscape(runs[s.runs[k]].name);
      os << "</td>";
      if (s.fit)
        os << "<td>" << printfNumber("%.3f", s.fit->slope) << " &plusmn; " << printfNumber("%.3f", s.fit->slopeError) << "</td><td>"
           << (s.points.size() > 2 ? printfNumber("%.3g", s.fit->chi2PerDof) : "&ndash;") << "</td><td class=\"l\">"
           << (s.points.size() == 2 ? "two points: the error is from the flux errors alone" : "") << "</td>";
      else
        os << "<td>&ndash;</td><td>&ndash;</td><td class=\"l\">no curve: " << htmlEscape(s.problem) << "</td>";
      os << "</tr>\n";
    }
    os << "</table>\n<p class=\"note\">Each point: the mean flux after <code>run.warmup</code> against dP/dy = "
          "rho g, with the standard error from blocks of two slowest-mode lifetimes; the slope is a weighted "
          "least-squares fit of ln(flux) against ln(dP/dy) (Darcy's law: 1), its error scaled by "
          "sqrt(chi2/dof) when that is above 1 (the <code>clogsim darcy</code> fit). Sets: finished runs with "
          "the same wall, eps_cc, disc size and count at two or more gradients.</p>\n";
  }

  if (p.log) {
    const LogComparison& c = *p.log;
    os << "<h2 id=\"log\">Against the laboratory log</h2>\n<p>Log: <a href=\"" << htmlEscape(p.logFile) << "\">"
       << htmlEscape(c.log.source) << "</a> (" << c.log.size() << " samples, k/k0 = (dP0/Q0)/(dP/Q), dP0/Q0 from "
       << "the first " << c.log.baselineSamples << " sample" << (c.log.baselineSamples == 1 ? "" : "s")
       << "). Distance: the RMS difference of k/k0 (the run's, interpolated) at the log's times inside the "
       << "overlap; ranked when the overlap lasts at least " << printfNumber("%g", c.options.minOverlapHours) << " h with "
       << c.options.minSamples << " samples (<code>clogsim compare</code>).</p>\n";
    for (const std::string& comment : c.log.comments)
      if (comment.find("RECONSTRUCTED") != std::string::npos)
        os << "<p class=\"note\"><b>" << htmlEscape(comment) << "</b></p>\n";
    os << "<table>\n<tr><th>rank</th><th class=\"l\">run</th><th>eps_cc (kT)</th><th>RMS distance</th>"
       << "<th>overlap (h)</th><th>samples</th></tr>\n";
    int k = 0;
    for (const MatchResult& m : c.ranking) {
      const SimulationRun& s = c.compared[m.run];
      os << "<tr><td>" << (m.ranked ? std::to_string(++k) : "&ndash;") << "</td><td class=\"l\">"
         << htmlEscape(s.name) << "</td><td>" << printfNumber("%g", s.epsCC) << "</td><td>"
         << (m.ranked ? printfNumber("%.4f", m.distance) : "not ranked") << "</td><td>" << printfNumber("%.3g", m.overlapHours)
         << "</td><td>" << m.samples << "</td></tr>\n";
    }
    os << "</table>\n";
    if (const auto best = bestEps(c.ranking, c.compared))
      os << "<p>Best match: eps_cc = " << printfNumber("%g", best->best.epsCC) << " kT (" << htmlEscape(best->best.run)
         << ", RMS " << printfNumber("%.4f", best->best.distance) << ").</p>\n";
    for (const std::string& n : c.notCompared) os << "<p class=\"note\">Not compared: " << htmlEscape(n) << "</p>\n";
  }

  os << "<h2 id=\"each\">Each run</h2>\n<p class=\"note\">The deposit kymograph of each run: the wall coverage "
        "along the capillary (flow to the right) against time, wall 0 (x = 0) on the left, wall 1 on the right.</p>\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ReportRun& r = runs[i];
    const ReportRunFiles f = i < p.files.size() ? p.files[i] : ReportRunFiles{};
    os << "<div class=\"run\" id=\"" << anchor(r.name) << "\"><h3>" << htmlEscape(r.name) << ": "
       << htmlEscape(r.label()) << (r.finished ? "" : " (running)") << "</h3>\n<p class=\"note\">Folder <code>"
       << htmlEscape(r.dir) << "</code>";
    if (!r.revision.empty()) os << "; run by " << htmlEscape(r.revision);
    if (r.hasConfig) os << "; seed " << r.seed << ", " << r.mdSteps << " MD steps per collision";
    os << ".";
    if (!f.config.empty()) os << " <a href=\"" << htmlEscape(f.config) << "\">config.toml</a>";
    if (!f.summary.empty()) os << " <a href=\"" << htmlEscape(f.summary) << "\">summary.txt</a>";
    if (!f.movie.empty()) os << " <a href=\"" << htmlEscape(f.movie) << "\">movie</a>";
    if (r.rows() > 0) os << "<br>Outcome: " << outcomeName(r.outcome.outcome) << " (" << htmlEscape(r.outcome.reason) << ").";
    if (!r.note.empty()) os << "<br>" << htmlEscape(r.note) << ".";
    os << "</p>\n";
    if (f.kymograph) os << imgTag(*f.kymograph, 600, "deposit kymograph of " + r.name) << "\n";
    else if (!f.kymographMissing.empty()) os << "<p class=\"note\">No kymograph: " << htmlEscape(f.kymographMissing) << "</p>\n";
    os << "</div>\n";
  }

  os << "<h2 id=\"rule\">Outcome rule</h2>\n<p>" << htmlEscape(describeOutcomeRule(p.rule)) << "</p>\n"
     << "<p class=\"note\">Classes, in the colours of the table: <span class=\"o-none\">no deposit</span>, "
        "<span class=\"o-layer\">wall layer</span>, <span class=\"o-transient\">transient blockage</span>, "
        "<span class=\"o-permanent\">permanent blockage</span>. Code: <code>src/study/Outcome.h</code>, "
        "with the borderline cases.</p>\n";
  os << "</body>\n</html>\n";
  return os.str();
}

}  // namespace clogsim::study
