#include "ImageIO.h"

#include <vtkImageData.h>
#include <vtkImageExtractComponents.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <filesystem>

#include "core/Files.h"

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
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (writer->GetErrorCode() != 0 || !bytes || bytes->GetNumberOfValues() == 0) {
    throw IoError("cannot encode PNG for '" + path + "'");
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
  if (!std::filesystem::is_regular_file(path)) throw IoError("cannot read PNG '" + path + "': no such file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) throw IoError("'" + path + "' is not a PNG file");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* read = reader->GetOutput();
  const int components = read->GetNumberOfScalarComponents();
  if (reader->GetErrorCode() != 0 || read->GetScalarType() != VTK_UNSIGNED_CHAR || components < 3) {
    throw IoError("'" + path + "' is not an 8-bit RGB or RGBA PNG");
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  if (components == 3) {
    image->DeepCopy(read);
  } else {
    vtkNew<vtkImageExtractComponents> rgb;
    rgb->SetInputData(read);
    rgb->SetComponents(0, 1, 2);
    rgb->Update();
    image->DeepCopy(rgb->GetOutput());
  }
  return image;
}

}  // namespace clogsim::render
