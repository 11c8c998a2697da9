#include "core/CsvAppender.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/Files.h"

namespace clogsim {

CsvAppender::CsvAppender(const std::string& path, const std::string& header) : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw IoError(writeError(path, errno));
  write(header);
}

namespace {

// The column line "step,wall,coverage..." announces rows of a width the first row sets.
constexpr std::size_t kOpenEnded = static_cast<std::size_t>(-1);

std::size_t rowWidth(const std::string& line) {
  return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

// A data row of `columns` comma-separated numbers (nan and inf count; any
// width when kOpenEnded), the first an integer step.
bool isRow(const std::string& line, std::size_t columns, std::uint64_t& step) {
  if (line.empty() || line[0] < '0' || line[0] > '9' || line.back() != '\n') return false;
  char* end = nullptr;
  step = std::strtoull(line.c_str(), &end, 10);
  std::size_t fields = 1;
  const char* p = end;
  while (*p == ',') {
    ++fields;
    const char* start = ++p;
    std::strtod(start, const_cast<char**>(&p));
    if (p == start) return false;
  }
  return *p == '\n' && (columns == kOpenEnded || fields == columns);
}

}  // namespace

CsvAppender::CsvAppender(const std::string& path, const std::function<bool(std::uint64_t)>& keep) : path_(path) {
  std::FILE* in = std::fopen(path.c_str(), "rb");
  if (!in) throw IoError("restart: cannot read '" + path + "': " + std::strerror(errno));
  std::string kept, line;
  bool header = true;         // comment and column lines come before the first row
  std::size_t columns = 0;    // of the column line, the header's last
  auto take = [&] {
    std::uint64_t step = 0;
    const bool complete = line.back() == '\n';
    if (header && columns == 0 && complete && (line[0] < '0' || line[0] > '9')) {
      kept += line;  // a comment, or the column line that ends the header
      if (line[0] != '#') columns = rowWidth(line);
      if (line.size() > 4 && line.compare(line.size() - 4, 4, "...\n") == 0) columns = kOpenEnded;
    } else if (isRow(line, columns, step)) {
      header = false;
      if (columns == kOpenEnded) columns = rowWidth(line);  // "a,b,c...": as wide as the first row
      if (keep(step)) kept += line; else ++dropped_;
    } else {
      ++foreign_;  // cut short by a kill, or not a row of this series
    }
    line.clear();
  };
  for (int ch; (ch = std::fgetc(in)) != EOF;) {
    line += static_cast<char>(ch);
    if (ch == '\n') take();
  }
  if (!line.empty()) take();
  std::fclose(in);
  if (foreign_ > 0)
    std::fprintf(stderr, "clogsim: warning: '%s': dropped %d line%s that %s not a row of this series (cut short "
                 "by a kill, or foreign)\n", path.c_str(), foreign_, foreign_ == 1 ? "" : "s",
                 foreign_ == 1 ? "is" : "are");
  writeFileAtomic(path, kept);
  f_ = std::fopen(path.c_str(), "ab");
  if (!f_) throw IoError(writeError(path, errno));
}

CsvAppender::~CsvAppender() {
  if (f_) std::fclose(f_);
}

void CsvAppender::write(const std::string& text) {
  if (std::fputs(text.c_str(), f_) < 0 || std::fflush(f_) != 0)
    throw IoError(writeError(path_, errno));
}

}  // namespace clogsim
