#include "ImageIO.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstring>

#include "PngFile.h"
#include "core/Files.h"
#include "vtkio/VtkMessages.h"

namespace clogsim::render {

vtkSmartPointer<vtkImageData> captureImage(vtkRenderWindow* window) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();  // the frame just rendered, before any buffer swap
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

void writePng(vtkImageData* image, const std::string& path) {
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->AddText("Software", versionString().c_str());
  const vtkmessages::ErrorWatch vtkSays;
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (writer->GetErrorCode() != 0 || !bytes || bytes->GetNumberOfValues() == 0) {
    const std::string why = vtkSays.first();
    throw IoError("cannot encode PNG for '" + path + "'" + (why.empty() ? "" : ": " + why));
  }
  writeFileAtomic(path, std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                    static_cast<std::size_t>(bytes->GetNumberOfValues())));
}

vtkSmartPointer<vtkImageData> filledImage(int w, int h, unsigned char grey) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* px = static_cast<unsigned char*>(image->GetScalarPointer());
  std::fill(px, px + 3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h), grey);
  return image;
}

vtkSmartPointer<vtkImageData> readPng(const std::string& path) {
  const PngPixels px = decodePng(path, PngWanted::Rgb8);  // checked first, libpng's errors as IoError
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(px.width, px.height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(image->GetScalarPointer(), px.data.data(), px.data.size());
  return image;
}

}  // namespace clogsim::render
