#pragma once
// The key registry: every config key once, with its kind, unit, valid range
// or choices, meaning, and whether a restart may change it. Everything else
// that lists keys derives from here: `clogsim keys` (describeKeys), the
// README's key table (keysMarkdown, checked by a test), the TOML a run folder
// and a checkpoint store (ConfigFile.h), the keys a restart may change and
// the config diff of a restart (restartMayChange, ConfigFile.h), and the
// per-key range checks of ConfigValidation.h.
#include <functional>
#include <string>
#include <vector>

#include "sim/Config.h"

namespace clogsim::config {

enum class Kind { Number, Integer, Bool, Choice, Text };  // Text: a string its key parses

/// The interval a number or integer key must lie in.
struct Range {
  double lo, hi;
  bool loOpen = false, hiOpen = false;  ///< exclusive ends
  bool contains(double v) const {
    return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
  }
  /// "[0, 180)" style text.
  std::string text() const;
  /// What an error message asks for: "lie in [2, 100000]", or "be >= 0" when
  /// there is no practical upper limit.
  std::string requirement() const;
  /// "in [2, 100000]", or ">= 0" when there is no practical upper limit.
  std::string phrase() const;
};

struct Key {
  std::string name;  ///< section.key
  Kind kind;
  std::string unit;  ///< "" when dimensionless
  std::string help;
  Range range{0, 0};                 ///< Number and Integer keys
  std::vector<std::string> choices;  ///< Choice keys, in their documented order
  bool restartMayChange = false;     ///< how long, how fast, how chatty: not the physics
  /// Parses `text` (strictly: no wrap-around, no trailing characters) and
  /// stores it; throws ConfigError naming the key.
  std::function<void(Config&, const std::string& text)> set;
  /// The value as TOML text (strings quoted), exactly readable by set().
  std::function<std::string(const Config&)> get;
  /// The value as a number (Number, Integer, Bool), for range checks.
  std::function<double(const Config&)> value;

  std::string section() const { return name.substr(0, name.find('.')); }
  /// Throws ConfigError if the current value of `c` is outside the range.
  void check(const Config& c) const;
};

/// Every key, in the order of the TOML a run writes.
const std::vector<Key>& keys();
/// The key of that name; throws ConfigError listing the known keys of its section.
const Key& findKey(const std::string& name);
/// "section.key  [unit]  range  help (default ...)", one line per key.
std::vector<std::string> describeKeys();
/// A Markdown table of every key (for the README).
std::string keysMarkdown();
/// The names of the keys a restart may change, "a, b and c".
std::string restartKeysText();

}  // namespace clogsim::config
