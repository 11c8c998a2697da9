#pragma once
// Small file helpers shared by every writer: atomic whole-file writes, an
// output directory check done before a run writes anything, and the header
// every output file carries (code version and revision).
#include <string>

#include "core/Errors.h"

namespace clogsim {

/// Writes `text` to `path` through a temporary file in the same directory and
/// a rename, so readers see either the old file or the whole new one.
/// `sync`: fsync before the rename, so the new file also survives a crash of
/// the machine; without it a killed process still leaves old or new whole
/// (used for the .pvd indices, rewritten often, where an fsync costs ~0.1 s).
void writeFileAtomic(const std::string& path, const std::string& text, bool sync = true);

/// fsync of the folder holding `path` (after a rename into it); errors ignored.
void fsyncDirectory(const std::string& path);

/// "cannot write '<path>': <strerror(err)>", and on a full disk how much
/// space is left and that the run continues with --restart once there is more.
std::string writeError(const std::string& path, int err);

/// Removes the temporaries writeFileAtomic leaves when killed ("<name>.tmp.<pid>")
/// from `dir` (not its subfolders). Returns how many.
int removeStaleTemporaries(const std::string& dir);

/// Creates `dir` if needed and checks that files can be created in it.
void prepareOutputDirectory(const std::string& dir);

/// "clogsim 0.1.0, revision <git describe>".
std::string versionString();

/// Lines of "# key: value" comments identifying the program, for file headers.
std::string provenanceComment(const std::string& prefix = "# ");

}  // namespace clogsim
