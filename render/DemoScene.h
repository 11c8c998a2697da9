#pragma once
// A small fixed scene that exercises everything the movies will need: a
// channel (two grey wall bars), colloids as discs coloured by a value through
// a lookup table, a scalar bar and a text caption. It proves the headless
// path (HeadlessGL) and is the subject of the render tests.
//
// World units are SRD cell sizes (a0); the channel runs along x from 0 to
// channelLength with its walls' inner faces at y = +-channelWidth/2.
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkLookupTable;
class vtkRenderer;

namespace clogsim::render {

class OffscreenContext;

struct DemoDisc {
  double x = 0.0, y = 0.0;  ///< centre, a0
  double radius = 1.0;      ///< a0
  double value = 0.0;       ///< coloured through the lookup table
};

struct DemoScene {
  double channelLength = 100.0;  ///< a0
  double channelWidth = 20.0;    ///< a0, between the walls' inner faces
  double wallThickness = 2.0;    ///< a0
  double valueMin = 0.0, valueMax = 1.0;
  std::string valueTitle = "speed";
  std::string caption = "clogsim headless render";
  std::vector<DemoDisc> discs;

  /// Five discs of different sizes and values along the channel.
  static DemoScene example();
};

/// The blue-to-red table the scene colours values with.
vtkSmartPointer<vtkLookupTable> makeValueLookupTable(const DemoScene& scene);

/// The 8-bit RGB colour a disc of `value` is drawn with (discs are unlit).
std::array<unsigned char, 3> discColour(const DemoScene& scene, double value);

/// Adds the scene's props to `renderer` and points its camera at the channel
/// for a viewport of aspect ratio `aspect` (width / height).
void buildDemoScene(vtkRenderer* renderer, const DemoScene& scene, double aspect);

struct DemoFrame {
  vtkSmartPointer<vtkImageData> image;            ///< RGB, the context's size
  std::vector<std::array<double, 2>> discPixels;  ///< each disc's centre in image pixels (x right, y up)
  double pixelsPerUnit = 0.0;                     ///< image pixels per a0
};

/// Renders the scene once in a new window on `context` and reads it back.
DemoFrame renderDemoScene(OffscreenContext& context, const DemoScene& scene);

}  // namespace clogsim::render
