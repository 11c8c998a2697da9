#pragma once
// A CSV series written row by row and flushed after each, so that a killed
// run keeps every row it wrote. Continuing a series after a restart keeps the
// header and the rows a predicate accepts (e.g. the rows up to the
// checkpoint's step on the output grid), drops everything else (rows written
// after the checkpoint, a line cut short by a kill, lines that are not rows),
// rewrites the file atomically and appends from there.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace clogsim {

class CsvAppender {
 public:
  /// A new series: `header` (comments and the column line) is written first.
  CsvAppender(const std::string& path, const std::string& header);
  /// Continues `path`: the header lines (before the first row) are kept;
  /// data rows (a step and as many numbers as the column line has columns)
  /// are kept if keep(step of the row) says so; every other line (a last line
  /// without its newline, a line of another shape) is dropped with a warning.
  /// `dropped` counts the rows not kept, `foreign` the other lines dropped.
  CsvAppender(const std::string& path, const std::function<bool(std::uint64_t step)>& keep);
  ~CsvAppender();
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;

  /// Appends text (whole lines) and flushes. Throws IoError.
  void write(const std::string& text);
  /// Data lines dropped when the series was continued.
  int dropped() const { return dropped_; }
  int foreign() const { return foreign_; }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  int dropped_ = 0;
  int foreign_ = 0;
};

}  // namespace clogsim
