#pragma once
// Frames as images: read back a rendered window, write and read PNG files.
// Images are vtkImageData of unsigned char RGB, row 0 at the bottom (VTK's
// convention; PNG files are written top row first as usual).
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <string>

class vtkRenderWindow;

namespace clogsim::render {

/// The pixels of the last frame rendered in `window` (RGB, a detached copy).
/// Does not render: call window->Render() first.
vtkSmartPointer<vtkImageData> captureImage(vtkRenderWindow* window);

/// Writes `image` to `path` as PNG, atomically (a temporary name, then a
/// rename), with the program and revision in a "Software" text chunk.
/// Throws clogsim::IoError.
void writePng(vtkImageData* image, const std::string& path);

/// A new w x h RGB image, every channel of every pixel set to `grey`.
vtkSmartPointer<vtkImageData> filledImage(int w, int h, unsigned char grey);

/// Reads an 8-bit PNG file as RGB (grey and palette images expanded, an alpha
/// channel dropped), checked first as PngFile.h says. Throws clogsim::IoError
/// naming the file for anything unreadable, damaged or too large.
vtkSmartPointer<vtkImageData> readPng(const std::string& path);

}  // namespace clogsim::render
