#include "catalyst/CatalystChannels.h"

#include <chrono>
#include <limits>
#include <stdexcept>

#include "core/Errors.h"
#include "core/Files.h"
#include "io/ConfigFile.h"

namespace clogsim::catalyst {
namespace {

constexpr const char* kFieldUnits =
    "length a0 (SRD cell), time t0 = a0 sqrt(m/kT); TimeValue t0, PhysicalTime s; velocity, speed a0/t0; "
    "density particles/a0^2; temperature kT; vorticity 1/t0; cell data averaged over Samples samples since "
    "the previous Catalyst step";
constexpr const char* kColloidUnits =
    "length a0 (SRD cell), time t0 = a0 sqrt(m/kT); TimeValue t0, PhysicalTime s; points: disc centres, a0; "
    "radius a0; velocity a0/t0; force kT/a0; state 0 free, 1 on a wall, 2 in a deposit connected to a wall; "
    "cluster_id: id of the cluster's first disc; attach_time t0 (-1: never stuck); id: insertion order";
constexpr const char* kDepositUnits =
    "length a0 (SRD cell), time t0 = a0 sqrt(m/kT); TimeValue t0, PhysicalTime s; occupancy: area fraction "
    "of the cell covered by deposited discs (on a wall or connected to one); colloid_occupancy: by any disc; "
    "8 x 8 sub-points per cell";


template <class T>
ArrayView::Type typeOf();
template <>
ArrayView::Type typeOf<double>() { return ArrayView::Type::Float64; }
template <>
ArrayView::Type typeOf<int>() { return ArrayView::Type::Int32; }
template <>
ArrayView::Type typeOf<std::uint32_t>() { return ArrayView::Type::UInt32; }

// A one-component view of `v`.
template <class T>
ArrayView column(const char* name, const std::vector<T>& v) {
  ArrayView a;
  a.name = name;
  a.type = typeOf<T>();
  a.columns[0] = v.data();
  a.count = v.size();
  return a;
}

// A 3-component vector over the columns x, y and a zero z (the structure of arrays).
ArrayView vector3(const char* name, const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<double>& zeros) {
  ArrayView a = column(name, x);
  a.components = 3;
  a.columns[1] = y.data();
  a.columns[2] = zeros.data();
  return a;
}

}  // namespace

struct Channels::Buffers {
  std::uint64_t step = 0;
  CellFields fields;
  bool haveDeposits = false;
  DepositSummary summary;
  DepositMapFields map;
  std::vector<double> velocity;  // of the fields, interleaved (see buildFields)
  std::vector<int> state, cluster;
  std::vector<double> attachTime;
  bool built[3] = {false, false, false};  // fields, colloids, deposits
  ChannelView views[3];
};

Channels::Channels(const Config& config)
    : lx_(config.box.lx),
      ly_(config.box.ly),
      sampleInterval_(config.output.fieldSampleInterval),
      secondsPerTime_(config.output.secondsPerTime),
      dtMd_(config.colloids.enabled() ? config.solvent.dt / config.colloids.mdSteps : 0.0),
      configToml_(toToml(config)),
      averager_(config) {
  names_.push_back(kFields);
  if (config.colloids.enabled()) {
    names_.push_back(kColloids);
    names_.push_back(kDeposits);
    analysis_ = std::make_unique<DepositAnalysis>(Channel(config.box), config.colloids);
    map_ = std::make_unique<DepositMap>(Channel(config.box));
    zeros_.assign(colloidCount(config), 0.0);
  }
  zeros_.resize(std::max(zeros_.size(), static_cast<std::size_t>(lx_) * static_cast<std::size_t>(ly_)), 0.0);
}

Channels::~Channels() = default;

bool Channels::has(const std::string& name) const {
  for (const std::string& n : names_)
    if (n == name) return true;
  return false;
}

void Channels::afterStep(const State& s) {
  if (static_cast<std::int64_t>(s.step) % sampleInterval_ != 0) return;
  const auto t0 = std::chrono::steady_clock::now();
  averager_.sample(s);
  sampleSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Channels::beginCall(const State& s) {
  state_ = &s;
  // The arrays handed out last time stay valid until this call's replace them.
  previous_ = std::move(current_);
  current_ = std::make_unique<Buffers>();
  current_->step = s.step;
}

const ChannelView& Channels::channel(const std::string& name) {
  if (!state_ || !current_) throw std::logic_error("Channels::channel outside a Catalyst call");
  const int k = name == kFields ? 0 : name == kColloids ? 1 : name == kDeposits ? 2 : -1;
  if (k < 0 || !has(name)) throw std::invalid_argument("no Catalyst channel '" + name + "' in this run");
  Buffers& b = *current_;
  if (!b.built[k]) {
    const auto t0 = std::chrono::steady_clock::now();
    ChannelView& v = b.views[k];
    if (k == 0) buildFields(*state_, b, v);
    if (k == 1) buildColloids(*state_, b, v);
    if (k == 2) buildDeposits(*state_, b, v);
    b.built[k] = true;
    buildSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return b.views[k];
}

void Channels::endCall() {
  // A fixed window: the next call's fields average the samples after this step.
  averager_.reset();
  state_ = nullptr;
}

void Channels::save(NamedArrays& out) const { averager_.save(out, "catalyst.fields."); }

void Channels::restore(const NamedArrays& in) {
  bool any = false;
  for (const auto& [key, value] : in)
    if (key.rfind("catalyst.fields.", 0) == 0) any = true;
  if (!any) return;  // checkpoint of a run without Catalyst: start the average here
  try {
    averager_.restore(in, "catalyst.fields.");
  } catch (const std::runtime_error& e) {
    throw IoError(std::string("restart: ") + e.what());
  }
}

void Channels::addFieldData(ChannelView& v, const State& s, const char* units) const {
  auto value = [&](const char* name, FieldValue::Type type) -> FieldValue& {
    v.fieldData.emplace_back();
    v.fieldData.back().name = name;
    v.fieldData.back().type = type;
    return v.fieldData.back();
  };
  value("TimeValue", FieldValue::Type::Float64).number = s.time();
  value("Step", FieldValue::Type::Int64).integer = static_cast<std::int64_t>(s.step);
  value("PhysicalTime", FieldValue::Type::Float64).number =
      secondsPerTime_ > 0.0 ? s.time() * secondsPerTime_ : std::numeric_limits<double>::quiet_NaN();
  value("Program", FieldValue::Type::String).text = versionString();
  value("Config", FieldValue::Type::String).text = configToml_;
  value("Units", FieldValue::Type::String).text = units;
}

void Channels::image(ChannelView& v) const {
  v.kind = ChannelView::Kind::CellImage;
  const int e[6] = {0, lx_, 0, ly_, 0, 0};  // this rank's piece: with one rank, the whole box
  for (int k = 0; k < 6; ++k) v.extent[k] = v.wholeExtent[k] = e[k];
}

void Channels::buildFields(const State& s, Buffers& b, ChannelView& v) {
  // A Catalyst step off the sampling grid (or closer than one sampling
  // interval to the previous one) still gets a field: its own instant.
  if (averager_.samples() == 0) averager_.sample(s);
  b.fields = averager_.average();
  const CellFields& f = b.fields;
  // The average is computed per call anyway, so velocity is laid out as VTK's
  // surface and rendering filters want it: x, y, z per cell (over separate
  // columns they ask for that layout, and VTK builds it on every access).
  b.velocity.resize(3 * f.vx.size());
  for (std::size_t i = 0; i < f.vx.size(); ++i) {
    b.velocity[3 * i] = f.vx[i];
    b.velocity[3 * i + 1] = f.vy[i];
    b.velocity[3 * i + 2] = 0.0;
  }
  ArrayView velocity = column("velocity", f.vx);
  velocity.components = 3;
  velocity.interleaved = true;
  velocity.columns[0] = b.velocity.data();
  image(v);
  v.arrays = {velocity, column("speed", f.speed), column("density", f.density), column("temperature", f.temperature),
              column("vorticity", f.vorticity)};
  v.activeVectors = "velocity";
  v.activeScalars = "speed";
  addFieldData(v, s, kFieldUnits);
  v.fieldData.emplace_back();
  v.fieldData.back().name = "Samples";
  v.fieldData.back().type = FieldValue::Type::Int64;
  v.fieldData.back().integer = f.samples;
}

const DepositSummary& Channels::deposits(const State& s, Buffers& b) {
  if (!b.haveDeposits) {
    b.summary = analysis_->analyse(s.colloids);
    b.haveDeposits = true;
  }
  return b.summary;
}

void Channels::buildColloids(const State& s, Buffers& b, ChannelView& v) {
  const Colloids& c = s.colloids;
  const DepositSummary& d = deposits(s, b);
  const std::size_t n = c.size();
  b.state.resize(n);
  b.cluster.resize(n);
  b.attachTime.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    b.state[i] = static_cast<int>(d.state[i]);
    b.cluster[i] = static_cast<int>(c.id[static_cast<std::size_t>(d.cluster[i])]);
    b.attachTime[i] = c.attachStep[i] < 0 ? -1.0 : static_cast<double>(c.attachStep[i]) * dtMd_;
  }
  v.kind = ChannelView::Kind::Vertices;
  v.points[0] = c.x.data();
  v.points[1] = c.y.data();
  v.points[2] = zeros_.data();
  v.pointCount = n;
  v.arrays = {column("radius", c.radius),           vector3("velocity", c.vx, c.vy, zeros_),
              vector3("force", c.fx, c.fy, zeros_),  column("state", b.state),
              column("cluster_id", b.cluster),      column("attach_time", b.attachTime),
              column("id", c.id)};
  v.activeScalars = "radius";
  v.activeVectors = "velocity";
  addFieldData(v, s, kColloidUnits);
}

void Channels::buildDeposits(const State& s, Buffers& b, ChannelView& v) {
  b.map = map_->compute(s.colloids, deposits(s, b));
  image(v);
  v.arrays = {column("occupancy", b.map.occupancy), column("colloid_occupancy", b.map.colloidOccupancy)};
  v.activeScalars = "occupancy";
  addFieldData(v, s, kDepositUnits);
}

}  // namespace clogsim::catalyst
