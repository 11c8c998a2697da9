#pragma once
// The velocity profile across the channel: v_y(x), v_x(x) and the density in
// strips (output.profile_bins, default one per cell column), sampled every
// output.sample_interval steps after run.warmup. At the end of the run it
// writes profile.csv with the least-squares parabola and the analytic clean
// channel, and the summary gets the fitted viscosity and wall slip with their
// errors from 8 time blocks (sim/Observables.h) - for a clean channel only:
// with colloids the profile is not a parabola.
#include <string>

#include "sim/Observables.h"
#include "sim/OutputHook.h"

namespace clogsim {

/// What the fit of a finished run found.
struct ProfileResult {
  std::int64_t samples = 0;
  ParabolaFit fit;
  double viscosityError = 0.0;  ///< standard error from time blocks, a0^2/t0
  double slipError = 0.0;       ///< standard error of the mean wall slip
  bool steady = false;          ///< warm-up of at least 3 slowest-mode lifetimes: the fit means something
  double analyticViscosity = 0.0;  ///< kinematic, a0^2/t0
};

class ProfileHook : public OutputHook {
 public:
  explicit ProfileHook(const Config& config);
  std::string name() const override { return "profile"; }
  void begin(const State& s, const std::string& dir, bool restarted) override;
  void afterStep(const State& s) override;
  void finish(const State& s) override;
  void save(NamedArrays& out) const override { profile_.save(out, "profile."); }
  void restore(const NamedArrays& in) override;
  void summarize(std::ostream& out) const override;

  const ProfileResult& result() const { return result_; }

 private:
  /// The fit is a viscosity measurement: walls, a driving and no colloids.
  bool measuresViscosity() const;
  Config config_;
  double g_;
  int bins_;
  VelocityProfile profile_;
  std::string dir_;
  ProfileResult result_;
};

}  // namespace clogsim
