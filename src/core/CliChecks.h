#pragma once
// Checks of numeric command-line options for CLI11, in place of CLI11's
// PositiveNumber, NonNegativeNumber and Range: those print their bounds with
// std::to_string, so "--threads -1" read "not in range 0.000000 to 1797693...
// (309 digits)". These say "--threads: -1 is not >= 0".
//
// Header only, and only for the two command-line layers (render/ and app/),
// which link CLI11; nothing below them includes it.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "core/Format.h"

namespace clogsim::cli {

/// A number in [lo, hi]; `loOpen`: lo itself excluded. An infinite end is
/// not shown. `name`: what --help shows after the option's type (default: the rule).
inline CLI::Validator numberIn(double lo, double hi, bool loOpen = false, std::string name = "") {
  const bool anyHi = std::isinf(hi);
  const std::string l = significant(lo, 6), h = significant(hi, 6);
  const std::string rule = anyHi ? std::string(loOpen ? "> " : ">= ") + l
                                 : std::string(loOpen ? "in (" : "in [") + l + ", " + h + "]";
  auto check = [lo, hi, loOpen, rule](std::string& text) -> std::string {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) return "'" + text + "' is not a number";
    if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
    if (v < lo || (loOpen && v == lo) || v > hi) return text + " is not " + rule;
    return std::string();
  };
  return CLI::Validator(check, name.empty() ? rule : name, "NUMBER " + rule);
}

/// > 0.
inline CLI::Validator positive() {
  return numberIn(0.0, std::numeric_limits<double>::infinity(), true, "POSITIVE");
}
/// >= 0.
inline CLI::Validator nonNegative() {
  return numberIn(0.0, std::numeric_limits<double>::infinity(), false, "NONNEGATIVE");
}

}  // namespace clogsim::cli
