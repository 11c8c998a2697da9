#include "vtkio/VtkFieldWriter.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include <filesystem>
#include <sstream>

#include "core/Files.h"
#include "io/PvdIndex.h"
#include "parallel/MpiWorld.h"
#include "parallel/SlabDecomposition.h"
#include "sim/OutputSchedule.h"

namespace clogsim {
namespace fs = std::filesystem;

namespace {

const char* const kUnits =
    "length a0 (SRD cell), time t0 = a0 sqrt(m/kT); TimeValue t0, PhysicalTime s; velocity, speed "
    "a0/t0; density particles/a0^2; temperature kT; vorticity 1/t0; cell data averaged over Samples "
    "samples since the previous file";

// The arrays of every file, in order: name, components.
const std::vector<std::pair<std::string, int>> kArrays = {
    {"velocity", 3}, {"speed", 1}, {"density", 1}, {"temperature", 1}, {"vorticity", 1}};

std::string pieceName(std::uint64_t step, int rank) { return vtkseries::pieceName("fields", step, rank); }

// The .pvti of an lx x ly grid in slabs of rows, one piece per rank.
std::string pvti(const Config& c, const SlabDecomposition& slabs, std::uint64_t step) {
  std::vector<vtkseries::Extent> pieces;
  for (int r = 0; r < slabs.ranks(); ++r) pieces.push_back({0, c.box.lx, slabs.begin(r), slabs.end(r), 0, 0});
  return vtkseries::pvtiText({0, c.box.lx, 0, c.box.ly, 0, 0}, kArrays, pieces, "fields", step);
}

}  // namespace

VtkFieldWriter::VtkFieldWriter(const Config& config, bool pieces)
    : config_(config),
      pieces_(pieces),
      rank_(pieces ? mpi::rank() : 0),
      slabs_(config.box.ly, pieces ? mpi::size() : 1),
      averager_(config, slabs_.begin(rank_), pieces ? slabs_.rowsOf(rank_) : 0),
      series_("fields", pieces ? "pvti" : "vti") {}

void VtkFieldWriter::begin(const State& s, const std::string& dir, bool restarted) {
  dir_ = dir;
  if (rank_ == 0) series_.begin(s, dir, restarted);  // the index and the folder (before any rank's first piece)
}

void VtkFieldWriter::afterStep(const State& s) {
  if (fieldSampleDue(s.config, s.step)) averager_.sample(s);
  if (static_cast<std::int64_t>(s.step) % config_.output.vtkInterval != 0) return;
  if (pieces_) {
    writePieces(s);
  } else {
    writeFile(s, series_.pathFor(s));
    series_.added(s);
  }
  averager_.reset();
}

vtkSmartPointer<vtkImageData> VtkFieldWriter::image(const State& s, const CellFields& f) const {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetExtent(0, f.nx, f.row0, f.row0 + f.ny, 0, 0);  // points: cells are nx x ny
  img->SetOrigin(0.0, 0.0, 0.0);
  img->SetSpacing(1.0, 1.0, 1.0);
  vtkseries::addCellArray(img, "velocity", {&f.vx, &f.vy, nullptr});
  vtkseries::addCellArray(img, "speed", {&f.speed});
  vtkseries::addCellArray(img, "density", {&f.density});
  vtkseries::addCellArray(img, "temperature", {&f.temperature});
  vtkseries::addCellArray(img, "vorticity", {&f.vorticity});
  img->GetCellData()->SetActiveVectors("velocity");
  img->GetCellData()->SetActiveScalars("speed");

  vtkFieldData* fd = img->GetFieldData();
  vtkseries::addTimeFieldData(fd, s, config_.output.secondsPerTime);
  vtkNew<vtkIntArray> samples;
  samples->SetName("Samples");
  samples->InsertNextValue(static_cast<int>(f.samples));
  fd->AddArray(samples);
  vtkseries::addProvenanceFieldData(fd, s, kUnits);
  return img;
}

void VtkFieldWriter::writeFile(const State& s, const std::string& path) const {
  vtkNew<vtkXMLImageDataWriter> w;
  vtkseries::writeAtomic(w, image(s, averager_.average()), path);
}

void VtkFieldWriter::writePieces(const State& s) {
  // The vorticity's y difference at the slab's edges reads u_x of the
  // neighbours' edge rows: my first row goes left, my last row right.
  const std::vector<double> first = averager_.meanVxOfRow(0), last = averager_.meanVxOfRow(averager_.rows() - 1);
  std::vector<double> below(first.size()), above(first.size());
  mpi::exchangeWithNeighbours(first.data(), last.data(), below.data(), above.data(), first.size() * sizeof(double),
                              slabs_.left(rank_), slabs_.right(rank_));
  const fs::path folder = fs::path(dir_) / "fields";
  std::string error;
  try {
    vtkNew<vtkXMLImageDataWriter> w;
    vtkseries::writeAtomic(w, image(s, averager_.average(&below, &above)), (folder / pieceName(s.step, rank_)).string());
  } catch (const IoError& e) {
    error = e.what();
  }
  // Every rank fails together (no .pvti lists a missing piece), with one message.
  mpi::failTogether(error, "another rank could not write its piece of " +
                               (folder / PvdIndex::fileName("fields", s.step, "pvti")).string());
  if (rank_ != 0) return;
  const std::string summary = series_.pathFor(s);
  writeFileAtomic(summary, pvti(s.config, slabs_, s.step));
  std::uint64_t pieceBytes = 0;
  for (int r = 0; r < slabs_.ranks(); ++r) pieceBytes += fs::file_size(folder / pieceName(s.step, r));
  series_.added(s, pieceBytes);
}

void VtkFieldWriter::save(NamedArrays& out) const {
  if (!pieces_) {
    averager_.save(out, "fields.");
    return;
  }
  // The slabs' rows in rank order are the grid's rows in order: gathered,
  // they are the one-process arrays.
  NamedArrays mine;
  averager_.save(mine, "fields.");
  for (auto& [name, values] : mine) {
    std::vector<double> whole = name == "fields.samples" ? values : mpi::gatherToRoot(values);
    if (rank_ == 0) out[name] = std::move(whole);
  }
}

void VtkFieldWriter::restore(const NamedArrays& in) {
  try {
    if (!pieces_) {
      averager_.restore(in, "fields.");
      return;
    }
    // Rank 0 checks the whole grid's sums (the one-process layout), then
    // sends each rank its rows; a refusal is every rank's.
    NamedArrays mine;
    averager_.save(mine, "fields.");  // the names, in the same order on every rank
    const Config& c = config_;
    const std::size_t cells = static_cast<std::size_t>(c.box.lx) * static_cast<std::size_t>(c.box.ly);
    std::string refused;
    if (rank_ == 0)
      for (const auto& entry : mine) {
        const auto it = in.find(entry.first);
        const std::size_t want = entry.first == "fields.samples" ? 1 : cells;
        if (refused.empty() && (it == in.end() || it->second.size() != want))
          refused = "checkpoint lacks the field sums '" + entry.first + "' of this grid";
      }
    mpi::broadcastBytes(refused);
    if (!refused.empty()) throw std::runtime_error(refused);
    std::vector<int> counts;
    for (int r = 0; r < slabs_.ranks(); ++r) counts.push_back(c.box.lx * slabs_.rowsOf(r));
    static const std::vector<double> kNone;
    for (auto& [name, values] : mine) {
      const std::vector<double>& whole = rank_ == 0 ? in.at(name) : kNone;
      if (name == "fields.samples") {
        values = whole;
        mpi::broadcastArray(values);
      } else {
        values = mpi::scatterFromRoot(whole, counts);
      }
    }
    averager_.restore(mine, "fields.");
  } catch (const std::runtime_error& e) {
    throw IoError(std::string("restart: ") + e.what());
  }
}

}  // namespace clogsim
