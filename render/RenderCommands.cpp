#include "RenderCommands.h"

#include <vtkImageData.h>
#include <vtkObject.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "HeadlessGL.h"
#include "ImageIO.h"
#include "LinePlot.h"
#include "MovieEncoder.h"
#include "RenderBench.h"
#include "RunPlots.h"
#include "io/CsvTable.h"
#include "io/OutputFiles.h"

namespace clogsim::render {
namespace fs = std::filesystem;

struct RenderCommands::Options {
  CLI::App* plotProfile = nullptr;
  CLI::App* plotSeries = nullptr;
  CLI::App* movie = nullptr;
  CLI::App* bench = nullptr;
  std::string input, output;
  int width = 1280, height = 720;
  SeriesPlotOptions series;
  std::string overlay, overlayX = "time", overlayY, overlayLabel;
  MovieOptions movieOptions;
  bool quiet = false;
  RenderBenchOptions benchOptions;
};

namespace {

void addSizeOptions(CLI::App* cmd, int& width, int& height) {
  cmd->add_option("--width", width, "image width in pixels")->check(CLI::Range(64, 8192));
  cmd->add_option("--height", height, "image height in pixels")->check(CLI::Range(64, 8192));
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

}  // namespace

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
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  o.movie->add_option("--ffmpeg", o.movieOptions.ffmpeg,
                      "ffmpeg program (default: $CLOGSIM_FFMPEG, else ffmpeg on PATH)");
  o.movie->add_flag("-q,--quiet", o.quiet, "no progress on stderr");

  o.bench = bench.add_subcommand("render", "frames per second of each view (flow, profile and series plots)");
  o.bench->add_option("-n,--frames", o.benchOptions.frames, "timed frames per view")->check(CLI::PositiveNumber);
  addSizeOptions(o.bench, o.benchOptions.width, o.benchOptions.height);
  o.bench->add_option("--save", o.benchOptions.saveDir, "folder to write each view's last frame to, as PNG");
}

RenderCommands::~RenderCommands() = default;

bool RenderCommands::chosen() const {
  return *o_->plotProfile || *o_->plotSeries || *o_->movie || *o_->bench;
}

int RenderCommands::run() {
  Options& o = *o_;
  // VTK reports its own errors (an unreadable PNG, ...) as multi-line dumps on
  // stderr; ours are one line and thrown, so VTK's are silenced.
  vtkObject::GlobalWarningDisplayOff();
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
  throw std::logic_error("RenderCommands::run without a chosen command");
}

}  // namespace clogsim::render
