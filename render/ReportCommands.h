#pragma once
// `clogsim report`: a study as one page a person reads in a browser.
//   clogsim report DIR... [-o REPORT_DIR] [--log LOG.csv] [--title TEXT]
// DIR: a study folder (out/<study>/, runs one level down) or run folders.
// Writes REPORT_DIR (default DIR/report for one study folder, else ./report):
//   index.html          the page (study/ReportPage.h): table, figures, rule
//   runs.csv            the table
//   figures/*.png       k/k0, deposited, largest cluster, run grid, Darcy
//   runs/<run>/         config.toml, summary.txt, deposit_map.png, the movie
//   lab_log.csv         a copy of --log
// Everything is read and checked before anything is written; the folder is
// built under a temporary name and renamed into place, replacing an earlier
// report (a folder with a .clogsim-report marker) but nothing else.
#include <memory>

namespace CLI {
class App;
}

namespace clogsim::render {

class ReportCommands {
 public:
  explicit ReportCommands(CLI::App& app);
  ~ReportCommands();
  ReportCommands(const ReportCommands&) = delete;
  ReportCommands& operator=(const ReportCommands&) = delete;

  bool chosen() const;
  /// Writes the report; returns the exit code; throws ConfigError for bad input, IoError.
  int run();

 private:
  struct Options;
  std::unique_ptr<Options> o_;
};

}  // namespace clogsim::render
