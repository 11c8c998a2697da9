#include "core/CsvAppender.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "core/Files.h"

namespace clogsim {

CsvAppender::CsvAppender(const std::string& path, const std::string& header) : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw IoError("cannot write '" + path + "': " + std::strerror(errno));
  write(header);
}

CsvAppender::CsvAppender(const std::string& path, const std::function<bool(std::uint64_t)>& keep) : path_(path) {
  std::FILE* in = std::fopen(path.c_str(), "rb");
  if (!in) throw IoError("restart: cannot read '" + path + "': " + std::strerror(errno));
  std::string kept, line;
  bool header = true;  // comment and column lines come before the first row
  for (int ch; (ch = std::fgetc(in)) != EOF;) {
    line += static_cast<char>(ch);
    if (ch != '\n') continue;
    const bool data = line[0] >= '0' && line[0] <= '9';
    if (!data && header) {
      kept += line;
    } else if (data) {
      header = false;
      char* end = nullptr;
      const unsigned long long step = std::strtoull(line.c_str(), &end, 10);
      if (end && *end == ',' && keep(step)) {
        kept += line;
      } else {
        ++dropped_;
      }
    } else {
      ++dropped_;  // a foreign line among the rows
    }
    line.clear();
  }
  if (!line.empty()) ++dropped_;  // cut short by a kill
  std::fclose(in);
  writeFileAtomic(path, kept);
  f_ = std::fopen(path.c_str(), "ab");
  if (!f_) throw IoError("cannot write '" + path + "': " + std::strerror(errno));
}

CsvAppender::~CsvAppender() {
  if (f_) std::fclose(f_);
}

void CsvAppender::write(const std::string& text) {
  if (std::fputs(text.c_str(), f_) < 0 || std::fflush(f_) != 0)
    throw IoError("cannot write '" + path_ + "': " + std::strerror(errno));
}

}  // namespace clogsim
