// clogsim measure vacf | potential | k0: measurements that print a table.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/Bench.h"
#include "app/CliConfig.h"
#include "app/Command.h"
#include "core/CliChecks.h"
#include "io/ConfigValidation.h"
#include "sim/CleanReference.h"

namespace clogsim {
namespace {

int measureK0(Config c) {
  if (c.flow.k0 == K0Source::Analytic) c.flow.k0 = K0Source::Reference;
  validate(c);
  const CleanFlow k = cleanChannelFlow(c, ::isatty(STDERR_FILENO));
  std::printf("k0 = %.6g +- %.2g a0/t0 (%s, %lld steps; analytic slit %.6g)\n", k.k0, k.error, k.source,
              static_cast<long long>(k.steps), driving(c).meanVelocity);
  std::printf("use: --set flow.k0=given --set flow.k0_value=%.8g\n", k.k0);
  return 0;
}

class MeasureCommand : public Command {
 public:
  explicit MeasureCommand(CLI::App& measure) {
    vacf_ = measure.add_subcommand("vacf",
                                   "velocity autocorrelation and diffusion coefficient of colloids (one disc unless set)");
    addConfigOptions(vacf_, vacfOpts_);
    vacf_->add_option("--warmup", warmup_, "collision steps before sampling")->check(cli::nonNegative());
    vacf_->add_option("-n,--steps", steps_, "sampled collision steps")->check(cli::positive());
    vacf_->add_option("--lags", lags_, "lags of the VACF, in collision steps")->check(cli::positive());
    potential_ = measure.add_subcommand("potential",
                                        "the colloid pair potential for eps_cc = 2, 5, 10, 20, 50 kT as CSV");
    addConfigOptions(potential_, potentialOpts_);
    k0_ = measure.add_subcommand("k0", "the clean-channel mean velocity k0 of a config (flow.k0 = reference)");
    addConfigOptions(k0_, k0Opts_);
  }
  bool chosen() const override { return vacf_->parsed() || potential_->parsed() || k0_->parsed(); }
  int run() override {
    if (*vacf_) return measureVacf(resolveConfig(vacfOpts_), warmup_, steps_, lags_);
    if (*potential_) return measurePotential(resolveConfig(potentialOpts_));
    k0Opts_.sets.push_back("flow.k0=reference");  // measured, whatever the preset's flow.k0 says
    return measureK0(resolveConfig(k0Opts_));
  }

 private:
  CLI::App *vacf_, *potential_, *k0_;
  CommonOptions vacfOpts_, potentialOpts_, k0Opts_;
  std::int64_t warmup_ = 2000, steps_ = 20000, lags_ = 300;
};

}  // namespace

std::unique_ptr<Command> makeMeasureCommand(CLI::App& measure) { return std::make_unique<MeasureCommand>(measure); }

}  // namespace clogsim
