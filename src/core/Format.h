#pragma once
// Numbers as text, the three ways clogsim writes them: through a printf
// format ("%.3f"), to a number of significant digits, and as a CSV row.
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <string>

namespace clogsim {

/// `v` through a printf format taking one double, e.g. "%.3g".
inline std::string printfNumber(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

/// `v` with `digits` significant digits (std::ostream's default notation).
inline std::string significant(double v, int digits = 4) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

/// One CSV row of numbers with 10 significant digits, newline included.
inline std::string csvRow(std::initializer_list<double> values) {
  std::ostringstream os;
  os.precision(10);
  bool first = true;
  for (double v : values) {
    os << (first ? "" : ",") << v;
    first = false;
  }
  os << "\n";
  return os.str();
}

}  // namespace clogsim
