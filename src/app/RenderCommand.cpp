// The rendering commands (render/RenderCommands.h: plot, movie, render,
// compare-image, bench render) as one Command.
#include "RenderCommands.h"
#include "app/Command.h"

namespace clogsim {
namespace {

class RenderCommand : public Command {
 public:
  RenderCommand(CLI::App& app, CLI::App& bench) : commands_(app, bench) {}
  bool chosen() const override { return commands_.chosen(); }
  int run() override { return commands_.run(); }

 private:
  render::RenderCommands commands_;
};

}  // namespace

std::unique_ptr<Command> makeRenderCommands(CLI::App& app, CLI::App& bench) {
  return std::make_unique<RenderCommand>(app, bench);
}

}  // namespace clogsim
