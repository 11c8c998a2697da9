// clogsim: the command line. The commands are listed in Commands.cpp, one
// file each; this only parses and maps errors to exit codes (ExitCodes.h).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/Command.h"
#include "app/ExitCodes.h"
#include "core/Errors.h"
#include "core/Files.h"
#include "core/StopSignal.h"
#include "parallel/MpiWorld.h"
#include "vtkio/VtkMessages.h"

namespace {

using namespace clogsim;

// libgomp reads its spin-wait budget only at start-up. Its default lets the
// two threads fall asleep between the three phases of an SRD step and costs
// about 20 % on 2 cores, so unless the user chose a wait policy we restart
// once with a longer spin (GOMP_SPINCOUNT: iterations before sleeping).
void ensureSpinWait(char** argv) {
  if (std::getenv("GOMP_SPINCOUNT") || std::getenv("OMP_WAIT_POLICY") || std::getenv("CLOGSIM_NO_REEXEC")) return;
  ::setenv("GOMP_SPINCOUNT", "10000000", 1);
  ::setenv("CLOGSIM_NO_REEXEC", "1", 1);
  ::execv("/proc/self/exe", argv);  // returns only on failure: then carry on as we are
}

// `text` on one line: line breaks (CLI11's and VTK's texts have some) become "; ".
std::string oneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  std::string out;
  for (char c : text) {
    if (c == '\r') continue;
    out += c == '\n' ? std::string("; ") : std::string(1, c);
  }
  return out;
}

// The one line of every error. Under MPI: an error of the checks before a
// run (a bad config, met by every rank alike) is printed once, by the lowest
// rank that met it; one in the run is printed by the rank that met it, which then ends
// every rank (the others would wait for it for ever).
int reportError(const std::string& what, int code) {
  if (mpi::active() && mpi::running()) {
    std::fprintf(stderr, "clogsim: error (%s): %s\n", mpi::where().c_str(), oneLine(what).c_str());
    std::fflush(stderr);
    mpi::abortAll(code);
  }
  if (mpi::reporter()) std::fprintf(stderr, "clogsim: error: %s\n", oneLine(what).c_str());
  return code;
}

// "unknown command 'rnu'; the commands are: ..." when the first argument names no command.
std::string unknownCommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == argv[1]) return "";
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return std::string("unknown command '") + argv[1] + "'; the commands are: " + names;
}

}  // namespace

int runProgram(int argc, char** argv);

int main(int argc, char** argv) {
  ensureSpinWait(argv);
  mpi::init(argc, argv);  // only under mpirun / srun
  const int code = runProgram(argc, argv);
  mpi::finalize();
  return code;
}

int runProgram(int argc, char** argv) {
  // From the start, so that a SIGTERM during set-up also ends in a checkpoint after the first step.
  StopSignal::install();
  vtkmessages::quiet();  // VTK's messages kept, not printed (CLOGSIM_VTK_VERBOSE=1 shows them)
  CLI::App app{"clogsim: SRD-MD simulation of colloidal asphaltene deposition in capillary flow"};
  app.set_version_flag("-V,--version", versionString());
  app.require_subcommand(1);
  const Commands commands = registerCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (const std::string unknown = unknownCommand(app, argc, argv); !unknown.empty())
      return reportError(unknown, exit_code::kBadInput);
    return reportError(std::string(e.what()) + " (see clogsim --help)", exit_code::kBadInput);
  }
  try {
    for (const auto& c : commands)
      if (c->chosen()) return c->run();
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "clogsim: %s\n", e.what());
    return exit_code::signalled(e.signal());
  } catch (const ConfigError& e) {
    return reportError(e.what(), exit_code::kBadInput);
  } catch (const IoError& e) {
    return reportError(e.what(), exit_code::kFileError);
  } catch (const std::exception& e) {
    return reportError(e.what(), exit_code::kFailure);
  }
  return exit_code::kOk;
}
