#pragma once
// Study files: several runs of one set-up, each a folder of the study.
//   [study]
//   name = "stickiness"                 # folder under out/ unless -o
//   config = ["base.toml"]              # config files, relative to this file
//   set = ["colloids.wall=sticky"]      # overrides for every run
//   [[run]]
//   name = "eps02"                      # folder of the run
//   set = ["colloids.eps_cc=2"]         # overrides of this run
// Every run's config is validated when the file is read, before the first
// run starts (clogsim study).
#include <string>
#include <vector>

namespace clogsim::study {

struct StudyRun {
  std::string name;
  std::vector<std::string> sets;
};

struct Study {
  std::string name;
  std::vector<std::string> configs;  ///< resolved paths
  std::vector<std::string> sets;
  std::vector<StudyRun> runs;
};

/// Reads and checks a study file; throws ConfigError naming the file, the run and the problem.
Study readStudy(const std::string& path);

}  // namespace clogsim::study
