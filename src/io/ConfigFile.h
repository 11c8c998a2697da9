#pragma once
// Config files: TOML in, TOML out. A file holds [section] tables of
// `key = value` (every key: ConfigKeys.h); a `--set section.key=value`
// override applies one key. Values are parsed strictly and range-checked as
// they are read, so an error names the file, the line and the key. The TOML
// written back (toToml) holds every key, reads back to the same Config bit
// for bit, and is what run folders and checkpoints store.
#include <string>
#include <vector>

#include "sim/Config.h"

namespace clogsim {

/// Parses a TOML file and applies it on top of `c`. Throws ConfigError.
void loadConfigFile(Config& c, const std::string& path);
/// Parses TOML text (e.g. the config a checkpoint stores); `origin` names it in errors.
void loadConfigText(Config& c, const std::string& text, const std::string& origin);
/// Applies one `section.key=value` override.
void applySetting(Config& c, const std::string& assignment);
/// Every key as TOML, one [section] each, with units as comments.
std::string toToml(const Config& c);

struct KeyChange {
  std::string key, before, after;  ///< TOML values
};
/// The keys whose values differ between `a` and `b`, in registry order.
std::vector<KeyChange> changedKeys(const Config& a, const Config& b);

}  // namespace clogsim
