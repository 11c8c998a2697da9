#include "app/NumberOptions.h"

#include <cmath>
#include <stdexcept>

#include "core/Errors.h"

namespace clogsim {

double numberOption(const std::string& option, const std::string& text, const std::string& unit,
                    bool positive) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const std::string what = option + (unit.empty() ? "" : " (" + unit + ")");
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw ConfigError(what + " must be a number, got '" + text + "'");
  if (positive && !(v > 0.0)) throw ConfigError(what + " must be > 0, got '" + text + "'");
  return v;
}

int wholeOption(const std::string& option, const std::string& text) {
  const double v = numberOption(option, text, "", true);
  if (v != std::floor(v) || v > 1e9)
    throw ConfigError(option + " must be a whole number >= 1, got '" + text + "'");
  return static_cast<int>(v);
}

}  // namespace clogsim
