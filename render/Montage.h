#pragma once
// A montage: microscope frames of one window of the capillary at several
// times, tiled and each labelled with its time, like a lab's image series
// taken at one position. The tiles are laid out in the rows x columns that
// show the window largest; the window and its position are said in the title.
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

#include "DiscSet.h"
#include "MicroscopeView.h"

namespace clogsim::render {

class OffscreenContext;

struct MontageFrame {
  DiscSet discs;
  std::string label;  ///< e.g. "t = 1.5 h"
};

struct MontageOptions {
  MicroscopeOptions microscope;  ///< windowStart / windowLength choose the window
  std::string title;             ///< default: the window in a0 and um
};

/// Tiles: columns and rows for `frames` tiles of a window of `length` x `lx`
/// a0 in width x height pixels (below a title strip of titleHeight).
struct MontageLayout {
  int columns = 1, rows = 1;
  int tileWidth = 0, tileHeight = 0;
};
MontageLayout montageLayout(int frames, double length, double lx, int width, int height, int titleHeight,
                            int gap);

/// One run's micrograph in a comparison: drawn at the tile's size, and its label.
struct ComparisonTile {
  std::function<Micrograph(int width, int height)> draw;
  std::string label;
};

/// Runs beside each other: one tile per run, stacked (a capillary is a long
/// strip), each labelled at its top-left with its own scale bar, under
/// `title`. Throws std::invalid_argument without tiles.
/// The height of each of `tiles` tiles in a comparison picture `height` pixels high.
int comparisonTileHeight(int height, int tiles);
vtkSmartPointer<vtkImageData> renderComparison(OffscreenContext& context, const std::vector<ComparisonTile>& tiles,
                                               const std::string& title);

/// Throws std::invalid_argument without frames.
vtkSmartPointer<vtkImageData> renderMontage(OffscreenContext& context, double lx, double ly,
                                            const std::vector<MontageFrame>& frames,
                                            const MontageOptions& options);

}  // namespace clogsim::render
