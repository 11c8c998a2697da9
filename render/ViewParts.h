#pragma once
// Pieces the run views have in common (the flow view and the 3-D perspective
// view): the colour maps as lookup tables, unlit actors, the scalar bar at the
// right-hand edge, the line of annotation at the top left, and the legend of
// the colloid states under the picture. Each looks the same in every view
// that uses it, so a frame of one view reads like a frame of the other.
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkActor;
class vtkActor2D;
class vtkAlgorithm;
class vtkDataSet;
class vtkLookupTable;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace clogsim::render {

class OffscreenContext;

/// A 256-entry table of colour map `name` (one of colourMapNames()); throws
/// std::invalid_argument naming the known maps for any other name.
vtkSmartPointer<vtkLookupTable> makeColourTable(const std::string& name);

/// Sets `table` to [valueMin, valueMax], each NaN bound taken from `values`
/// (their minimum / maximum); an empty range is widened to one unit.
void setTableRange(vtkLookupTable* table, const std::vector<double>& values, double valueMin,
                   double valueMax);

/// Draws `actor` in its own colours: no lighting.
void makeFlat(vtkActor* actor);

/// An actor drawing the output of `source` (a vtkPlaneSource, say), added to `renderer`.
vtkSmartPointer<vtkActor> addSourceActor(vtkRenderer* renderer, vtkAlgorithm* source);

/// An unlit actor of `data` coloured by its cell scalars through `table`
/// (at the table's range), added to `renderer`.
vtkSmartPointer<vtkActor> addCellMap(vtkRenderer* renderer, vtkDataSet* data, vtkLookupTable* table);

/// Font and line scale of a frame: 1 at 720 pixels high, never below 0.6.
double frameScale(const OffscreenContext& context);

/// The scalar bar of `table`, in the strip at the right-hand edge, added to `renderer`.
vtkSmartPointer<vtkScalarBarActor> addScalarBar(vtkRenderer* renderer, vtkLookupTable* table, double scale);

/// "speed\n(a0/t0)", the scalar bar's title of a quantity and its unit.
std::string barTitle(const std::string& quantity, const std::string& unit);

/// The annotation line at the top-left corner, added to `renderer` (empty until SetInput).
vtkSmartPointer<vtkTextActor> addAnnotation(vtkRenderer* renderer, double scale);

/// The colour of a colloid of simulator state `state` (0 free, 1 on a wall,
/// 2 in a deposit; anything else as free), 8-bit RGB: discColour()'s.
std::array<unsigned char, 3> stateColour(int state);

/// A label at a point of the scene (world coordinates, set by the caller),
/// "flow" beside the capillary, say; added to `renderer`.
vtkSmartPointer<vtkTextActor> addSceneLabel(vtkRenderer* renderer, const std::string& text, double scale);

/// A row of swatches and names of the three colloid states at the bottom of the frame.
class StateLegend {
 public:
  StateLegend(vtkRenderer* renderer, const OffscreenContext& context, double scale);
  void setVisible(bool visible);

 private:
  std::vector<vtkSmartPointer<vtkActor2D>> swatches_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
};

}  // namespace clogsim::render
