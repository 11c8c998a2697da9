#pragma once
// What ParaView and the Python scripts say while Catalyst runs.
//
// ParaView reports a failing script only by printing a Python traceback
// (PyErr_Print, through VTK's output window) and returning 0. So during every
// Catalyst call a MessageScope routes VTK's output window and its logger
// (loguru) away from the terminal: errors and warnings are appended to the
// run's catalyst.log and kept, so that a failed call can be turned into one
// line naming the script and the line (describeFailure); plain text (a
// script's print()) still goes to stdout.
#include <cstdio>
#include <string>

namespace clogsim::catalyst {

class MessageLog {
 public:
  MessageLog() = default;
  ~MessageLog();
  MessageLog(const MessageLog&) = delete;
  MessageLog& operator=(const MessageLog&) = delete;

  /// Appends to `path` (created if needed); "" keeps messages in memory only.
  void open(const std::string& path);
  const std::string& path() const { return path_; }
  void write(const std::string& text);
  /// Errors and warnings since the last clear().
  const std::string& recent() const { return recent_; }
  void clear() { recent_.clear(); }
  int warnings() const { return warnings_; }
  void countWarning() { ++warnings_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::string recent_;
  int warnings_ = 0;
};

/// While alive, VTK's output window and logger write into `log`.
class MessageScope {
 public:
  explicit MessageScope(MessageLog& log);
  ~MessageScope();
  MessageScope(const MessageScope&) = delete;
  MessageScope& operator=(const MessageScope&) = delete;

 private:
  MessageLog& log_;
  void* previousWindow_;
  int previousStderr_;
};

/// Whether `text` holds a Python traceback or a syntax error report.
bool hasPythonError(const std::string& text);

/// One line for a failed call of the script at `scriptPath` (absolute, as
/// Python knows it) shown as `shownPath`: "catalyst script 'x.py', line 12:
/// NameError: name 'y' is not defined". The line is that of the innermost
/// frame in the script itself; without a traceback, the last error line.
std::string describeFailure(const std::string& text, const std::string& scriptPath, const std::string& shownPath);

}  // namespace clogsim::catalyst
