#pragma once
// The two kinds of error every command reports as one "clogsim: error: ..."
// line (src/app/ExitCodes.h maps them to exit codes):
//   * ConfigError: the input is wrong (a key, a value, a combination, a
//     command-line option); the message names it and says what to change;
//   * IoError: a file or folder could not be read or written, or holds
//     something it should not; the message names the file and why.
#include <stdexcept>

namespace clogsim {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace clogsim
