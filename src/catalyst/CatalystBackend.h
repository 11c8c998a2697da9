#pragma once
// The seam between clogsim and ParaView: clogsim_catalyst (linked into the
// program, no ParaView) computes the channels' numbers; the module
// libclogsim_catalyst_paraview.so (all of ParaView behind it) wraps them in VTK
// objects and runs the scripts. The program loads the module only for
// --catalyst (CatalystHook.cpp), so every other command starts as fast as a
// build without Catalyst: ParaView's 300 shared libraries and Python cost
// about a second to load.
//
// Only plain data and abstract classes cross the seam (both sides are built
// from this header by the same compiler); failures come back as messages.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace clogsim::catalyst {

/// Bumped whenever this header changes, so a stale module is refused.
inline constexpr int kBackendAbi = 2;

/// One array of a channel, `count` tuples of `components` values: either
/// one column per component (the structure of arrays: column k holds
/// component k) or, `interleaved`, all in columns[0] tuple by tuple. The
/// memory is clogsim's and stays valid until the next call; VTK wraps it
/// without copying.
struct ArrayView {
  enum class Type { Float64, Int32, UInt32 };
  std::string name;
  Type type = Type::Float64;
  int components = 1;
  bool interleaved = false;
  const void* columns[3] = {nullptr, nullptr, nullptr};
  std::size_t count = 0;
};

/// A field-data value: a number (double or 64-bit integer) or a string.
struct FieldValue {
  enum class Type { Float64, Int64, String };
  std::string name;
  Type type = Type::Float64;
  double number = 0.0;
  std::int64_t integer = 0;
  std::string text;
};

/// A channel's data at one call.
struct ChannelView {
  enum class Kind { CellImage, Vertices };
  Kind kind = Kind::CellImage;
  // CellImage: unit cells, origin 0; this rank's extent and the whole one (point indices).
  int extent[6] = {0, 0, 0, 0, 0, 0};
  int wholeExtent[6] = {0, 0, 0, 0, 0, 0};
  // Vertices: one VTK_VERTEX cell per point; coordinates as three columns.
  const double* points[3] = {nullptr, nullptr, nullptr};
  std::size_t pointCount = 0;
  std::vector<ArrayView> arrays;  ///< cell data of an image, point data of vertices
  std::vector<FieldValue> fieldData;
  std::string activeScalars, activeVectors;
};

/// What the module asks clogsim for during a call: only the channels a script needs are computed.
class ChannelSource {
 public:
  virtual ~ChannelSource() = default;
  virtual const ChannelView& channel(const std::string& name) = 0;
};

struct ScriptName {
  std::string shown;     ///< as given on the command line
  std::string absolute;  ///< as Python knows it
};

struct BackendStart {
  std::string runDir;                  ///< the scripts' working directory
  std::string logPath;                 ///< <run>/catalyst.log
  std::vector<ScriptName> scripts;
  std::vector<std::string> channels;   ///< the channels this run has
  std::string channelNote;             ///< "this run has 'fields', ..." for error messages
};

class Backend {
 public:
  virtual ~Backend() = default;
  /// Starts ParaView and loads the scripts; "" or the one-line error.
  virtual std::string start(const BackendStart& start) = 0;
  /// Runs every script at (time t0, step); "" or the one-line error.
  virtual std::string call(double time, std::uint64_t step, ChannelSource& source) = 0;
  /// Finalises the scripts and ParaView's Catalyst; appends `costs` (clogsim's
  /// side) and a cost line per script to the log.
  virtual void finish(const std::string& costs) = 0;
};

}  // namespace clogsim::catalyst

/// The module's one entry point: a new backend, or null if `abi` differs from kBackendAbi.
extern "C" clogsim::catalyst::Backend* clogsim_catalyst_backend(int abi);
