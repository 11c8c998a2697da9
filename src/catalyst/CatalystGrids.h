#pragma once
// VTK data objects over a channel's plain data (CatalystBackend.h), in the
// ParaView module: vtkImageData of cells for a CellImage, vtkUnstructuredGrid
// of VTK_VERTEX cells for Vertices. Arrays wrap clogsim's memory without
// copying (vtkAOSDataArrayTemplate for one column or interleaved tuples,
// vtkSOADataArrayTemplate for vectors kept as separate columns); VTK never
// frees it. The vertices' coordinates are the one copy (see the .cpp).
#include <vtkSmartPointer.h>

#include "catalyst/CatalystBackend.h"

class vtkDataObject;

namespace clogsim::catalyst {

vtkSmartPointer<vtkDataObject> makeGrid(const ChannelView& view);

}  // namespace clogsim::catalyst
