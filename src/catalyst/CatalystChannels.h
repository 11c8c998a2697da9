#pragma once
// The Catalyst channels of a run: the VTK data objects that Catalyst scripts
// receive, built from the live state. Each carries the arrays of the matching
// VTK series of the run folder (same names, components and units), so a
// pipeline built in ParaView on the saved series runs unchanged in situ:
//
//   fields    vtkImageData of Lx x Ly cells (bounds = the box), cell data
//             velocity (3 components, z = 0), speed, density, temperature,
//             vorticity: the solvent fields of FieldAverager averaged over the
//             samples (every output.field_sample_interval steps) since the
//             previous Catalyst step, as the .vti series averages over
//             output.vtk_interval; field data Samples as well. With equal
//             intervals the two are the same numbers (the .vti as float32).
//   colloids  vtkUnstructuredGrid, one VTK_VERTEX per disc at its centre
//             (z = 0), point data radius, velocity, force, state, cluster_id,
//             attach_time, id: the arrays of the .vtu series.
//   deposits  vtkImageData of Lx x Ly cells, cell data occupancy and
//             colloid_occupancy (DepositMap): the deposit-map series.
// Every channel's field data: TimeValue (t0), Step, PhysicalTime (s, NaN
// until output.seconds_per_time is set) and the strings Program, Config, Units.
// colloids and deposits exist only in runs with colloids.
//
// Zero copy: where the state's structure of arrays already is the array VTK
// wants, the view points into it (the discs' velocity and force as three
// columns with a shared zero z column, radius, id as unsigned 32-bit), and
// the module wraps it as vtkSOADataArrayTemplate / vtkAOSDataArrayTemplate
// without copying. The averaged fields (velocity interleaved, as VTK's
// rendering wants it), the deposit map and the per-disc analysis (state,
// cluster_id, attach_time) are computed per call into buffers owned here and
// wrapped the same way; only the disc centres are copied, in the module
// (CatalystGrids.cpp says why). The memory is valid for one Catalyst call; the buffers
// of the previous call live on until the next one is built, for pipelines
// still holding it.
//
// Ranks: Catalyst runs on every rank with that rank's piece; the image
// channels state the whole extent and their own one (today, with one rank,
// the whole box; a domain decomposition along y would hand each rank its rows
// and its discs).
//
// No VTK here: the views are plain data (CatalystBackend.h).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "catalyst/CatalystBackend.h"
#include "deposits/DepositAnalysis.h"
#include "deposits/DepositMap.h"
#include "sim/FieldAverager.h"
#include "sim/State.h"

namespace clogsim::catalyst {

inline constexpr const char* kFields = "fields";
inline constexpr const char* kColloids = "colloids";
inline constexpr const char* kDeposits = "deposits";

class Channels : public ChannelSource {
 public:
  explicit Channels(const Config& config);
  ~Channels();
  Channels(const Channels&) = delete;
  Channels& operator=(const Channels&) = delete;

  /// The channels this run has: fields, and with colloids colloids and deposits.
  const std::vector<std::string>& names() const { return names_; }
  bool has(const std::string& name) const;

  /// After every step: takes the field sample of a sampling step.
  void afterStep(const State& s);
  /// Starts a Catalyst call at s.step; channels are computed on first request.
  void beginCall(const State& s);
  /// The channel's data for this call (computed once per call). Throws
  /// std::invalid_argument for a name that is not a channel of this run.
  const ChannelView& channel(const std::string& name) override;
  /// Ends the call: the next field average starts from here.
  void endCall();

  /// Wall time of the field samples and of computing channels so far, s.
  double sampleSeconds() const { return sampleSeconds_; }
  double buildSeconds() const { return buildSeconds_; }

  /// Partial sums of the field average, for checkpoints (prefix "catalyst.").
  void save(NamedArrays& out) const;
  /// Restores save(); a checkpoint written without Catalyst has none: the
  /// average then starts at the restart.
  void restore(const NamedArrays& in);

 private:
  struct Buffers;  // per-call data the views point into
  void buildFields(const State& s, Buffers& b, ChannelView& v);
  void buildColloids(const State& s, Buffers& b, ChannelView& v);
  void buildDeposits(const State& s, Buffers& b, ChannelView& v);
  void addFieldData(ChannelView& v, const State& s, const char* units) const;
  void image(ChannelView& v) const;
  const DepositSummary& deposits(const State& s, Buffers& b);

  int lx_, ly_;
  std::int64_t sampleInterval_;
  double secondsPerTime_, dtMd_;
  std::string configToml_;
  std::vector<std::string> names_;
  FieldAverager averager_;
  std::unique_ptr<DepositAnalysis> analysis_;
  std::unique_ptr<DepositMap> map_;
  std::vector<double> zeros_;  ///< the z column of 3-component arrays over 2-D data
  const State* state_ = nullptr;  ///< the state of the current call
  std::unique_ptr<Buffers> current_, previous_;
  double sampleSeconds_ = 0.0, buildSeconds_ = 0.0;
};

}  // namespace clogsim::catalyst
