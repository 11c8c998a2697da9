#include "core/CsvTable.h"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Files.h"

namespace clogsim {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw IoError("cannot read '" + path + "': no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& source) {
  CsvTable t;
  t.source_ = source;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string s = trim(line);
    if (s.empty()) continue;
    if (s[0] == '#') {
      t.comments_.push_back(trim(s.substr(1)));
      continue;
    }
    const std::vector<std::string> cells = splitCommas(s);
    if (t.names_.empty()) {
      for (const std::string& name : cells) {
        if (name.empty()) throw IoError("'" + source + "' line " + std::to_string(lineNo) + ": empty column name");
      }
      t.names_ = cells;
      t.headerLine_ = lineNo;
      t.columns_.assign(cells.size(), {});
      continue;
    }
    if (cells.size() != t.names_.size()) {
      throw IoError("'" + source + "' line " + std::to_string(lineNo) + ": " + std::to_string(cells.size()) +
                    " values for " + std::to_string(t.names_.size()) + " columns");
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || errno == ERANGE) {
        throw IoError("'" + source + "' line " + std::to_string(lineNo) + ": '" + cells[c] + "' in column '" +
                      t.names_[c] + "' is not a number");
      }
      t.columns_[c].push_back(v);
    }
    t.lines_.push_back(lineNo);
    ++t.rows_;
  }
  if (t.names_.empty()) throw IoError("'" + source + "' has no header line (only comments or nothing)");
  return t;
}

bool CsvTable::has(const std::string& name) const {
  for (const std::string& n : names_) {
    if (n == name) return true;
  }
  return false;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (names_[c] == name) return columns_[c];
  }
  std::string list;
  for (const std::string& n : names_) list += (list.empty() ? "" : ", ") + n;
  throw IoError("'" + source_ + "' has no column '" + name + "' (columns: " + list + ")");
}

}  // namespace clogsim
