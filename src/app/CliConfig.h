#pragma once
// The config options every simulating subcommand shares: -c/--config (one or
// more TOML files, applied in order: e.g. a preset, then a calibration),
// -s/--set overrides, -t/--threads; and their resolution into a validated
// Config, before anything is written.
#include <string>
#include <vector>

#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "sim/Config.h"

namespace CLI {
class App;
}

namespace clogsim {

struct CommonOptions {
  std::vector<std::string> configFiles;
  std::vector<std::string> sets;
  int threads = -1;
};

void addConfigOptions(CLI::App* app, CommonOptions& o);

/// Files, then --set, then --threads, then validate(); configures the OpenMP threads.
Config resolveConfig(const CommonOptions& o);

/// Applies files and --set of `o` on top of `c` (no validation).
void applyOptions(Config& c, const CommonOptions& o);

}  // namespace clogsim
