#pragma once
// The page of a study report: index.html as text, from the report's data
// (study/StudyReport.h) and the names of the figures drawn for it. A plain
// HTML5 page with its style inline: no script, no network, every link
// relative to the report folder, so it opens from disk in any browser.
#include <optional>
#include <string>
#include <vector>

#include "study/StudyReport.h"

namespace clogsim::study {

struct ReportFigure {
  std::string file;     ///< relative to the report folder
  std::string caption;  ///< plain text
  int width = 0, height = 0;  ///< pixels of the PNG
};

/// The files of one run inside the report folder ("" when there is none).
struct ReportRunFiles {
  std::string config;     ///< copy of config.toml
  std::string summary;    ///< copy of summary.txt
  std::string movie;      ///< copy of the run's movie
  std::optional<ReportFigure> kymograph;
  std::string kymographMissing;  ///< why there is no kymograph
};

struct ReportPageInput {
  std::string title;                ///< e.g. the study folder
  std::string program;              ///< versionString() of the program writing the report
  std::string created;              ///< "2026-12-16 10:00 UTC"
  std::string command;              ///< the command line that made it
  std::vector<ReportRun> runs;
  std::vector<ReportRunFiles> files;  ///< one per run
  std::vector<DarcySet> darcy;
  std::optional<LogComparison> log;
  std::string logFile;  ///< copy of the log in the report folder
  std::optional<ReportFigure> kPlot, depositedPlot, clusterPlot, grid, darcyPlot;
  std::vector<std::string> notes;  ///< said under the figures (runs left out of a plot, ...)
  std::string csvFile;             ///< the table as CSV
  OutcomeRule rule;
};

/// HTML-escapes text (&, <, >, ").
std::string htmlEscape(const std::string& text);

/// The whole page.
std::string reportHtml(const ReportPageInput& page);

}  // namespace clogsim::study
