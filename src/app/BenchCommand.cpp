// clogsim bench srd | colloids: the speed and memory figures (Bench.h).
#include <CLI/CLI.hpp>

#include "app/Bench.h"
#include "app/MemoryBandwidth.h"
#include "app/CliConfig.h"
#include "app/Command.h"
#include "core/CliChecks.h"

namespace clogsim {
namespace {

class BenchCommand : public Command {
 public:
  explicit BenchCommand(CLI::App& bench) {
    srd_ = bench.add_subcommand("srd", "SRD solvent: particle-steps/s and bytes per particle");
    addConfigOptions(srd_, opts_);
    srd_->add_option("-n,--steps", params_.steps, "timed steps")->check(cli::positive());
    srd_->add_option("--warmup", params_.warmup, "untimed steps before timing")->check(cli::nonNegative());
    colloids_ = bench.add_subcommand("colloids", "SRD-MD with colloids (4 % area fraction unless set): MD steps/s");
    addConfigOptions(colloids_, opts_);
    colloids_->add_option("-n,--steps", params_.steps, "timed collision steps")->check(cli::positive());
    colloids_->add_option("--warmup", params_.warmup, "untimed collision steps before timing")
        ->check(cli::nonNegative());
    memory_ = bench.add_subcommand("memory", "memory bandwidth: STREAM-like triad at 1 and 2 threads");
    memory_->add_option("--mb", memoryMb_, "size of each of the three arrays, MB (far above the caches)")
        ->check(cli::positive());
    memory_->add_option("--repeat", memoryRepeats_, "timed passes; the best is kept")->check(cli::positive());
  }
  bool chosen() const override { return srd_->parsed() || colloids_->parsed() || memory_->parsed(); }
  int run() override {
    if (*memory_) return benchMemory(static_cast<std::size_t>(memoryMb_) << 20, memoryRepeats_);
    if (*srd_) return benchSrd(resolveConfig(opts_), params_);
    return benchColloids(resolveConfig(opts_), params_);
  }

 private:
  CLI::App *srd_, *colloids_, *memory_;
  int memoryMb_ = 256, memoryRepeats_ = 10;
  CommonOptions opts_;
  BenchOptions params_;
};

}  // namespace

std::unique_ptr<Command> makeBenchCommand(CLI::App&, CLI::App& bench) { return std::make_unique<BenchCommand>(bench); }

}  // namespace clogsim
