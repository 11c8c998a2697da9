#pragma once
// Rendering with VTK and no X server.
//
// Debian's VTK (the one inside ParaView 5.11) is built for X only: it has no
// OSMesa or EGL render window. vtkGenericOpenGLRenderWindow renders into
// whatever OpenGL context is current, so we create that context ourselves
// with OSMesa (Mesa's llvmpipe, a software rasteriser) and hand it to VTK.
// HeadlessGL.cpp also answers the four GLX queries that GLEW makes during
// VTK's start-up; read the comment there before changing the link line.
//
// Usage:
//   OffscreenContext context(1280, 720);   // must outlive every window on it
//   auto window = makeRenderWindow(context);
//   window->AddRenderer(renderer);
//   window->Render();
//
// One context is meant for one thread; windows made on it may be created and
// destroyed one after another. An executable that links this cannot also use
// real GLX (an on-screen X window) in the same process.
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkGenericOpenGLRenderWindow;

namespace clogsim::render {

/// An OSMesa OpenGL (3.2 core or newer) context drawing into a buffer it owns.
class OffscreenContext {
 public:
  /// Creates the context and makes it current. Throws std::runtime_error when
  /// OSMesa cannot give a core context or when the process is linked so that
  /// plain gl* calls or the GLX answers would not reach OSMesa.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  void makeCurrent();
  bool isCurrent() const;

  int width() const { return width_; }    ///< pixels
  int height() const { return height_; }  ///< pixels
  /// GL_VERSION and GL_RENDERER as the driver reports them, for logs and provenance.
  const std::string& glVersion() const { return glVersion_; }
  const std::string& glRenderer() const { return glRenderer_; }

 private:
  void* context_ = nullptr;            // OSMesaContext; kept opaque so osmesa.h stays out of headers
  std::vector<unsigned char> buffer_;  // RGBA, width x height, rows bottom-up
  int width_ = 0;
  int height_ = 0;
  std::string glVersion_;
  std::string glRenderer_;
};

/// A VTK render window of the context's size that renders into `context`
/// (which must outlive it). OpenGL is initialised here, so a failure shows
/// up as a std::runtime_error now rather than as a black frame later.
vtkSmartPointer<vtkGenericOpenGLRenderWindow> makeRenderWindow(OffscreenContext& context);

}  // namespace clogsim::render
