#pragma once
// One subcommand of clogsim: it registers its options with CLI11 when it is
// made, and runs when the parsed command line chose it. main() only lists the
// commands (Commands.cpp); each lives in its own file of src/app/.
//
// Exit codes, the same for every command (ExitCodes.h): 0 success, 2 bad
// input (a key, a value, an option, a missing or malformed input file), 3 a
// file that cannot be read or written, or is damaged, 1 a failure while
// running (a numerical blow-up), 4 nothing to report (compare: no run
// overlaps the log), 128 + N stopped by signal N (the run continues with
// --restart).
#include <memory>
#include <vector>

namespace CLI {
class App;
}

namespace clogsim {

class Command {
 public:
  virtual ~Command() = default;
  /// Whether the parsed command line chose this command.
  virtual bool chosen() const = 0;
  /// Runs it; returns the exit code. Throws ConfigError, IoError or another
  /// std::exception, which main() reports as one line.
  virtual int run() = 0;
};

using Commands = std::vector<std::unique_ptr<Command>>;

/// Registers every command with `app` (Commands.cpp).
Commands registerCommands(CLI::App& app);

// One factory per command file.
std::unique_ptr<Command> makeRunCommand(CLI::App& app);
std::unique_ptr<Command> makeKeysCommand(CLI::App& app);
std::unique_ptr<Command> makeInspectCommand(CLI::App& app);
std::unique_ptr<Command> makeBenchCommand(CLI::App& app, CLI::App& bench);
std::unique_ptr<Command> makeMeasureCommand(CLI::App& measure);
std::unique_ptr<Command> makeUnitsCommand(CLI::App& app);
std::unique_ptr<Command> makeCompareCommand(CLI::App& app);
std::unique_ptr<Command> makeCalibrateCommand(CLI::App& app);
std::unique_ptr<Command> makeStudyCommand(CLI::App& app);
std::unique_ptr<Command> makeDarcyCommand(CLI::App& app);
#ifdef CLOGSIM_HAVE_RENDER
std::unique_ptr<Command> makeRenderCommands(CLI::App& app, CLI::App& bench);
std::unique_ptr<Command> makeReportCommand(CLI::App& app);
#endif

}  // namespace clogsim
