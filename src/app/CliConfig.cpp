#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "app/CliConfig.h"

#include <CLI/CLI.hpp>

#include "core/CliChecks.h"
#include "core/Threads.h"

namespace clogsim {

void addConfigOptions(CLI::App* app, CommonOptions& o) {
  app->add_option("-c,--config", o.configFiles,
                  "TOML config file (repeatable, applied in order; every key: clogsim keys)");
  app->add_option("-s,--set", o.sets, "override a config key: section.key=value (repeatable)");
  app->add_option("-t,--threads", o.threads, "OpenMP threads (default: run.threads, else all cores)")
      ->check(cli::nonNegative());
}

void applyOptions(Config& c, const CommonOptions& o) {
  for (const std::string& f : o.configFiles) loadConfigFile(c, f);
  for (const std::string& s : o.sets) applySetting(c, s);
  if (o.threads >= 0) c.run.threads = o.threads;
}

Config resolveConfig(const CommonOptions& o) {
  Config c;
  applyOptions(c, o);
  validate(c);
  configureThreads(c.run.threads);
  return c;
}

}  // namespace clogsim
