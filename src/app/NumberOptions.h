#pragma once
// Numeric command-line options taken as text and checked here, so that a bad
// one is a single "clogsim: error:" line like every other input error.
#include <string>

namespace clogsim {

/// `text` as a finite number; `positive`: > 0 too. Throws ConfigError naming the option.
double numberOption(const std::string& option, const std::string& text, const std::string& unit, bool positive);
/// `text` as a whole number >= 1 (at most 1e9).
int wholeOption(const std::string& option, const std::string& text);

}  // namespace clogsim
