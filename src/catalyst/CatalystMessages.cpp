#include "catalyst/CatalystMessages.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <cerrno>
#include <cstring>
#include <regex>
#include <sstream>
#include <vector>

#include "core/Errors.h"
#include "vtkio/VtkMessages.h"

namespace clogsim::catalyst {
namespace {

MessageLog* activeLog = nullptr;  // the log of the MessageScope alive, if any

// VTK's output window while a scope is alive: nothing reaches the terminal
// but plain text (a script's print()).
class CaptureWindow : public vtkOutputWindow {
 public:
  static CaptureWindow* New();
  vtkTypeMacro(CaptureWindow, vtkOutputWindow)
  void DisplayText(const char* text) override {
    if (text) std::fputs(text, stdout);
  }
  void DisplayErrorText(const char* text) override { keep(text, false); }
  void DisplayWarningText(const char* text) override { keep(text, true); }
  void DisplayGenericWarningText(const char* text) override { keep(text, true); }
  void DisplayDebugText(const char* text) override {
    if (text && activeLog) activeLog->write(text);
  }

 private:
  static void keep(const char* text, bool warning) {
    if (!text) return;
    if (!activeLog) {
      std::fputs(text, stderr);
      return;
    }
    // vtkErrorMacro and vtkWarningMacro also log through vtkLogger, whose
    // copy (onLogMessage) is kept; what comes only this way is Python's stderr.
    const std::string t(text);
    for (const char* fromMacro : {"ERROR: In ", "Warning: In ", "Generic Warning: In "})
      if (t.rfind(fromMacro, 0) == 0) return;
    activeLog->write(t);
    if (warning) activeLog->countWarning();
  }
};
vtkStandardNewMacro(CaptureWindow);

// VTK's logger (vtkLogF, used by ParaView's Catalyst classes directly).
void onLogMessage(void*, const vtkLogger::Message& m) {
  if (!activeLog) return;
  // ParaView's producer says this once per channel at a script's first call,
  // when it is handed the same time twice (on creation and on execution).
  if (m.message && std::strstr(m.message, "New time step is not after last time step")) return;
  std::string line = std::string(m.preamble ? m.preamble : "") + (m.prefix ? m.prefix : "") +
                     (m.message ? m.message : "") + "\n";
  activeLog->write(line);
  if (m.verbosity == vtkLogger::VERBOSITY_WARNING) activeLog->countWarning();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

MessageLog::~MessageLog() {
  if (file_) std::fclose(file_);
}

void MessageLog::open(const std::string& path) {
  path_ = path;
  if (path.empty()) return;
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw IoError("cannot write '" + path + "': " + std::strerror(errno));
}

void MessageLog::write(const std::string& text) {
  recent_ += text;
  if (file_) {
    std::fputs(text.c_str(), file_);
    std::fflush(file_);
  }
}

MessageScope::MessageScope(MessageLog& log) : log_(log) {
  static bool callbackAdded = false;
  if (!callbackAdded) {
    vtkLogger::AddCallback("clogsim-catalyst", &onLogMessage, nullptr, vtkLogger::VERBOSITY_WARNING);
    callbackAdded = true;
  }
  static vtkSmartPointer<CaptureWindow> window = vtkSmartPointer<CaptureWindow>::New();
  vtkOutputWindow* previous = vtkOutputWindow::GetInstance();
  previous->Register(nullptr);
  previousWindow_ = previous;
  vtkOutputWindow::SetInstance(window);
  // Catalyst's classes log straight to loguru's stderr sink; the callback above
  // keeps those lines for the log instead. What is restored is clogsim's own
  // stderr verbosity: off, unless CLOGSIM_VTK_VERBOSE=1 (vtkio/VtkMessages.h).
  previousStderr_ = vtkmessages::verboseRequested() ? vtkLogger::VERBOSITY_INFO : vtkLogger::VERBOSITY_OFF;
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  activeLog = &log_;
}

MessageScope::~MessageScope() {
  activeLog = nullptr;
  std::fflush(stdout);
  vtkLogger::SetStderrVerbosity(static_cast<vtkLogger::Verbosity>(previousStderr_));
  auto* previous = static_cast<vtkOutputWindow*>(previousWindow_);
  vtkOutputWindow::SetInstance(previous);
  previous->UnRegister(nullptr);
}

bool hasPythonError(const std::string& text) {
  return text.find("Traceback (most recent call last)") != std::string::npos ||
         text.find("SyntaxError") != std::string::npos || text.find("IndentationError") != std::string::npos;
}

std::string describeFailure(const std::string& text, const std::string& scriptPath, const std::string& shownPath) {
  std::vector<std::string> all = lines(text);
  // The last traceback is the one that ended the call (earlier ones were chained).
  std::size_t from = 0;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].rfind("Traceback (most recent call last)", 0) == 0) from = i + 1;
  static const std::regex frame(R"re(^\s*File "(.*)", line ([0-9]+))re");
  std::string line, message;
  for (std::size_t i = from; i < all.size(); ++i) {
    std::smatch m;
    if (std::regex_search(all[i], m, frame) && m[1].str() == scriptPath) line = m[2].str();
    const std::string t = trimmed(all[i]);
    // The exception is the last line that is not indented (frames and source lines are).
    if (!t.empty() && all[i][0] != ' ' && all[i][0] != '\t' && t.rfind("During handling", 0) != 0) message = t;
  }
  if (message.empty()) message = "the script failed without a Python error message";
  std::string out = "catalyst script '" + shownPath + "'";
  if (!line.empty()) out += ", line " + line;
  return out + ": " + message;
}

}  // namespace clogsim::catalyst
