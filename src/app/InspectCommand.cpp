// clogsim inspect: what a checkpoint holds (step, counts, the state digest of
// io/StateDigest.h), after the same checks a restart makes.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/Command.h"
#include "io/Checkpoint.h"
#include "io/StateDigest.h"

namespace clogsim {
namespace {

class InspectCommand : public Command {
 public:
  explicit InspectCommand(CLI::App& app) {
    cmd_ = app.add_subcommand("inspect", "what a checkpoint holds: step, particle counts and the digest of the state");
    cmd_->add_option("checkpoint", arg_, "checkpoint file, or a run folder (its newest checkpoint)")->required();
  }
  bool chosen() const override { return cmd_->parsed(); }
  int run() override {
    const std::string path = Checkpoint::find(arg_);
    const CheckpointData d = Checkpoint::read(path);
    std::printf("checkpoint: %s\nwritten by: %s\nstep: %llu\nsolvent particles: %zu\ncolloids: %zu\n"
                "state digest: %s\n",
                path.c_str(), d.program.c_str(), static_cast<unsigned long long>(d.step), d.solvent.size(),
                d.colloids.size(), digestHex(stateDigest(d.step, d.solvent, d.colloids, &d.z, &d.vz)).c_str());
    return 0;
  }

 private:
  CLI::App* cmd_;
  std::string arg_;
};

}  // namespace

std::unique_ptr<Command> makeInspectCommand(CLI::App& app) { return std::make_unique<InspectCommand>(app); }

}  // namespace clogsim
