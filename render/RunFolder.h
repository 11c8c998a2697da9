#pragma once
// Reading a run folder's saved output for the views, after the fact:
//   config.toml                 -> RunInfo (box, disc diameter, dt, s per t0)
//   fields.pvd, fields/*.vti (an MPI run: *.pvti, one piece per rank) -> SpeedVolume / FlowField of the solvent speed
//   colloids.pvd, colloids/*.vtu -> DiscSet
//   spheres.pvd, spheres/*.vtu   -> SphereSet (a 3-D slot's colloids)
//   coverage.csv                -> CoverageHistory
// Everything that is missing or malformed is an IoError naming the file and
// what the view needed, in one line.
#include <cstdint>
#include <string>
#include <vector>

#include "DepositKymograph.h"
#include "DiscSet.h"
#include "FlowView.h"
#include "SpeedVolume.h"

namespace clogsim::render {

struct RunInfo {
  double lx = 0.0, ly = 0.0;    ///< a0
  double lz = 0.0;              ///< a0; 0 for a 2-D run
  double diameter = 3.0;        ///< a0, colloids.diameter (a disc without a radius array)
  double epsCC = 10.0;          ///< kT, colloids.eps_cc (the pair well's depth)
  double dt = 0.1;              ///< t0 per collision step, solvent.dt
  double secondsPerTime = 0.0;  ///< s per t0; 0 = not calibrated
  bool wallsX = true, wallsZ = true;  ///< box.x_boundary, box.z_boundary are "walls"
};

/// Reads the few keys the views need from RUN_DIR/config.toml (a plain
/// "[section]" / "key = value" reader: other keys are ignored).
RunInfo readRunInfo(const std::string& runDir);

struct SeriesEntry {
  std::uint64_t step = 0;
  double time = 0.0;  ///< t0, the .pvd's timestep
  std::string path;   ///< the data file
};

/// The entries of RUN_DIR/<name>.pvd, in order. `need` says which view wanted
/// it, for the message. Throws IoError if the index is missing or empty.
std::vector<SeriesEntry> readSeries(const std::string& runDir, const std::string& name,
                                    const std::string& need);

/// The entry of `step` (IoError listing the saved steps when it was not saved).
const SeriesEntry& entryAt(const std::vector<SeriesEntry>& series, std::uint64_t step,
                           const std::string& name);

/// The latest entry of `series` (sorted by step) at or before `step`; null if none is.
const SeriesEntry* entryAtOrBefore(const std::vector<SeriesEntry>& series, std::uint64_t step);

/// The 'speed' cells of one fields_<step>.vti or .pvti (2-D: one layer, nz = 1).
SpeedVolume readSpeedVolume(const std::string& vtiPath);

/// The solvent speed of one fields_<step>.vti as a FlowField (axes swapped:
/// the file's image x is across the channel, the view's is along). A 3-D
/// slot's file gives the layer of cells at z index sliceZ (-1: the layer at
/// mid-depth); sliceZ >= 0 on a 2-D file, or outside the depth, throws
/// std::invalid_argument.
FlowField readSpeedField(const std::string& vtiPath, int sliceZ = -1);

/// The spheres of one .vtu of colloid centres (point arrays radius, state;
/// `defaultRadius` for a file without radii).
SphereSet readSpheres(const std::string& vtuPath, double defaultRadius);

/// The discs of one colloids_<step>.vtu (readSpheres without the depth).
DiscSet readDiscs(const std::string& vtuPath, double defaultRadius);

/// RUN_DIR/coverage.csv as a history, times in h when calibrated else t0.
CoverageHistory readCoverage(const std::string& runDir, const RunInfo& info);

/// "t = 1.25 h" when calibrated, else "t = 1200 t0".
std::string timeLabel(double time, double secondsPerTime);

}  // namespace clogsim::render
