#pragma once
// The study subcommands of clogsim (issue 4), registered by main.cpp:
//   clogsim calibrate [-c FILE] [--set k=v] [-o calibration.toml]
//       measures the colloid VACF in the capillary (a few discs, repulsive
//       walls, no flow) and writes the time mapping as a config fragment
//       ([flow] colloid_diffusion, [output] seconds_per_time) that later runs
//       load with a second --config;
//   clogsim study FILE.toml [-o DIR] [--dry-run]
//       runs every [[run]] of a study file in turn, one folder each; finished
//       runs (summary.txt present) are skipped, a stopped run continues from
//       its newest checkpoint, and overall progress goes to stderr;
//   clogsim darcy RUN_DIR... [-o darcy.csv]
//       steady flow rate against pressure gradient, with the log-log slope
//       and its standard error.
//
// Study file:
//   [study]
//   name = "stickiness"                 # folder under out/ unless -o
//   config = ["base.toml"]              # config files, relative to this file
//   set = ["colloids.wall=sticky"]      # overrides for every run
//   [[run]]
//   name = "eps02"                      # folder of the run
//   set = ["colloids.eps_cc=2"]         # overrides of this run
#include <memory>

namespace CLI {
class App;
}

namespace clogsim {

class StudyCommands {
 public:
  StudyCommands(CLI::App& app, CLI::App& measure);
  ~StudyCommands();
  StudyCommands(const StudyCommands&) = delete;
  StudyCommands& operator=(const StudyCommands&) = delete;

  bool chosen() const;
  /// Runs the chosen subcommand; returns the exit code; throws ConfigError / IoError.
  int run();

 private:
  struct Options;
  std::unique_ptr<Options> o_;
};

}  // namespace clogsim
