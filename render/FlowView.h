#pragma once
// The flow view: a 2-D field on the cell grid (solvent speed, say) as a
// colour map with a scalar bar, the capillary walls as grey bars above and
// below it, and a line of annotation (physical time, k/k0) given by the
// caller. The capillary is drawn horizontally, flow from left to right.
//
// The field is plain numbers so any producer can feed it (the averaged
// fields of the VTK output, a test's hand-made grid): FlowField holds
// nx x ny cell values, row by row. Sim axes map as: screen x = along the
// capillary (the simulation's y), screen y = across it (the simulation's x).
//
// Colloids (a DiscSet) are drawn on top as discs at their true radius,
// coloured by state (free, on the wall, in a deposit) with a legend under the
// capillary; discColour() gives the colours.
//
// A FlowView keeps its window and pipeline, so drawing one frame after
// another (a movie, the benchmark) only uploads the new values.
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;
class vtkLookupTable;
class vtkScalarBarActor;
class vtkTextActor;
class vtkPlaneSource;
class vtkPolyData;
class vtkActor;

#include "DiscSet.h"

namespace clogsim::render {

class OffscreenContext;
class StateLegend;

struct FlowField {
  int nx = 0;               ///< cells along the capillary (screen x)
  int ny = 0;               ///< cells across the capillary, wall to wall (screen y)
  double cellSize = 1.0;    ///< a0 per cell
  std::vector<double> values;  ///< nx * ny; values[i + nx * j] is column i, row j (row 0 at the lower wall)
  std::string quantity = "speed";
  std::string unit = "a0/t0";
};

struct FlowViewOptions {
  std::string colourMap = "viridis";  ///< one of colourMapNames()
  /// Colour range; NaN: the field's own minimum / maximum on every frame.
  double valueMin = std::numeric_limits<double>::quiet_NaN();
  double valueMax = std::numeric_limits<double>::quiet_NaN();
  double wallThickness = 3.0;  ///< a0, drawn
};

/// The colour of a disc of `state` in the flow view (RGB, 0-1): white for
/// free, orange on the wall, magenta in a deposit; clear of every colour map.
std::array<double, 3> discColour(DiscState state);

/// The colour maps FlowViewOptions::colourMap accepts.
std::vector<std::string> colourMapNames();

class FlowView {
 public:
  /// Throws std::invalid_argument for an unknown colour map.
  FlowView(OffscreenContext& context, const FlowViewOptions& options = {});
  ~FlowView();
  FlowView(const FlowView&) = delete;
  FlowView& operator=(const FlowView&) = delete;

  /// Draws `field` with `annotation` (e.g. "t = 12.5 s   k/k0 = 0.83") in the
  /// top-left corner and returns the frame (RGB, the context's size).
  /// Throws std::invalid_argument if values.size() != nx * ny or nx, ny < 1.
  vtkSmartPointer<vtkImageData> render(const FlowField& field, const std::string& annotation);
  /// The same with `discs` on top (positions in a0, simulation axes: x
  /// across, y along); an empty set draws no legend either.
  /// Throws std::invalid_argument for a malformed disc set.
  vtkSmartPointer<vtkImageData> render(const FlowField& field, const DiscSet& discs, const std::string& annotation);

 private:
  void frameCamera(const FlowField& field);
  void setDiscs(const DiscSet& discs, double length);

  OffscreenContext& context_;
  FlowViewOptions options_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkImageData> grid_;
  vtkSmartPointer<vtkLookupTable> table_;
  vtkSmartPointer<vtkScalarBarActor> bar_;
  vtkSmartPointer<vtkTextActor> text_;
  vtkSmartPointer<vtkTextActor> flowLabel_;  ///< "flow ->" under the lower wall
  std::vector<vtkSmartPointer<vtkPlaneSource>> walls_;
  vtkSmartPointer<vtkPolyData> discs_;         ///< one polygon per disc, coloured by state
  vtkSmartPointer<vtkActor> discActor_, discOutline_;
  std::unique_ptr<StateLegend> legend_;  ///< the disc colours, under the capillary
  int shownNx_ = -1, shownNy_ = -1;
  double shownCell_ = -1.0;
};

}  // namespace clogsim::render
