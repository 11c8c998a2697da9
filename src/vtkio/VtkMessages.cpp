#include "vtkio/VtkMessages.h"

#include <vtkLogger.h>
#include <vtkObject.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <cstring>
#include <vector>


namespace clogsim::vtkmessages {
namespace {

bool g_quiet = false;
std::vector<std::string> g_errors;  // the first kMaxKept, one line each
constexpr std::size_t kMaxKept = 64;

// "ERROR: In /path/vtkX.cxx, line 12\nvtkX (0x5555): Cannot open file\n\n" -> "vtkX: Cannot open file":
// the first line of the message itself (what follows is often a dump of a vtkInformation).
std::string oneLine(const char* text) {
  std::string t = text ? text : "";
  if (t.rfind("ERROR: In ", 0) == 0 || t.find("Warning: In ") != std::string::npos) {
    const auto eol = t.find('\n');
    t = eol == std::string::npos ? "" : t.substr(eol + 1);
  }
  t = t.substr(0, t.find('\n'));
  const auto open = t.find(" (0x");
  const auto close = open == std::string::npos ? open : t.find("): ", open);
  if (close != std::string::npos) t = t.substr(0, open) + ": " + t.substr(close + 3);
  for (char& c : t)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!t.empty() && (t.back() == ' ' || t.back() == '.')) t.pop_back();
  const auto begin = t.find_first_not_of(' ');
  t = begin == std::string::npos ? "" : t.substr(begin);
  if (t.size() > 240) t = t.substr(0, 237) + "...";
  return t;
}

// Keeps VTK's errors, prints nothing.
class KeepingWindow : public vtkOutputWindow {
 public:
  static KeepingWindow* New();
  vtkTypeMacro(KeepingWindow, vtkOutputWindow)
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override {
    if (text && g_errors.size() < kMaxKept && !std::strstr(text, "returned failure for request"))
      g_errors.push_back(oneLine(text));
  }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
};
vtkStandardNewMacro(KeepingWindow);

}  // namespace

void quiet() {
  if (g_quiet) return;
  if (verboseRequested()) return;
  static vtkSmartPointer<KeepingWindow> window = vtkSmartPointer<KeepingWindow>::New();
  vtkOutputWindow::SetInstance(window);
  vtkObject::GlobalWarningDisplayOn();  // the messages must reach the window to be kept
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  g_quiet = true;
}

bool isQuiet() { return g_quiet; }

int stderrVerbosity() { return g_quiet ? vtkLogger::VERBOSITY_OFF : vtkLogger::VERBOSITY_INFO; }

ErrorWatch::ErrorWatch() : from_(g_errors.size()) {}

std::string ErrorWatch::first() const { return from_ < g_errors.size() ? g_errors[from_] : ""; }

}  // namespace clogsim::vtkmessages
