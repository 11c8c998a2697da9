#include "RenderCommands.h"

#include <vtkImageData.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "DepositKymograph.h"
#include "FlowView.h"
#include "HeadlessGL.h"
#include "ImageIO.h"
#include "LinePlot.h"
#include "MicrographCompare.h"
#include "MicroscopeView.h"
#include "Montage.h"
#include "MovieEncoder.h"
#include "PerspectiveView.h"
#include "RenderBench.h"
#include "RunFolder.h"
#include "RunPlots.h"
#include "SlotMicroscope.h"
#include "core/CliChecks.h"
#include "core/CsvTable.h"
#include "core/Files.h"
#include "core/StopSignal.h"
#include "io/PvdIndex.h"

namespace clogsim::render {
namespace fs = std::filesystem;

struct RenderCommands::Options {
  CLI::App* plotProfile = nullptr;
  CLI::App* plotSeries = nullptr;
  CLI::App* movie = nullptr;
  CLI::App* bench = nullptr;
  CLI::App* render = nullptr;
  CLI::App* compareImage = nullptr;
  std::string image;
  double timeH = std::numeric_limits<double>::quiet_NaN();
  std::string view = "flow";
  std::int64_t step = -1;
  bool all = false;
  int montageFrames = 4;
  std::string beside;  ///< montage: a second run shown beside this one
  int sliceZ = -1;
  MicroscopeOptions microscope;
  SlotFocus slot;
  CLI::Option* focusZ = nullptr;
  std::string input, output;
  int width = 1280, height = 720;
  SeriesPlotOptions series;
  std::string overlay, overlayX = "time", overlayY, overlayLabel;
  MovieOptions movieOptions;
  bool quiet = false;
  RenderBenchOptions benchOptions;
};

namespace {

const char* const kRenderHelp =
    "views of a run's saved series as PNG: flow, microscope, deposits, montage, perspective";
const char* const kViewHelp =
    "flow: speed map with the discs; microscope: brightfield micrograph (a 3-D slot: through its depth, in "
    "focus at --focus-z); deposits: wall coverage kymograph; "
    "montage: micrographs of a window at regular times; perspective: a 3-D slot in perspective, translucent "
    "walls, the speed of a z layer and of the inlet's cross-section, the spheres";
const char* const kSliceHelp =
    "flow and perspective views of a 3-D slot: the layer of cells (z index, 0 at the lower wall) to show "
    "(default: mid-depth)";

void addSizeOptions(CLI::App* cmd, int& width, int& height) {
  cmd->add_option("--width", width, "image width in pixels")->check(cli::numberIn(64, 8192));
  cmd->add_option("--height", height, "image height in pixels")->check(cli::numberIn(64, 8192));
}

// A run folder means its `file`; anything else is taken as the CSV itself.
std::string csvOf(const std::string& input, const std::string& file) {
  return fs::is_directory(input) ? (fs::path(input) / file).string() : input;
}

std::string folderOf(const std::string& input) {
  return fs::is_directory(input) ? input : fs::path(input).parent_path().string();
}

void writePlot(const PlotSpec& spec, const std::string& output, int width, int height) {
  if (fs::path(output).has_parent_path()) prepareOutputDirectory(fs::path(output).parent_path().string());
  OffscreenContext context(width, height);
  writePng(renderPlot(context, spec), output);
  std::printf("wrote %s\n", output.c_str());
}

// The PNG a view writes: `output`, or RUN_DIR/`fallback` if none was given; its folder made.
std::string preparedOutput(const std::string& run, const std::string& output, const std::string& fallback) {
  const std::string out = output.empty() ? (fs::path(run) / fallback).string() : output;
  if (fs::path(out).has_parent_path()) prepareOutputDirectory(fs::path(out).parent_path().string());
  return out;
}

// k/k0 and the open width of the narrowest cross-section for the flow
// view's annotation, from timeseries.csv when it has them.
struct FrameNotes {
  std::map<std::uint64_t, double> kOverK0, openWidth;
};

FrameNotes readFrameNotes(const std::string& run) {
  FrameNotes notes;
  if (!fs::exists(fs::path(run) / "timeseries.csv")) return notes;
  try {
    const CsvTable ts = CsvTable::read((fs::path(run) / "timeseries.csv").string());
    if (ts.has("step") && ts.has("k_over_k0"))
      for (std::size_t i = 0; i < ts.rows(); ++i)
        notes.kOverK0[static_cast<std::uint64_t>(ts.column("step")[i])] = ts.column("k_over_k0")[i];
    if (ts.has("step") && ts.has("open_width") && fs::exists(fs::path(run) / "colloids.pvd"))
      for (std::size_t i = 0; i < ts.rows(); ++i)
        notes.openWidth[static_cast<std::uint64_t>(ts.column("step")[i])] = ts.column("open_width")[i];
  } catch (const IoError&) {
    // a time series being written or damaged: the frames go without k/k0
  }
  return notes;
}

// "t = ...   k/k0 = ...   narrowest gap ...   slice z = ... of ... a0   step N", each part when known.
std::string frameAnnotation(const std::string& label, const FrameNotes& notes, std::uint64_t step,
                            const RunInfo& info, int sliceZ) {
  std::string annotation = label;
  char buf[64];
  const auto k = notes.kOverK0.find(step);
  if (k != notes.kOverK0.end() && std::isfinite(k->second)) {
    std::snprintf(buf, sizeof buf, "   k/k0 = %.3f", k->second);
    annotation += buf;
  }
  const auto w = notes.openWidth.find(step);
  if (w != notes.openWidth.end() && std::isfinite(w->second)) {
    std::snprintf(buf, sizeof buf, "   narrowest gap %.1f a0", w->second);
    annotation += buf;
  }
  if (info.lz > 0.0) {  // a 3-D slot: which layer this is
    const int layer = sliceZ >= 0 ? sliceZ : static_cast<int>(info.lz) / 2;
    std::snprintf(buf, sizeof buf, "   slice z = %g of %g a0", layer + 0.5, info.lz);
    annotation += buf;
  }
  return annotation + "   step " + std::to_string(step);
}

// The view of each frame of `view` (flow, perspective or microscope), made
// once for all of them; the field views colour 0 .. topSpeed.
struct FrameViews {
  std::unique_ptr<FlowView> flow;
  std::unique_ptr<PerspectiveView> perspective;
  std::unique_ptr<MicroscopeView> microscope;
};

FrameViews makeViews(OffscreenContext& context, const std::string& view, const RunInfo& info, int sliceZ,
                     double topSpeed, const MicroscopeOptions& microscope) {
  FrameViews v;
  if (view == "flow") {
    FlowViewOptions fo;
    fo.wallThickness = std::max(1.5, 0.04 * info.lx);
    fo.valueMin = 0.0;
    fo.valueMax = topSpeed;
    v.flow = std::make_unique<FlowView>(context, fo);
  } else if (view == "perspective") {
    PerspectiveOptions po;
    po.valueMin = 0.0;
    po.valueMax = topSpeed;
    po.sliceZ = sliceZ;
    po.wallsX = info.wallsX;
    po.wallsZ = info.wallsZ;
    v.perspective = std::make_unique<PerspectiveView>(context, po);
  } else {
    v.microscope = std::make_unique<MicroscopeView>(context, microscope);
  }
  return v;
}

// The 99th percentile of `speeds` (0 for none).
double topOf(std::vector<double>& speeds) {
  if (speeds.empty()) return 0.0;
  auto q = speeds.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(speeds.size() - 1));
  std::nth_element(speeds.begin(), q, speeds.end());
  return *q;
}

// The top of the field views' colour range (from 0), one for all frames so
// that a movie's colours mean the same throughout: the 99th percentile of
// the speeds of the cells shown (the few near-empty cells at the walls are
// noisy and would flatten the map), of the layer of every frame together
// (flow), or the largest of each frame's whole field (perspective: its
// planes cut the whole field, and a frame of a large slot is millions of
// cells). 1 for a field at rest. Reads and checks every field file.
double colourTop(const std::vector<SeriesEntry>& chosen, bool perspective, int sliceZ) {
  std::vector<double> layers;
  double top = 0.0;
  for (const SeriesEntry& e : chosen) {
    StopSignal::checkStop("reading the run's series");
    SpeedVolume v = readSpeedVolume(e.path);
    const std::vector<double> layer = v.layer(sliceZ).values;  // checks sliceZ too
    if (perspective)
      top = std::max(top, topOf(v.values));
    else
      layers.insert(layers.end(), layer.begin(), layer.end());
  }
  if (!perspective) top = topOf(layers);
  return top > 0.0 ? top : 1.0;
}

// The discs a plane z = const cuts out of spheres: radius sqrt(R^2 - dz^2), the sphere's state.
DiscSet cutBySlice(const SphereSet& s, double z) {
  DiscSet d;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double dz = s.z[i] - z, r = s.discs.radius[i];
    if (std::fabs(dz) < r) d.add(s.discs.x[i], s.discs.y[i], std::sqrt(r * r - dz * dz), static_cast<DiscState>(s.discs.state[i]));
  }
  return d;
}

// One run's tile of a comparison: its micrograph at its last saved step (a
// 3-D slot's through the depth, in focus at mid-depth) and its label.
ComparisonTile comparisonTile(const std::string& run, const RunInfo& ri, const MicroscopeOptions& mo) {
  const double radius = 0.5 * ri.diameter;
  char what[200];
  const std::string need = "--beside needs runs with colloids";
  if (ri.lz > 0.0) {
    const SeriesEntry last = readSeries(run, "spheres", need).back();
    const SphereSet s = readSpheres(last.path, radius);
    std::snprintf(what, sizeof what, "3-D slot %g x %g x %g a0 (through the depth), eps_cc = %g kT, %s", ri.lx, ri.ly,
                  ri.lz, ri.epsCC, timeLabel(last.time, ri.secondsPerTime).c_str());
    return {[=](int w, int h) { return slotMicrograph(ri.lx, ri.ly, ri.lz, s, mo, SlotFocus{}, w, h); }, what};
  }
  const SeriesEntry last = readSeries(run, "colloids", need).back();
  const DiscSet d = readDiscs(last.path, radius);
  std::snprintf(what, sizeof what, "2-D capillary %g x %g a0, eps_cc = %g kT, %s", ri.lx, ri.ly, ri.epsCC,
                timeLabel(last.time, ri.secondsPerTime).c_str());
  return {[=](int w, int h) { return micrograph(ri.lx, ri.ly, d, mo, w, h); }, what};
}

}  // namespace

// --view montage --beside OTHER: this run's micrograph above the other's, the
// same length of capillary (the shorter one's, or --window-length) on both,
// at one scale (the wider capillary's fits its tile). Different well depths
// are said in the title.
int RenderCommands::renderBeside(const Options& o, const RunInfo& info) {
  const RunInfo other = readRunInfo(o.beside);
  MicroscopeOptions mo = o.microscope;
  const double shorter = std::min(info.ly, other.ly);
  mo.windowLength = mo.windowLength > 0.0 ? mo.windowLength : shorter - mo.windowStart;
  if (mo.windowStart < 0.0 || mo.windowStart + mo.windowLength > shorter + 1e-9)
    throw std::invalid_argument("the window does not fit in the shorter capillary (" + std::to_string(shorter) + " a0)");
  // One scale for both: the smaller of the two that fit a tile (as renderComparison sizes them).
  const int tileHeight = comparisonTileHeight(o.height, 2);
  const double length = mo.windowLength;
  mo.pixelsPerA0 = std::min({o.width / length, tileHeight / (1.3 * info.lx), tileHeight / (1.3 * other.lx)});
  const std::vector<ComparisonTile> tiles{comparisonTile(o.input, info, mo), comparisonTile(o.beside, other, mo)};
  char title[160];
  if (info.epsCC == other.epsCC)
    std::snprintf(title, sizeof title, "the same well, eps_cc = %g kT: capillary at y = %g - %g a0, flow -->",
                  info.epsCC, mo.windowStart, mo.windowStart + mo.windowLength);
  else
    std::snprintf(title, sizeof title, "different wells: eps_cc = %g and %g kT", info.epsCC, other.epsCC);
  if (info.epsCC != other.epsCC)
    std::fprintf(stderr, "clogsim render: warning: the runs have different eps_cc (%g and %g kT)\n", info.epsCC,
                 other.epsCC);
  const std::string out = preparedOutput(o.input, o.output, "beside.png");
  OffscreenContext context(o.width, o.height);
  writePng(renderComparison(context, tiles, title), out);
  std::printf("wrote %s: %s beside %s\n", out.c_str(), o.input.c_str(), o.beside.c_str());
  return 0;
}

// clogsim render: every input is read and checked before the first PNG is written.
int RenderCommands::renderRun(Options& o) {
  const std::string& run = o.input;
  const std::vector<std::string> views{"flow", "microscope", "deposits", "montage", "perspective"};
  if (std::find(views.begin(), views.end(), o.view) == views.end())
    throw std::invalid_argument("unknown view '" + o.view +
                                "' (choose flow, microscope, deposits, montage or perspective)");
  if (!fs::is_directory(run)) throw IoError("run folder '" + run + "' does not exist");
  const bool single = o.view == "deposits" || o.view == "montage";
  if (single && (o.all || o.step >= 0))
    throw std::invalid_argument("the " + o.view + " view covers the whole run: drop --step and --all");
  const RunInfo info = readRunInfo(run);
  if (o.view == "perspective" && !(info.lz > 0.0))
    throw std::invalid_argument("--view perspective needs a 3-D run (box.lz > 0; this run is 2-D)");
  if (o.focusZ->count() > 0) checkFocusOption(o.slot.focusZ, info.lz, o.view);

  auto outputFile = [&](const std::string& fallback) { return preparedOutput(run, o.output, fallback); };
  if (o.view == "deposits") {
    const CoverageHistory history = readCoverage(run, info);
    const std::string out = outputFile("deposits.png");
    OffscreenContext context(o.width, o.height);
    writePng(renderDepositKymograph(context, history), out);
    std::printf("wrote %s\n", out.c_str());
    return 0;
  }
  const double length = o.microscope.windowLength > 0.0 ? o.microscope.windowLength : info.ly;
  if (o.microscope.windowStart < 0.0 || o.microscope.windowStart + length > info.ly + 1e-9)
    throw std::invalid_argument("the window " + std::to_string(o.microscope.windowStart) + " + " +
                                std::to_string(length) + " a0 is not inside the capillary (0 - " +
                                std::to_string(info.ly) + " a0)");
  const double radius = 0.5 * info.diameter;
  const std::string colloidNeed = "the " + o.view + " view needs the colloid series of a run with colloids";
  if (o.view == "montage" && !o.beside.empty()) return renderBeside(o, info);
  if (o.view == "montage") {
    const std::vector<SeriesEntry> series = readSeries(run, "colloids", colloidNeed);
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(o.montageFrames), series.size());
    std::vector<MontageFrame> frames;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = n == 1 ? series.size() - 1 : (k * (series.size() - 1) + (n - 1) / 2) / (n - 1);
      frames.push_back({readDiscs(series[i].path, radius), timeLabel(series[i].time, info.secondsPerTime)});
    }
    MontageOptions mo;
    mo.microscope = o.microscope;
    const std::string out = outputFile("montage.png");
    OffscreenContext context(o.width, o.height);
    writePng(renderMontage(context, info.lx, info.ly, frames, mo), out);
    std::printf("wrote %s: %zu times\n", out.c_str(), frames.size());
    return 0;
  }

  return renderFrames(o, info);
}

// flow, perspective and microscope: one step, or every saved step.
int RenderCommands::renderFrames(Options& o, const RunInfo& info) {
  const std::string& run = o.input;
  const bool flow = o.view == "flow", perspective = o.view == "perspective", fields = flow || perspective;
  const double radius = 0.5 * info.diameter;
  const std::string colloidNeed = "the " + o.view + " view needs the colloid series of a run with colloids";
  const std::string name = fields ? "fields" : info.lz > 0.0 ? "spheres" : "colloids";  // a 3-D slot's are spheres
  const std::vector<SeriesEntry> series =
      fields ? readSeries(run, "fields",
                          "the " + o.view + " view needs the solvent field series (output.vtk_interval > 0)")
             : readSeries(run, name, colloidNeed);
  // The flow view draws the colloids of the same step when the run saved
  // them, the perspective view the spheres of that step or the last before it.
  std::vector<SeriesEntry> colloids, spheres;
  if (flow && fs::exists(fs::path(run) / "colloids.pvd")) colloids = readSeries(run, "colloids", colloidNeed);
  if ((perspective || (flow && info.lz > 0.0)) && fs::exists(fs::path(run) / "spheres.pvd"))
    spheres = readSeries(run, "spheres", "the " + o.view + " view draws the spheres it lists");
  std::vector<SeriesEntry> chosen;
  if (o.all) chosen = series;
  else
    chosen.push_back(o.step >= 0
                         ? entryAt(series, static_cast<std::uint64_t>(o.step), name)
                         : series.back());
  auto spheresOf = [&](const SeriesEntry& e) {
    const SeriesEntry* s = entryAtOrBefore(spheres, e.step);
    return s ? readSpheres(s->path, radius) : SphereSet{};
  };
  auto discsOf = [&](const SeriesEntry& e) {
    if (!flow) return readDiscs(e.path, radius);
    if (info.lz > 0.0) {  // a 3-D slot: the spheres the slice's mid-plane cuts, as the discs of the cut
      const int layer = o.sliceZ >= 0 ? o.sliceZ : static_cast<int>(info.lz) / 2;
      return cutBySlice(spheresOf(e), layer + 0.5);
    }
    for (const SeriesEntry& c : colloids)
      if (c.step == e.step) return readDiscs(c.path, radius);
    return DiscSet{};
  };
  // Every file is read once before the first PNG is written (a damaged one
  // stops the command with nothing half done).
  const double topSpeed = fields ? colourTop(chosen, perspective, o.sliceZ) : 1.0;
  for (const SeriesEntry& e : chosen) {
    StopSignal::checkStop("reading the run's series");
    if (perspective)
      spheresOf(e);
    else
      discsOf(e);
  }
  const FrameNotes notes = fields ? readFrameNotes(run) : FrameNotes{};
  std::string folder;
  if (o.all) {
    folder = o.output.empty() ? (fs::path(run) / ("frames_" + o.view)).string() : o.output;
    prepareOutputDirectory(folder);
  }
  const std::string single_out = o.all ? "" : preparedOutput(run, o.output, o.view + ".png");
  OffscreenContext context(o.width, o.height);
  const FrameViews views = makeViews(context, o.view, info, o.sliceZ, topSpeed, o.microscope);
  for (const SeriesEntry& e : chosen) {
    StopSignal::checkStop("rendering frames");
    const std::string label = timeLabel(e.time, info.secondsPerTime);
    vtkSmartPointer<vtkImageData> image;
    if (flow)
      image = views.flow->render(readSpeedField(e.path, o.sliceZ), discsOf(e),
                                 frameAnnotation(label, notes, e.step, info, o.sliceZ));
    else if (perspective)
      image = views.perspective->render(readSpeedVolume(e.path), spheresOf(e),
                                        frameAnnotation(label, notes, e.step, info, o.sliceZ));
    else if (info.lz > 0.0)  // a 3-D slot, seen through its depth
      image = views.microscope->render(slotMicrograph(info.lx, info.ly, info.lz, readSpheres(e.path, radius),
                                                      o.microscope, o.slot, o.width, o.height),
                                       label + focusNote(o.slot, info.lz));
    else
      image = views.microscope->render(info.lx, info.ly, discsOf(e), label);
    const std::string out = o.all ? (fs::path(folder) / (PvdIndex::fileName("frame", e.step, "png"))).string()
                                  : single_out;
    writePng(image, out);
    if (!o.all) std::printf("wrote %s (step %llu)\n", out.c_str(), static_cast<unsigned long long>(e.step));
  }
  if (o.all) std::printf("wrote %zu frames to %s (encode them with: clogsim movie %s)\n", chosen.size(), folder.c_str(), folder.c_str());
  return 0;
}

// clogsim compare-image: every input is checked before anything is written.
int RenderCommands::compareImageRun(Options& o) {
  const std::string& run = o.input;
  if (!fs::is_directory(run)) throw IoError("run folder '" + run + "' does not exist");
  const GreyImage experiment = readMicrograph(o.image);
  const RunInfo info = readRunInfo(run);
  const std::vector<SeriesEntry> series =
      readSeries(run, "colloids", "compare-image needs the colloid series of a run with colloids");
  const SeriesEntry* entry = &series.back();
  if (o.step >= 0) {
    entry = &entryAt(series, static_cast<std::uint64_t>(o.step), "colloids");
  } else if (!std::isnan(o.timeH)) {
    if (info.secondsPerTime <= 0.0)
      throw std::invalid_argument("--time-h needs a calibrated run (output.seconds_per_time in its config.toml); "
                                  "use --step");
    const double hoursPerT0 = info.secondsPerTime / 3600.0;
    // Inside the run: from 0 to the last saved time plus half a saving interval.
    const double last = series.back().time;
    const double half = series.size() > 1 ? 0.5 * (last - series[series.size() - 2].time) : 0.0;
    const double t = o.timeH / hoursPerT0;
    if (o.timeH < 0.0 || t > last + half + 1e-9 * std::max(1.0, last)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "--time-h %g is outside the run: its saved colloid steps span %.4g to %.4g h",
                    o.timeH, series.front().time * hoursPerT0, last * hoursPerT0);
      throw std::invalid_argument(buf);
    }
    for (const SeriesEntry& e : series)
      if (std::fabs(e.time - t) < std::fabs(entry->time - t)) entry = &e;
  }
  const double length = o.microscope.windowLength > 0.0 ? o.microscope.windowLength : info.ly;
  if (o.microscope.windowStart < 0.0 || o.microscope.windowStart + length > info.ly + 1e-9)
    throw std::invalid_argument("the window " + std::to_string(o.microscope.windowStart) + " + " +
                                std::to_string(length) + " a0 is not inside the capillary (0 - " +
                                std::to_string(info.ly) + " a0)");
  const DiscSet discs = readDiscs(entry->path, 0.5 * info.diameter);

  // The simulation at the micrograph's own size (at most 4096 a side), no text, no bar.
  const double shrink = std::min(1.0, 4096.0 / std::max(experiment.width, experiment.height));
  const int sw = std::max(16, static_cast<int>(std::lround(experiment.width * shrink)));
  const int sh = std::max(16, static_cast<int>(std::lround(experiment.height * shrink)));
  MicroscopeOptions mo = o.microscope;
  mo.scaleBar = false;
  const GreyImage simulation = toGrey(micrograph(info.lx, info.ly, discs, mo, sw, sh).image);
  const DarkFraction de = darkFraction(experiment), ds = darkFraction(simulation);

  const std::string out =
      o.output.empty() ? (fs::path(run) / ("compare_" + fs::path(o.image).stem().string() + ".png")).string()
                       : o.output;
  if (fs::path(out).has_parent_path()) prepareOutputDirectory(fs::path(out).parent_path().string());
  const std::string csv = fs::path(out).replace_extension(".csv").string();
  const std::string label = timeLabel(entry->time, info.secondsPerTime);
  char note[2][96];
  std::snprintf(note[0], sizeof note[0], "dark fraction (Otsu) %.3f", de.fraction);
  std::snprintf(note[1], sizeof note[1], "dark fraction (Otsu) %.3f", ds.fraction);
  SideBySideText text;
  text.leftTitle = "experiment: " + fs::path(o.image).filename().string();
  text.rightTitle = "simulation: " + label + " (step " + std::to_string(entry->step) + ")";
  text.leftNote = note[0];
  text.rightNote = note[1];
  {
    OffscreenContext context(o.width, o.height);
    writePng(sideBySide(context, experiment, simulation, text), out);
  }
  const double hours = info.secondsPerTime > 0.0 ? entry->time * info.secondsPerTime / 3600.0 : std::nan("");
  std::ostringstream os;
  os << provenanceComment()
     << "# dark_fraction: share of pixels darker than the image's own Otsu threshold (grey 0..1, 256 bins);"
        " 0 when the two classes differ by less than 0.1 (uniform image)\n"
     << "# row 0: experiment " << o.image << "; row 1: simulation " << run << "\n"
     << "# simulation: 0 the micrograph, 1 the run; step -1 and times NaN for the micrograph; time_t0 t0, time_h h "
        "(NaN when the run is not calibrated); width, height pixels measured; threshold grey 0..1\n"
     << "simulation,step,time_t0,time_h,width,height,threshold,dark_fraction,uniform\n";
  auto row = [&](int simulated, long long step, double t, double th, const GreyImage& g, const DarkFraction& d) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%d,%lld,%.10g,%.10g,%d,%d,%.6f,%.6f,%d\n", simulated, step, t, th, g.width,
                  g.height, d.threshold, d.fraction, d.uniform ? 1 : 0);
    os << buf;
  };
  row(0, -1, std::nan(""), std::nan(""), experiment, de);
  row(1, static_cast<long long>(entry->step), entry->time, hours, simulation, ds);
  writeFileAtomic(csv, os.str());
  std::printf("experiment %s: dark fraction %.4f (Otsu threshold %.3f)\n", o.image.c_str(), de.fraction,
              de.threshold);
  std::printf("simulation step %llu (%s): dark fraction %.4f (Otsu threshold %.3f)\n",
              static_cast<unsigned long long>(entry->step), label.c_str(), ds.fraction, ds.threshold);
  std::printf("wrote %s and %s\n", out.c_str(), csv.c_str());
  return 0;
}

RenderCommands::RenderCommands(CLI::App& app, CLI::App& bench) : o_(std::make_unique<Options>()) {
  Options& o = *o_;
  CLI::App* plot = app.add_subcommand("plot", "plots of a run folder as PNG (drawn off-screen with VTK)");
  plot->require_subcommand(1);

  o.plotProfile = plot->add_subcommand("profile", "velocity profile against the analytic Poiseuille parabola");
  o.plotProfile->add_option("RUN_DIR", o.input, "run folder (or its profile.csv)")->required();
  o.plotProfile->add_option("-o,--output", o.output, "PNG file (default: RUN_DIR/profile.png)");
  addSizeOptions(o.plotProfile, o.width, o.height);

  o.plotSeries = plot->add_subcommand("series", "time-series columns against time, with an optional overlay");
  o.plotSeries->add_option("RUN_DIR", o.input, "run folder (or a CSV file such as its timeseries.csv)")->required();
  o.plotSeries->add_option("-y,--y", o.series.y, "column to plot (repeatable)")->required();
  o.plotSeries->add_option("-x,--x", o.series.x, "column on the horizontal axis")->capture_default_str();
  o.plotSeries->add_option("--title", o.series.title, "plot title");
  const std::map<std::string, PlotSpec::Legend> corners{{"top-right", PlotSpec::Legend::TopRight},
                                                          {"bottom-right", PlotSpec::Legend::BottomRight},
                                                          {"top-left", PlotSpec::Legend::TopLeft},
                                                          {"bottom-left", PlotSpec::Legend::BottomLeft}};
  o.plotSeries->add_option("--legend", o.series.legend, "legend corner: top-right, bottom-right, top-left, bottom-left")
      ->transform(CLI::CheckedTransformer(corners, CLI::ignore_case));
  o.plotSeries->add_option("--overlay", o.overlay, "another CSV (an experiment's log) to overlay as points")
      ->check(CLI::ExistingFile);
  o.plotSeries->add_option("--overlay-x", o.overlayX, "its column on the horizontal axis")->capture_default_str();
  o.plotSeries->add_option("--overlay-y", o.overlayY, "its column to overlay (default: the first --y)");
  o.plotSeries->add_option("--overlay-label", o.overlayLabel, "legend entry of the overlay");
  o.plotSeries->add_option("-o,--output", o.output, "PNG file (default: RUN_DIR/series_<columns>.png)");
  addSizeOptions(o.plotSeries, o.width, o.height);

  o.movie = app.add_subcommand("movie", "encode PNG frames as an H.264 MP4 (Ogg Theora without ffmpeg)");
  o.movie->add_option("DIR", o.input, "folder of PNG frames, or a run folder with frames/")->required();
  o.movie->add_option("-o,--output", o.output, "movie file (default: DIR/movie.mp4)");
  o.movie->add_option("-r,--fps", o.movieOptions.frameRate, "frames per second")
      ->check(cli::positive())
      ->capture_default_str();
  o.movie->add_option("--ffmpeg", o.movieOptions.ffmpeg,
                      "ffmpeg program (default: $CLOGSIM_FFMPEG, else ffmpeg on PATH, else VTK's Ogg "
                      "Theora); one named here or in $CLOGSIM_FFMPEG must exist");
  o.movie->add_flag("-q,--quiet", o.quiet, "no progress on stderr");

  o.render = app.add_subcommand("render", kRenderHelp);
  o.render->add_option("RUN_DIR", o.input, "run folder")->required();
  o.render->add_option("--view", o.view, kViewHelp)->capture_default_str();
  o.render->add_option("-o,--output", o.output,
                       "PNG file (default: RUN_DIR/<view>.png), or the frames' folder with --all "
                       "(default: RUN_DIR/frames_<view>)");
  CLI::Option* stepOption = o.render->add_option("--step", o.step, "the saved step to draw (default: the last)")
                                ->check(cli::nonNegative());
  o.render->add_flag("--all", o.all, "one PNG per saved step, frame_<step>.png, for clogsim movie")
      ->excludes(stepOption);
  o.render->add_option("--slice-z", o.sliceZ, kSliceHelp)->check(cli::nonNegative());
  o.focusZ = o.render->add_option("--focus-z", o.slot.focusZ,
                                  "microscope view of a 3-D slot: a0 above the lower wall in focus, 0 to box.lz "
                                  "(default: mid-depth)");
  o.render->add_option("--beside", o.beside,
                       "montage: a second run (2-D or 3-D) whose micrograph at its last step is set below this "
                       "run's, at the same scale (a 3-D slot seen through its depth)");
  o.render->add_option("--frames", o.montageFrames, "montage: number of times shown")
      ->check(cli::numberIn(1, 64))
      ->capture_default_str();
  o.render->add_option("--window-start", o.microscope.windowStart, "microscope, montage: a0 along the capillary at the left edge")
      ->capture_default_str();
  o.render->add_option("--window-length", o.microscope.windowLength,
                       "microscope, montage: a0 of capillary shown (default: all of it)")
      ->check(cli::nonNegative());
  o.render->add_option("--um-per-a0", o.microscope.umPerA0, "micrometres per a0 (2: R = 3 um = 1.5 a0)")
      ->check(cli::positive())
      ->capture_default_str();
  o.render->add_option("--grain", o.microscope.grain, "microscope: grain, of full scale (e.g. 0.02; 0 = none)")
      ->check(cli::numberIn(0.0, 0.5));
  o.render->add_option("--seed", o.microscope.grainSeed, "microscope: seed of the grain")->capture_default_str();
  addSizeOptions(o.render, o.width, o.height);

  o.compareImage = app.add_subcommand(
      "compare-image", "a micrograph beside the run's microscope view at the same time, with the dark fraction of each");
  o.compareImage->add_option("--image", o.image, "the laboratory micrograph: PNG or JPEG, grey or colour")
      ->required();
  o.compareImage->add_option("RUN_DIR", o.input, "run folder with the colloid series")->required();
  CLI::Option* timeOption =
      o.compareImage->add_option("--time-h", o.timeH, "physical time, h: the nearest saved step (needs "
                                                      "output.seconds_per_time)");
  o.compareImage->add_option("--step", o.step, "the saved step (default: the last)")
      ->check(cli::nonNegative())
      ->excludes(timeOption);
  o.compareImage->add_option("-o,--output", o.output,
                             "side-by-side PNG (default: RUN_DIR/compare_<image name>.png); the CSV goes "
                             "next to it with .csv");
  o.compareImage->add_option("--window-start", o.microscope.windowStart, "a0 along the capillary at the left edge")
      ->capture_default_str();
  o.compareImage->add_option("--window-length", o.microscope.windowLength,
                             "a0 of capillary shown (default: all of it)")
      ->check(cli::nonNegative());
  o.compareImage->add_option("--um-per-a0", o.microscope.umPerA0, "micrometres per a0")
      ->check(cli::positive())
      ->capture_default_str();
  addSizeOptions(o.compareImage, o.width, o.height);

  o.bench = bench.add_subcommand("render", "frames per second of each view (flow, profile and series plots)");
  o.bench->add_option("-n,--frames", o.benchOptions.frames, "timed frames per view")->check(cli::positive());
  addSizeOptions(o.bench, o.benchOptions.width, o.benchOptions.height);
  o.bench->add_option("--save", o.benchOptions.saveDir, "folder to write each view's last frame to, as PNG");
}

RenderCommands::~RenderCommands() = default;

bool RenderCommands::chosen() const {
  return *o_->plotProfile || *o_->plotSeries || *o_->movie || *o_->bench || *o_->render || *o_->compareImage;
}

int RenderCommands::run() {
  Options& o = *o_;
  if (*o.plotProfile) {
    const CsvTable table = CsvTable::read(csvOf(o.input, "profile.csv"));
    const std::string output = o.output.empty() ? (fs::path(folderOf(o.input)) / "profile.png").string() : o.output;
    writePlot(profilePlot(table), output, o.width, o.height);
    return 0;
  }
  if (*o.plotSeries) {
    const CsvTable table = CsvTable::read(csvOf(o.input, "timeseries.csv"));
    PlotSpec spec = seriesPlot(table, o.series);
    if (!o.overlay.empty()) {
      addOverlay(spec, CsvTable::read(o.overlay), o.overlayX, o.overlayY.empty() ? o.series.y.front() : o.overlayY,
                 o.overlayLabel);
    }
    std::string name = "series";
    for (const std::string& y : o.series.y) name += "_" + y;
    const std::string output =
        o.output.empty() ? (fs::path(folderOf(o.input)) / (name + ".png")).string() : o.output;
    writePlot(spec, output, o.width, o.height);
    return 0;
  }
  if (*o.movie) {
    const std::vector<std::string> frames = MovieEncoder::listFrames(o.input);
    const std::string output = o.output.empty() ? (fs::path(o.input) / "movie.mp4").string() : o.output;
    o.movieOptions.progress = !o.quiet;
    const MovieResult r = MovieEncoder::encode(frames, output, o.movieOptions);
    std::printf("wrote %s: %d frames, %dx%d, %.6g frames/s, %s\n", r.path.c_str(), r.frames, r.width, r.height,
                o.movieOptions.frameRate, r.encoder.c_str());
    return 0;
  }
  if (*o.bench) return benchRender(o.benchOptions);
  if (*o.render) return renderRun(o);
  if (*o.compareImage) return compareImageRun(o);
  throw std::logic_error("RenderCommands::run without a chosen command");
}

}  // namespace clogsim::render
