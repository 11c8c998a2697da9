#pragma once
// A numeric CSV table as clogsim writes them (timeseries.csv, profile.csv):
// any number of leading or interleaved comment lines starting with '#', one
// header line of column names, then rows of numbers. Read whole, because the
// files are small (a few thousand rows) and every plot needs whole columns.
#include <string>
#include <vector>

namespace clogsim {

class CsvTable {
 public:
  /// Reads `path`. Throws IoError naming the file (and line) when it is
  /// missing, has no header, or a cell is not a number / a row is short.
  static CsvTable read(const std::string& path);
  /// The same from text already in memory; `source` names it in errors.
  static CsvTable parse(const std::string& text, const std::string& source);

  const std::vector<std::string>& columnNames() const { return names_; }
  std::size_t rows() const { return rows_; }
  /// The 1-based line of the file that holds data row `row` (for error messages).
  int line(std::size_t row) const { return lines_.at(row); }
  /// The 1-based line of the header.
  int headerLine() const { return headerLine_; }
  bool has(const std::string& name) const;
  /// A whole column. Throws IoError "'<file>' has no column '<name>' (columns: a, b, ...)".
  const std::vector<double>& column(const std::string& name) const;
  /// The '#' lines without the leading "# ", in order (units, provenance).
  const std::vector<std::string>& comments() const { return comments_; }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::vector<std::string> comments_;
  std::vector<int> lines_;
  int headerLine_ = 0;
  std::size_t rows_ = 0;
};

}  // namespace clogsim
