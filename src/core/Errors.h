#pragma once
// The two kinds of error every command reports as one "clogsim: error: ..."
// line (src/app/ExitCodes.h maps them to exit codes):
//   * ConfigError: the input is wrong (a key, a value, a combination, a
//     command-line option); the message names it and says what to change;
//   * IoError: a file or folder could not be read or written, or holds
//     something it should not; the message names the file and why.
// Interrupted is not an error: SIGINT or SIGTERM arrived during a loop that
// cannot stop with a checkpoint (core/StopSignal.h); exit code 128 + N.
#include <stdexcept>
#include <string>

namespace clogsim {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace clogsim
