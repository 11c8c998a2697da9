#include "catalyst/CatalystGrids.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSOADataArrayTemplate.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkTypeUInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

namespace clogsim::catalyst {
namespace {

// VTK takes non-const pointers for memory it does not own; a Catalyst
// pipeline reads its input and never writes it (filters make new outputs).
template <class T>
T* writable(const void* p) {
  return const_cast<T*>(static_cast<const T*>(p));
}

template <class T, class ArrayT>
vtkSmartPointer<vtkDataArray> wrapAs(const ArrayView& a) {
  const auto n = static_cast<vtkIdType>(a.count);
  if (a.components == 1 || a.interleaved) {
    auto array = vtkSmartPointer<ArrayT>::New();
    array->SetNumberOfComponents(a.components);
    array->SetArray(writable<T>(a.columns[0]), n * a.components, /*save=*/1);
    return array;
  }
  auto array = vtkSmartPointer<vtkSOADataArrayTemplate<T>>::New();
  array->SetNumberOfComponents(a.components);
  for (int k = 0; k < a.components; ++k) array->SetArray(k, writable<T>(a.columns[k]), n, true, /*save=*/true);
  return array;
}

vtkSmartPointer<vtkDataArray> wrap(const ArrayView& a) {
  vtkSmartPointer<vtkDataArray> array;
  switch (a.type) {
    case ArrayView::Type::Float64: array = wrapAs<double, vtkDoubleArray>(a); break;
    case ArrayView::Type::Int32: array = wrapAs<int, vtkIntArray>(a); break;
    case ArrayView::Type::UInt32: array = wrapAs<vtkTypeUInt32, vtkTypeUInt32Array>(a); break;
  }
  array->SetName(a.name.c_str());
  return array;
}

void addFieldData(vtkFieldData* fd, const std::vector<FieldValue>& values) {
  for (const FieldValue& v : values) {
    if (v.type == FieldValue::Type::String) {
      vtkNew<vtkStringArray> a;
      a->SetName(v.name.c_str());
      a->InsertNextValue(v.text);
      fd->AddArray(a);
    } else if (v.type == FieldValue::Type::Int64) {
      vtkNew<vtkTypeInt64Array> a;
      a->SetName(v.name.c_str());
      a->InsertNextValue(static_cast<vtkTypeInt64>(v.integer));
      fd->AddArray(a);
    } else {
      vtkNew<vtkDoubleArray> a;
      a->SetName(v.name.c_str());
      a->InsertNextValue(v.number);
      fd->AddArray(a);
    }
  }
}

void addArrays(vtkDataSetAttributes* attributes, const ChannelView& view) {
  for (const ArrayView& a : view.arrays) attributes->AddArray(wrap(a));
  if (!view.activeScalars.empty()) attributes->SetActiveScalars(view.activeScalars.c_str());
  if (!view.activeVectors.empty()) attributes->SetActiveVectors(view.activeVectors.c_str());
}

}  // namespace

vtkSmartPointer<vtkDataObject> makeGrid(const ChannelView& view) {
  if (view.kind == ChannelView::Kind::CellImage) {
    auto img = vtkSmartPointer<vtkImageData>::New();
    img->SetExtent(const_cast<int*>(view.extent));
    img->SetOrigin(0.0, 0.0, 0.0);
    img->SetSpacing(1.0, 1.0, 1.0);
    addArrays(img->GetCellData(), view);
    addFieldData(img->GetFieldData(), view.fieldData);
    return img;
  }
  const auto n = static_cast<vtkIdType>(view.pointCount);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  // The one copy: VTK's point filters (Glyph among them) take the raw xyz
  // pointer of the points, which a column-wise array would make VTK build
  // on every access (with a warning); a few hundred discs copy for nothing.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
    points->SetPoint(i, view.points[0][i], view.points[1][i], view.points[2][i]);
  grid->SetPoints(points);
  // One vertex per point: offsets 0..n, connectivity 0..n-1.
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(n);
  types->FillValue(VTK_VERTEX);
  grid->SetCells(types, cells);
  addArrays(grid->GetPointData(), view);
  addFieldData(grid->GetFieldData(), view.fieldData);
  return grid;
}

}  // namespace clogsim::catalyst
