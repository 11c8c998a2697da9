#pragma once
// VTK's own messages. VTK reports an error twice on stderr, through its
// output window (vtkOutputWindow) and its logger (vtkLogger, coloured), a
// dozen lines for one failed write; clogsim reports every error as one
// "clogsim: error: ..." line of its own. quiet(), called at the start of
// main, replaces the output window with one that keeps VTK's errors instead
// of printing them (warnings and text are dropped) and turns the logger's
// stderr copy off; a writer that fails can add VTK's reason to its own
// message (ErrorWatch).
//
// CLOGSIM_VTK_VERBOSE=1 in the environment leaves VTK as it is (both copies
// on stderr), for debugging.
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <string>

namespace clogsim::vtkmessages {

/// Whether CLOGSIM_VTK_VERBOSE=1 asks for VTK's own messages on stderr.
/// Inline: the Catalyst module, which links no clogsim library, asks too.
inline bool verboseRequested() {
  const char* v = std::getenv("CLOGSIM_VTK_VERBOSE");
  return v && std::strcmp(v, "1") == 0;
}

/// Takes VTK's messages off stderr unless CLOGSIM_VTK_VERBOSE=1 (idempotent).
void quiet();

/// Whether quiet() took them (false before it and with CLOGSIM_VTK_VERBOSE=1).
bool isQuiet();

/// The vtkLogger stderr verbosity clogsim runs with (a vtkLogger::Verbosity):
/// VERBOSITY_OFF when quiet, VTK's default (INFO) otherwise. What a scope
/// that silences VTK for a while restores.
int stderrVerbosity();

/// The VTK errors reported from its making on, for a caller that turns a
/// failed VTK call into one line of its own: `first()` is the first one's
/// text on one line, without VTK's "ERROR: In file, line N" and "(0x...)"
/// parts; "" when VTK said nothing (or was not quiet). An executive's
/// "Algorithm X returned failure for request" is left out: it follows X's
/// own error and gives no reason.
class ErrorWatch {
 public:
  ErrorWatch();
  std::string first() const;

 private:
  std::size_t from_;
};

}  // namespace clogsim::vtkmessages
