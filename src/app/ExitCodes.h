#pragma once
// The exit code of every clogsim command (Command.h says what each means).
namespace clogsim::exit_code {

inline constexpr int kOk = 0;
inline constexpr int kFailure = 1;     ///< a failure while running
inline constexpr int kBadInput = 2;    ///< ConfigError, a command-line error
inline constexpr int kFileError = 3;   ///< IoError
inline constexpr int kNothing = 4;     ///< nothing to report
inline int signalled(int signal) { return 128 + signal; }

}  // namespace clogsim::exit_code
