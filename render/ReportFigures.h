#pragma once
// The figures of a study report (`clogsim report`), built from the report's
// data (study/StudyReport.h) with the plot and view code of the single-run
// commands, so they look the same:
//   * every run's k/k0, deposited discs or largest cluster against time on
//     one chart (a PlotSpec for renderPlot), the laboratory log as points;
//     colour by eps_cc, dashed lines for walls other than sticky, thicker
//     lines for a larger Peclet number, so that the legend is readable even
//     when the palette repeats;
//   * the Darcy curves: log10 flux against log10 dP/dy (a straight line of
//     slope 1 for Darcy's law), the runs as points, each fit as a line;
//   * the run grid: the microscope view (MicroscopeView.h) of every run's
//     last saved step, one labelled tile per run.
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "DiscSet.h"
#include "LinePlot.h"
#include "MicroscopeView.h"
#include "study/ExperimentLog.h"
#include "study/StudyReport.h"

namespace clogsim::render {

class OffscreenContext;

enum class RunColumn { KOverK0, Deposited, LargestCluster };

/// `column` of every run with rows against its time, in hours when every run
/// is calibrated; runs left out (not calibrated while others are) are named
/// in `notes`. With `log` (k/k0 only, hours only) the log is added as points.
/// Throws std::invalid_argument when no run has rows.
PlotSpec studyPlot(const std::vector<study::ReportRun>& runs, RunColumn column, const study::ExperimentLog* log,
                   std::vector<std::string>* notes);

/// The Darcy sets with a fit (at least one, else std::invalid_argument).
PlotSpec darcyPlot(const std::vector<study::DarcySet>& sets);

struct GridTile {
  double lx = 0.0, ly = 0.0;  ///< box, a0
  DiscSet discs;
  bool hasDiscs = false;      ///< false: a grey tile saying `label` (no colloid series)
  std::string label;          ///< e.g. "eps05: 5 kT, sticky, Pe 5   t = 3.5 h"
};

/// The tile of one run: its last saved colloid step (colloids.pvd), labelled
/// "<label>   t = <time>" ("<name>: <label> ..." with `withName`, for runs
/// whose labels alone would collide); a grey tile saying why when there is none.
GridTile runGridTile(const study::ReportRun& run, bool withName = false);

struct GridLayout {
  int columns = 1, rows = 1;
  int tileWidth = 0, tileHeight = 0;
  int titleHeight = 0, gap = 0;
  int width = 0, height = 0;  ///< of the whole image
};

/// Tiles of `width` pixels' grid: the fewest columns (largest tiles) whose
/// image stays at most maxHeight high; a tile's height fits the tallest
/// window (1.3 lx for the walls' glass) at the scale of the longest.
GridLayout runGridLayout(const std::vector<GridTile>& tiles, int width, int maxHeight);

/// Draws the grid on `context`, which must have the layout's size. Throws
/// std::invalid_argument without tiles or for a context of another size.
vtkSmartPointer<vtkImageData> renderRunGrid(OffscreenContext& context, const std::vector<GridTile>& tiles,
                                            const GridLayout& layout, const std::string& title,
                                            const MicroscopeOptions& options = {});

}  // namespace clogsim::render
