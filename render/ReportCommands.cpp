#include "ReportCommands.h"

#include <unistd.h>
#include <vtkImageData.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "DepositKymograph.h"
#include "HeadlessGL.h"
#include "ImageIO.h"
#include "ReportFigures.h"
#include "RunFolder.h"
#include "core/StopSignal.h"
#include "core/CliChecks.h"
#include "core/Errors.h"
#include "core/Files.h"
#include "study/ReportPage.h"
#include "study/StudyReport.h"

namespace clogsim::render {
namespace fs = std::filesystem;

struct ReportCommands::Options {
  CLI::App* report = nullptr;
  std::vector<std::string> inputs;
  std::string output, log, title;
  int width = 1280, height = 720;
};

namespace {

constexpr const char* kMarker = ".clogsim-report";

// A run's name as a folder name inside the report.
std::string folderName(const std::string& name) {
  std::string s;
  for (char c : name) s += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
  return s.empty() || s[0] == '.' ? "_" + s : s;
}

std::string utcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

// The run's movie: movie.mp4 first, else the first *.mp4, *.ogv or *.webm in its folder.
std::string findMovie(const std::string& dir) {
  if (fs::is_regular_file(fs::path(dir) / "movie.mp4")) return (fs::path(dir) / "movie.mp4").string();
  std::vector<std::string> found;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".mp4" || ext == ".ogv" || ext == ".webm")) found.push_back(e.path().string());
  }
  std::sort(found.begin(), found.end());
  return found.empty() ? "" : found.front();
}

// What the figures need of one run, read before anything is written.
struct RunViews {
  GridTile tile;
  std::optional<CoverageHistory> coverage;
  std::string coverageMissing;
  std::string movie;
};

RunViews readViews(const study::ReportRun& r, bool withName) {
  RunViews v;
  v.tile = runGridTile(r, withName);
  if (!r.hasConfig) {
    v.coverageMissing = "the run has not started writing";
    return v;
  }
  v.movie = findMovie(r.dir);
  if (r.discs == 0) {
    v.coverageMissing = "a run without discs";
    return v;
  }
  try {
    v.coverage = readCoverage(r.dir, readRunInfo(r.dir));
  } catch (const IoError& e) {
    v.coverageMissing = e.what();
  }
  return v;
}

void copyInto(const std::string& from, const fs::path& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw IoError("cannot copy '" + from + "' to '" + to.string() + "': " + ec.message());
}

// Writes `image` to root/file; the figure names it relative to the report folder.
study::ReportFigure writeFigure(vtkImageData* image, const fs::path& root, const std::string& file,
                                const std::string& caption) {
  writePng(image, (root / file).string());
  int dims[3];
  image->GetDimensions(dims);
  return {file, caption, dims[0], dims[1]};
}

int writeReport(const std::vector<std::string>& inputs, std::string output,
                const std::string& logPath, std::string title, int width, int height) {
  // ---- read and check everything ----
  const std::vector<study::ReportRun> runs = study::collectRuns(inputs);
  std::optional<study::LogComparison> log;
  if (!logPath.empty()) {
    try {
      log = study::compareWithLog(logPath, runs);
    } catch (const IoError& e) {
      throw ConfigError(std::string("--log: ") + e.what());
    }
  }
  const std::vector<study::DarcySet> darcy = study::darcySets(runs);
  // A tile says the run's name only where the parameters alone would not tell two runs apart.
  std::map<std::string, int> labelUses;
  for (const study::ReportRun& r : runs) ++labelUses[r.label()];
  std::vector<RunViews> views;
  for (const study::ReportRun& r : runs) {
    StopSignal::checkStop("the report (nothing written)");
    views.push_back(readViews(r, labelUses[r.label()] > 1));
  }

  const bool oneStudy = inputs.size() == 1 && !fs::is_regular_file(fs::path(inputs.front()) / "config.toml");
  if (output.empty()) output = oneStudy ? (fs::path(inputs.front()) / "report").string() : "report";
  if (title.empty())
    title = oneStudy ? fs::path(inputs.front()).lexically_normal().string() : std::to_string(runs.size()) + " runs";
  const fs::path out = fs::path(output).lexically_normal();
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) throw ConfigError("-o '" + output + "' exists and is not a folder");
    if (!fs::exists(out / kMarker) && !fs::is_empty(out))
      throw ConfigError("-o '" + output + "' exists and is not a clogsim report (no " + kMarker +
                        "); choose another folder");
  }
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  prepareOutputDirectory(parent.string());
  // Warnings only once the input is known to make a report (bad input is a single error line).
  for (const study::DarcySet& s : darcy)
    if (!s.problem.empty())
      std::fprintf(stderr, "clogsim: warning: Darcy set '%s': %s; the report shows no curve for it\n", s.label.c_str(),
                   s.problem.c_str());
  const std::string pid = std::to_string(::getpid());
  const fs::path tmp = parent / (out.filename().string() + ".tmp-" + pid);

  // ---- write the folder under a temporary name ----
  fs::remove_all(tmp);
  try {
    fs::create_directories(tmp / "figures");
    study::ReportPageInput page;
    page.title = title;
    page.program = versionString();
    page.created = utcNow();
    page.command = "clogsim report";
    for (const std::string& in : inputs) page.command += " " + in;
    page.command += " -o " + output;
    if (!logPath.empty()) page.command += " --log " + logPath;
    page.runs = runs;
    page.darcy = darcy;
    page.log = log;

    const study::ExperimentLog* lab = log ? &log->log : nullptr;
    {
      OffscreenContext context(width, height);
      std::vector<std::string> notes;
      auto plot = [&](RunColumn column, const std::string& file, const std::string& caption,
                      std::optional<study::ReportFigure>& slot, std::vector<std::string>* n) {
        try {
          const PlotSpec spec = studyPlot(runs, column, column == RunColumn::KOverK0 ? lab : nullptr, n);
          slot = writeFigure(renderPlot(context, spec), tmp, "figures/" + file, caption);
        } catch (const std::invalid_argument& e) {
          page.notes.push_back(std::string("no plot: ") + e.what());
        }
      };
      plot(RunColumn::KOverK0, "k_over_k0.png",
           "k/k0 (the solvent's mean velocity over the clean channel's at the same gradient) of every run "
           "against physical time; colour: eps_cc, dashed: walls other than sticky, line width: Peclet number" +
               std::string(lab ? "; points: the laboratory log, k/k0 = (dP0/Q0)/(dP/Q)." : "."),
           page.kPlot, &notes);
      plot(RunColumn::Deposited, "deposited.png",
           "Discs on a wall or in a deposit connected to one, every run, against time (same key).", page.depositedPlot,
           nullptr);
      plot(RunColumn::LargestCluster, "largest_cluster.png",
           "Discs in the largest bonded cluster (deposited or free), every run, against time (same key).",
           page.clusterPlot, nullptr);
      page.notes.insert(page.notes.end(), notes.begin(), notes.end());
      bool anyFit = false;
      for (const study::DarcySet& s : darcy) anyFit = anyFit || s.fit.has_value();
      if (anyFit)
        page.darcyPlot = writeFigure(renderPlot(context, darcyPlot(darcy)), tmp, "figures/darcy.png",
                                     "Mean flux after run.warmup against the pressure gradient, log-log, for each "
                                     "Darcy set (points) with its weighted fit (dashed). Darcy's law: slope 1.");
    }
    {
      std::vector<GridTile> tiles;
      for (const RunViews& v : views) tiles.push_back(v.tile);
      const GridLayout lay = runGridLayout(tiles, width, static_cast<int>(1.3 * width));
      OffscreenContext context(lay.width, lay.height);
      page.grid = writeFigure(renderRunGrid(context, tiles, lay, "Last saved step of every run (microscope view, flow -->)"),
                              tmp, "figures/runs_grid.png",
                              "The microscope view (brightfield look, 2 um per a0) of every run's last saved colloid "
                              "step, labelled with the run and its time; darker discs are deposited.");
    }
    {
      OffscreenContext context(960, 540);
      for (std::size_t i = 0; i < runs.size(); ++i) {
        StopSignal::checkStop("the report (the old report, if any, is kept)");
        const study::ReportRun& r = runs[i];
        study::ReportRunFiles f;
        const fs::path sub = fs::path("runs") / folderName(r.name);
        fs::create_directories(tmp / sub);
        if (r.hasConfig) {
          writeFileAtomic((tmp / sub / "config.toml").string(), r.configText, false);
          f.config = (sub / "config.toml").string();
        }
        if (fs::is_regular_file(fs::path(r.dir) / "summary.txt")) {
          copyInto((fs::path(r.dir) / "summary.txt").string(), tmp / sub / "summary.txt");
          f.summary = (sub / "summary.txt").string();
        }
        if (!views[i].movie.empty()) {
          const std::string name = "movie" + fs::path(views[i].movie).extension().string();
          copyInto(views[i].movie, tmp / sub / name);
          f.movie = (sub / name).string();
        }
        if (views[i].coverage) {
          const auto image = renderDepositKymograph(context, *views[i].coverage, r.name + ": " + r.label());
          f.kymograph = writeFigure(image, tmp, (sub / "deposit_map.png").string(), "");
        } else {
          f.kymographMissing = views[i].coverageMissing;
        }
        page.files.push_back(f);
      }
    }
    if (log) {
      copyInto(logPath, tmp / "lab_log.csv");
      page.logFile = "lab_log.csv";
    }
    page.csvFile = "runs.csv";
    writeFileAtomic((tmp / "runs.csv").string(), study::runsCsv(runs, log), false);
    writeFileAtomic((tmp / "index.html").string(), study::reportHtml(page), false);
    writeFileAtomic((tmp / kMarker).string(), provenanceComment() + "# a clogsim report folder\n", false);

    // ---- into place ----
    const fs::path old = parent / (out.filename().string() + ".old-" + pid);
    if (fs::exists(out)) fs::rename(out, old);
    fs::rename(tmp, out);
    fs::remove_all(old);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  int finished = 0, ranked = 0;
  for (const study::ReportRun& r : runs) finished += r.finished ? 1 : 0;
  if (log)
    for (const study::MatchResult& m : log->ranking) ranked += m.ranked ? 1 : 0;
  std::printf("wrote %s/index.html: %zu runs (%d finished, %zu running), %zu Darcy set%s%s\n", out.string().c_str(),
              runs.size(), finished, runs.size() - finished, darcy.size(), darcy.size() == 1 ? "" : "s",
              log ? (", " + std::to_string(ranked) + " ranked against the log").c_str() : "");
  for (const study::ReportRun& r : runs) {
    if (r.rows() == 0) {
      std::printf("  %-24s %-9s %s\n", r.name.c_str(), r.finished ? "finished" : "running", r.note.c_str());
      continue;
    }
    std::printf("  %-24s %-9s %-20s final k/k0 %6.3f  deposited %5.1f %%  blocked %.3g %s\n", r.name.c_str(),
                r.finished ? "finished" : "running", study::outcomeName(r.outcome.outcome), r.outcome.finalKOverK0,
                100.0 * r.outcome.finalDepositedFraction, r.outcome.blockedTime, r.timeUnit.c_str());
  }
  return 0;
}

}  // namespace

ReportCommands::ReportCommands(CLI::App& app) : o_(std::make_unique<Options>()) {
  Options& o = *o_;
  o.report = app.add_subcommand(
      "report", "a study as one page for a browser: plots of every run, the run grid, Darcy, outcome table");
  o.report->add_option("DIR", o.inputs, "a study folder (out/<study>/, its runs one level down) or run folders")
      ->required();
  o.report->add_option("-o,--output", o.output,
                       "report folder (default: DIR/report for one study folder, else ./report); an earlier "
                       "report there is replaced");
  o.report->add_option("--log", o.log,
                       "laboratory log to overlay and rank against (time_<s|min|h>, dp_<unit>, q_<unit>; "
                       "src/study/ExperimentLog.h)");
  o.report->add_option("--title", o.title, "title of the page (default: the study folder)");
  o.report->add_option("--width", o.width, "plot width in pixels (the run grid too)")->check(cli::numberIn(320, 4096));
  o.report->add_option("--height", o.height, "plot height in pixels")->check(cli::numberIn(180, 4096));
}

ReportCommands::~ReportCommands() = default;

bool ReportCommands::chosen() const { return static_cast<bool>(*o_->report); }

int ReportCommands::run() {
  const Options& o = *o_;
  return writeReport(o.inputs, o.output, o.log, o.title, o.width, o.height);
}

}  // namespace clogsim::render
