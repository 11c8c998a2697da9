// `clogsim report` (render/ReportCommands.h: a study folder or run folders as
// one page for a browser) as a Command.
#include "ReportCommands.h"
#include "app/Command.h"

namespace clogsim {
namespace {

class ReportCommand : public Command {
 public:
  explicit ReportCommand(CLI::App& app) : report_(app) {}
  bool chosen() const override { return report_.chosen(); }
  int run() override { return report_.run(); }

 private:
  render::ReportCommands report_;
};

}  // namespace

std::unique_ptr<Command> makeReportCommand(CLI::App& app) { return std::make_unique<ReportCommand>(app); }

}  // namespace clogsim
