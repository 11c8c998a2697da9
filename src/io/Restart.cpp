#include "io/Restart.h"

#include <filesystem>

#include "core/Errors.h"
#include "io/Checkpoint.h"
#include "io/ConfigFile.h"
#include "io/ConfigKeys.h"
#include "io/ConfigValidation.h"

namespace clogsim {
namespace fs = std::filesystem;

Restart openRestart(const std::string& arg, const std::function<void(Config&)>& commandLine) {
  Restart r;
  r.checkpoint = Checkpoint::find(arg);
  r.runDir = fs::is_regular_file(arg) ? fs::path(r.checkpoint).parent_path().parent_path().string() : arg;
  CheckpointData d = Checkpoint::read(r.checkpoint);
  Config saved;
  loadConfigText(saved, d.configToml, r.checkpoint);
  r.config = saved;
  commandLine(r.config);
  validate(r.config);
  for (const KeyChange& change : changedKeys(saved, r.config))
    if (!config::findKey(change.key).restartMayChange)
      throw ConfigError("the command line sets " + change.key + " = " + change.after + " but checkpoint '" +
                        r.checkpoint + "' was run with " + change.before + "; a restart may change only " +
                        config::restartKeysText());
  r.state.config = r.config;
  r.state.solvent = std::move(d.solvent);
  r.state.colloids = std::move(d.colloids);
  r.state.step = d.step;
  r.accumulators = std::move(d.accumulators);
  return r;
}

}  // namespace clogsim
