#pragma once
// The whole input of a run, as plain structs with defaults in one place.
// Read from a TOML file and `--set section.key=value` overrides, validated
// once (validate()) before anything is written. Every key, its unit and its
// meaning are listed by `clogsim run --list-keys` (see Config.cpp).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "colloids/ColloidParams.h"
#include "colloids/DoubleYukawa.h"
#include "core/Box.h"
#include "core/Errors.h"
#include "solvent/FlowDriving.h"
#include "solvent/SolventParams.h"

namespace clogsim {

enum class ProgressMode { Auto, Always, Never };

struct RunParams {
  std::int64_t steps = 2000;   ///< SRD collision steps to run
  std::uint64_t seed = 1;      ///< key of all random numbers
  int threads = 0;             ///< OpenMP threads; 0 = OMP_NUM_THREADS or all cores
  std::int64_t warmup = 0;     ///< steps before profile averaging starts
  ProgressMode progress = ProgressMode::Auto;  ///< auto: only when stderr is a terminal
  bool stopWhenSettled = false;  ///< stop before run.steps once settled (sim/SettleDetector.h)
  std::int64_t settleWindow = 20000;  ///< steps of the window a settled run must hold
  double settleTolerance = 0.02;      ///< largest change of the window mean of k/k0 that counts as steady
};

/// The view of the frames rendered during a run (output.frame_view).
enum class FrameView { Flow, Microscope };

struct OutputParams {
  std::int64_t interval = 100;       ///< steps between time-series rows
  std::int64_t sampleInterval = 10;  ///< steps between profile samples
  int profileBins = 0;               ///< bins across the channel; 0 = one per cell column
  // ---- VTK fields and HDF5 checkpoints (issue 6) ----
  std::int64_t vtkInterval = 1000;         ///< steps between averaged-field .vti files; 0 = off
  std::int64_t fieldSampleInterval = 50;   ///< steps between samples of the averaged VTK fields
  std::int64_t checkpointInterval = 10000; ///< steps between HDF5 checkpoints; 0 = only at the end / on a signal
  double secondsPerTime = 0.0;             ///< s per t0, for the physical time in VTK files; 0 = not calibrated
  // ---- frames rendered during the run (issue 5; written by render/FrameWriter) ----
  std::int64_t frameInterval = 0;          ///< steps between frames_<view>/frame_<step>.png; 0 = off
  FrameView frameView = FrameView::Microscope;  ///< which view the in-run frames show
};

/// Where k0, the clean-channel mean velocity at the same gradient, comes from.
enum class K0Source {
  Analytic,   ///< the clean slit with the analytic viscosity, g W^2 / (12 nu)
  Reference,  ///< a clean reference run of flow.k0_steps before the run (see Simulation.h)
  Given,      ///< flow.k0_value, e.g. measured once per gradient by the study driver
};

enum class InitialFlow { Rest, Poiseuille };

/// The driving of the flow (solvent/FlowDriving.h) and the reference of k/k0.
struct FlowParams {
  double statedBodyForce = 0.0;   ///< solvent.body_force as stated (0 = not stated)
  double meanVelocity = 0.0;      ///< a0/t0; 0 = not stated
  double peclet = 0.0;            ///< v R / D; 0 = not stated
  double colloidDiffusion = 0.0;  ///< D of one colloid in the capillary, a0^2/t0 (clogsim calibrate)
  InitialFlow initialFlow = InitialFlow::Rest;
  K0Source k0 = K0Source::Analytic;
  double k0Value = 0.0;           ///< a0/t0, for K0Source::Given
  std::int64_t k0Steps = 0;       ///< steps of the reference run; 0 = 6 slowest-mode lifetimes
  bool derivedActive = false;     ///< solvent.bodyForce currently derived from v or Pe (internal)
};

struct Config {
  Box box;
  SolventParams solvent;
  RunParams run;
  OutputParams output;
  ColloidParams colloids;
  FlowParams flow;

  /// Parses a TOML file and applies it on top of the current values.
  void loadFile(const std::string& path);
  /// Parses TOML text (e.g. the config stored in a checkpoint); `origin` names it in errors.
  void loadText(const std::string& text, const std::string& origin);
  /// Applies one `section.key=value` override.
  void set(const std::string& assignment);
  /// Sets solvent.bodyForce from the stated driving (flow.mean_velocity or
  /// flow.peclet); called after every load and set.
  void applyDriving();
  /// Every driving number (g, v, Pe, Re, Ma); throws ConfigError on two drivings.
  DrivingReport driving() const;
  /// Checks every value and their combinations; throws ConfigError.
  void validate() const;
  /// The resolved configuration as TOML (written into every run folder).
  std::string toToml() const;

  std::size_t solventParticleCount() const;
  /// Number of colloids: colloids.count, else area_fraction * area / (pi sigma^2 / 4), rounded.
  std::size_t colloidCount() const;
  /// Colloid mass M, m: colloids.mass, else the displaced fluid rho pi sigma^2 / 4.
  double colloidMass() const;
  /// The colloid-colloid potential of colloids.* (throws ConfigError if the shape has no minimum).
  DoubleYukawa makePairPotential() const;

  /// One line per key: "section.key  [unit]  meaning".
  static std::vector<std::string> describeKeys();
};

}  // namespace clogsim
