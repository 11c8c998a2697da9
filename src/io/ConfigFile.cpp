#include "io/ConfigFile.h"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Errors.h"
#include "io/ConfigKeys.h"

namespace clogsim {
namespace {

const char* tomlType(const toml::node& n) {
  if (n.is_string()) return "a string";
  if (n.is_integer()) return "an integer";
  if (n.is_floating_point()) return "a float";
  if (n.is_boolean()) return "a boolean";
  return "a table or array";
}

// The value as text for Key::set, if its TOML type suits the key: numbers
// for number and integer keys, true/false for flags, strings for choices.
std::string nodeText(const toml::node& n, const config::Key& key) {
  using config::Kind;
  const bool number = n.is_integer() || n.is_floating_point();
  const bool fits = (key.kind == Kind::Number || key.kind == Kind::Integer) ? number
                    : key.kind == Kind::Bool                                 ? n.is_boolean()
                                                                             : n.is_string();
  if (!fits) {
    const char* want = key.kind == Kind::Bool                                ? "true or false"
                       : key.kind == Kind::Choice || key.kind == Kind::Text ? "a quoted string"
                                                                             : "a number";
    throw ConfigError("'" + key.name + "' must be " + want + ", not " + tomlType(n));
  }
  if (auto v = n.as_string()) return v->get();
  if (auto v = n.as_integer()) return std::to_string(v->get());
  if (auto v = n.as_floating_point()) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v->get());
    return std::string(buf, res.ptr);
  }
  return n.as_boolean()->get() ? "true" : "false";
}

// Applies every key of a parsed TOML table (a file or a checkpoint's text).
void applyTable(Config& c, const toml::table& root, const std::string& origin) {
  for (const auto& [section, node] : root) {
    const std::string sec(section.str());
    const toml::table* t = node.as_table();
    if (!t) throw ConfigError("config file '" + origin + "': '" + sec + "' must be a [section]");
    for (const auto& [name, value] : *t) {
      const std::string key = sec + "." + std::string(name.str());
      try {
        const config::Key& k = config::findKey(key);
        k.set(c, nodeText(value, k));
      } catch (const ConfigError& e) {
        throw ConfigError("config file '" + origin + "' line " + std::to_string(value.source().begin.line) +
                          ": " + e.what());
      }
    }
  }
}

toml::table parse(const std::string& text, const std::string& origin) {
  try {
    return toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "config file '" << origin << "' line " << e.source().begin.line << ": " << e.description();
    throw ConfigError(os.str());
  }
}

}  // namespace

void loadConfigFile(Config& c, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ConfigError("config file '" + path + "' does not exist");
  if (fs::is_directory(path, ec)) throw ConfigError("config file '" + path + "' is a folder, not a TOML file");
  if (!std::ifstream(path).is_open()) throw ConfigError("config file '" + path + "' cannot be read (no permission?)");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "config file '" << path << "' line " << e.source().begin.line << ": " << e.description();
    throw ConfigError(os.str());
  }
  applyTable(c, root, path);
}

void loadConfigText(Config& c, const std::string& text, const std::string& origin) {
  applyTable(c, parse(text, origin), origin);
}

void applySetting(Config& c, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set expects section.key=value, got '" + assignment + "'");
  const std::string key = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
  config::findKey(key).set(c, value);
}

std::string toToml(const Config& c) {
  // One [section] each, in the order sections first appear in the registry.
  std::vector<std::string> sections;
  for (const config::Key& k : config::keys())
    if (std::find(sections.begin(), sections.end(), k.section()) == sections.end()) sections.push_back(k.section());
  std::ostringstream os;
  for (const std::string& sec : sections) {
    os << (&sec == &sections.front() ? "" : "\n") << "[" << sec << "]\n";
    for (const config::Key& k : config::keys()) {
      if (k.section() != sec) continue;
      os << k.name.substr(sec.size() + 1) << " = " << k.get(c);
      if (!k.unit.empty()) os << "  # " << k.unit;
      os << "\n";
    }
    if (sec == "flow") {
      try {
        char buf[64];
        const auto res = std::to_chars(buf, buf + sizeof buf, bodyForce(c));
        os << "# resolved: body force g = " << std::string(buf, res.ptr)
           << " a0/t0^2 (from the one driving stated; solvent/FlowDriving.h)\n";
      } catch (const ConfigError&) {
        // two drivings at once: validation says so; the keys above are still the input
      }
    }
  }
  return os.str();
}

std::vector<KeyChange> changedKeys(const Config& a, const Config& b) {
  std::vector<KeyChange> out;
  for (const config::Key& k : config::keys()) {
    const std::string va = k.get(a), vb = k.get(b);
    if (va != vb) out.push_back({k.name, va, vb});
  }
  return out;
}

}  // namespace clogsim
