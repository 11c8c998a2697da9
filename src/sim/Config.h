#pragma once
// The whole input of a run as plain parameter structs, with the defaults in
// one place. Nothing here parses or validates: src/io/ConfigFile.h reads a
// TOML file and `--set section.key=value` into it, src/io/ConfigValidation.h
// checks it once, and src/io/ConfigKeys.h lists every key with its unit,
// range and meaning (`clogsim keys`). The physics is handed the narrow
// structs it needs (Box, SolventParams, ColloidParams), never a Config.
#include <cstdint>

#include "colloids/ColloidParams.h"
#include "core/Box.h"
#include "solvent/FlowDriving.h"
#include "solvent/SolventParams.h"

namespace clogsim {

enum class ProgressMode { Auto, Always, Never };

struct RunParams {
  std::int64_t steps = 2000;   ///< SRD collision steps to run
  std::uint64_t seed = 1;      ///< key of all random numbers
  int threads = 0;             ///< OpenMP threads; 0 = OMP_NUM_THREADS or all cores
  /// An MPI run's layout, ranks along y x ranks along z (run.decomposition);
  /// 0 x 0 = auto (parallel/SlabDecomposition.h, chooseLayout).
  int ranksY = 0, ranksZ = 0;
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
  std::int64_t vtkInterval = 1000;         ///< steps between averaged-field .vti files; 0 = off
  std::int64_t fieldSampleInterval = 50;   ///< steps between samples of the averaged VTK fields
  std::int64_t checkpointInterval = 10000; ///< steps between HDF5 checkpoints; 0 = only at the end / on a signal
  double secondsPerTime = 0.0;             ///< s per t0, for the physical time in VTK files; 0 = not calibrated
  std::int64_t frameInterval = 0;          ///< steps between frames_<view>/frame_<step>.png; 0 = off
  FrameView frameView = FrameView::Microscope;  ///< which view the in-run frames show
  std::int64_t catalystInterval = 100;     ///< steps between calls of the clogsim run --catalyst scripts
};

/// Where k0, the clean-channel mean velocity at the same gradient, comes from.
enum class K0Source {
  Analytic,   ///< the clean slit with the analytic viscosity, g W^2 / (12 nu)
  Reference,  ///< a clean reference run of flow.k0_steps before the run (sim/CleanReference.h)
  Given,      ///< flow.k0_value, e.g. measured once per gradient by the study driver
};

enum class InitialFlow { Rest, Poiseuille };

/// The driving of the flow as stated (exactly one of the first three, or
/// none; solvent/FlowDriving.h derives the body force) and the reference of k/k0.
struct FlowParams {
  double bodyForce = 0.0;         ///< g as stated (solvent.body_force), a0/t0^2; 0 = not stated
  double meanVelocity = 0.0;      ///< a0/t0; 0 = not stated
  double peclet = 0.0;            ///< v R / D; 0 = not stated
  double colloidDiffusion = 0.0;  ///< D of one colloid in the capillary, a0^2/t0 (clogsim calibrate)
  InitialFlow initialFlow = InitialFlow::Rest;
  K0Source k0 = K0Source::Analytic;
  double k0Value = 0.0;           ///< a0/t0, for K0Source::Given
  std::int64_t k0Steps = 0;       ///< steps of the reference run; 0 = 6 slowest-mode lifetimes
};

struct Config {
  Box box;
  SolventParams solvent;
  RunParams run;
  OutputParams output;
  ColloidParams colloids;
  FlowParams flow;
};

/// Every driving number (g, v, Pe, Re, Ma) of the stated driving; throws
/// ConfigError when more than one driving is stated.
DrivingReport driving(const Config& c);
/// The body force g the solvent feels, a0/t0^2, from the one driving stated.
double bodyForce(const Config& c);
/// N_f = M Lx Ly, rounded.
std::size_t solventParticleCount(const Config& c);
/// The number of discs (0 when colloids are off).
std::size_t colloidCount(const Config& c);

}  // namespace clogsim
