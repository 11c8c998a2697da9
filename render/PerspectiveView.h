#pragma once
// The perspective view of a 3-D slot: the box seen from above one side of
// its inlet, looking down along the flow, so that the whole length recedes
// from the lower left to the upper right of the frame:
//   * its walls (those of the planes x = 0, Lx and z = 0, Lz that are walls)
//     as translucent grey panes, and the box's edges as lines;
//   * one layer of cells at constant z (mid-depth unless asked) coloured by a
//     cell quantity (the speed), with the flow view's colour maps and scalar
//     bar; it hides what lies under it;
//   * the cross-section (x-z plane) of the inlet's cells, y = 0, nearest the
//     viewer, in the same colours: the duct's profile;
//   * spheres at their centres and radii, coloured by state as the flow
//     view's discs, with the same legend;
//   * an arrow along the flow beside the box, and a line of annotation given
//     by the caller.
//
// The field is plain numbers (SpeedVolume) so tests can hand-make one. A
// PerspectiveView keeps its window and pipeline: the frames of a movie only
// upload new values.
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "DiscSet.h"
#include "SpeedVolume.h"

class vtkActor;
class vtkGenericOpenGLRenderWindow;
class vtkLookupTable;
class vtkOutlineSource;
class vtkPlaneSource;
class vtkPolyData;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace clogsim::render {

class OffscreenContext;
class StateLegend;

struct PerspectiveOptions {
  std::string colourMap = "viridis";  ///< one of colourMapNames()
  /// Colour range; NaN: the shown cells' own minimum / maximum on every frame.
  double valueMin = std::numeric_limits<double>::quiet_NaN();
  double valueMax = std::numeric_limits<double>::quiet_NaN();
  int sliceZ = -1;      ///< the layer of cells shown (z index; -1: mid-depth)
  bool section = true;  ///< the inlet's cross-section
  bool wallsX = true;   ///< x = 0 and x = Lx are walls (drawn)
  bool wallsZ = true;   ///< z = 0 and z = Lz are walls (drawn)
  double wallOpacity = 0.25;
};

class PerspectiveView {
 public:
  /// Throws std::invalid_argument for an unknown colour map.
  PerspectiveView(OffscreenContext& context, const PerspectiveOptions& options = {});
  ~PerspectiveView();
  PerspectiveView(const PerspectiveView&) = delete;
  PerspectiveView& operator=(const PerspectiveView&) = delete;

  /// Draws `field` and `spheres` (positions in a0; none: no legend either) with
  /// `annotation` at the top left; returns the frame (RGB, the context's size).
  /// Throws std::invalid_argument for a malformed field or sphere set, or a
  /// sliceZ outside the field's depth.
  vtkSmartPointer<vtkImageData> render(const SpeedVolume& field, const SphereSet& spheres,
                                       const std::string& annotation);

 private:
  void buildBox();
  void frameBox(const SpeedVolume& field);
  void setSlices(const SpeedVolume& field);
  void setSpheres(const SphereSet& spheres);
  void aimCamera(const double bounds[6]);

  OffscreenContext& context_;
  PerspectiveOptions options_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkLookupTable> table_;
  vtkSmartPointer<vtkImageData> layer_, section_;  ///< the z layer and the x-z cross-section
  vtkSmartPointer<vtkActor> sectionActor_;
  std::vector<vtkSmartPointer<vtkPlaneSource>> walls_;  ///< x = 0, x = Lx, z = 0, z = Lz
  vtkSmartPointer<vtkOutlineSource> edges_;
  vtkSmartPointer<vtkActor> arrow_;       ///< along the flow, beside the box
  vtkSmartPointer<vtkPolyData> centres_;  ///< the spheres' centres, radius and colour
  vtkSmartPointer<vtkActor> spheres_;
  vtkSmartPointer<vtkScalarBarActor> bar_;
  vtkSmartPointer<vtkTextActor> text_, flowLabel_;
  std::unique_ptr<StateLegend> legend_;
  int shownNx_ = -1, shownNy_ = -1, shownNz_ = -1;
  double shownCell_ = -1.0;
};

}  // namespace clogsim::render
