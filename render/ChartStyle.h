#pragma once
// Text and axis style shared by the VTK charts (line plots, deposit map):
// Arial, dark grey, no shadow; axis pens scaled with the image.
#include <vtkAxis.h>
#include <vtkPen.h>
#include <vtkTextProperty.h>

#include <string>

namespace clogsim::render {

inline void styleChartText(vtkTextProperty* p, int size, bool bold = false) {
  p->SetFontFamilyToArial();
  p->SetFontSize(size);
  p->SetColor(0.1, 0.1, 0.1);
  p->SetBold(bold);
  p->ItalicOff();
  p->ShadowOff();
}

/// Title and tick labels of `axis` at titleSize / labelSize points times `scale`.
inline void styleChartAxis(vtkAxis* axis, const std::string& title, double scale, int titleSize, int labelSize) {
  axis->SetTitle(title);
  styleChartText(axis->GetTitleProperties(), static_cast<int>(titleSize * scale));
  styleChartText(axis->GetLabelProperties(), static_cast<int>(labelSize * scale));
  axis->GetPen()->SetWidth(1.5f * static_cast<float>(scale));
}

}  // namespace clogsim::render
