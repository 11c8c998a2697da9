#include "study/StudyFile.h"

#include <toml++/toml.h>

#include <filesystem>
#include <utility>

#include "core/Errors.h"
#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"

namespace clogsim::study {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> stringArray(const toml::node_view<const toml::node>& v, const std::string& where) {
  std::vector<std::string> out;
  if (!v) return out;
  const toml::array* a = v.as_array();
  if (!a) throw ConfigError(where + " must be an array of strings");
  for (const toml::node& n : *a) {
    const auto s = n.value<std::string>();
    if (!s) throw ConfigError(where + " must be an array of strings");
    out.push_back(*s);
  }
  return out;
}

}  // namespace

Study readStudy(const std::string& path) {
  if (!fs::is_regular_file(path)) throw ConfigError("study file '" + path + "' does not exist");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw ConfigError("study file '" + path + "' line " + std::to_string(e.source().begin.line) + ": " +
                      std::string(e.description()));
  }
  Study s;
  const toml::node_view<const toml::node> study = std::as_const(root)["study"];
  if (!study.as_table()) throw ConfigError("study file '" + path + "' has no [study] table");
  s.name = study["name"].value_or(fs::path(path).stem().string());
  const fs::path dir = fs::path(path).parent_path();
  for (const std::string& c : stringArray(study["config"], path + ": study.config"))
    s.configs.push_back((dir / c).lexically_normal().string());
  s.sets = stringArray(study["set"], path + ": study.set");
  const toml::array* runs = root["run"].as_array();
  if (!runs || runs->empty()) throw ConfigError("study file '" + path + "' has no [[run]] entries");
  for (std::size_t i = 0; i < runs->size(); ++i) {
    const toml::table* t = (*runs)[i].as_table();
    const std::string where = path + ": run " + std::to_string(i + 1);
    if (!t) throw ConfigError(where + " must be a table ([[run]])");
    StudyRun r;
    r.name = (*t)["name"].value_or(std::string());
    if (r.name.empty() || r.name.find('/') != std::string::npos || r.name[0] == '.')
      throw ConfigError(where + " needs a name that can be a folder (no '/', not starting with '.')");
    for (const StudyRun& other : s.runs)
      if (other.name == r.name) throw ConfigError(where + ": the name '" + r.name + "' is used twice");
    r.sets = stringArray(toml::node_view<const toml::node>(t->get("set")), where + ": set");
    s.runs.push_back(std::move(r));
  }
  // Every run's config must be valid before the first one starts.
  for (const StudyRun& r : s.runs) {
    Config c;
    try {
      for (const std::string& f : s.configs) loadConfigFile(c, f);
      for (const std::string& x : s.sets) applySetting(c, x);
      for (const std::string& x : r.sets) applySetting(c, x);
      validate(c);
    } catch (const ConfigError& e) {
      throw ConfigError("study file '" + path + "', run '" + r.name + "': " + e.what());
    }
  }
  return s;
}

}  // namespace clogsim::study
