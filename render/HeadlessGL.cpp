// The one place that knows how VTK is made to render with no X server.
//
// Why this file exists
// --------------------
// The VTK we build against (Debian's ParaView 5.11, VTK 9.2) was configured
// with X only (VTK_USE_X; no VTK_OPENGL_HAS_OSMESA, no EGL). Its
// vtkGenericOpenGLRenderWindow renders into whatever OpenGL context is
// current, so we make an OSMesa context current and VTK draws into it.
//
// Two things stand in the way, and both are handled by how symbols resolve:
//
// 1. VTK initialises OpenGL through the system GLEW (libGLEW.so.2.2), and
//    GLEW's glewInit() on a GLX build does, in order:
//      glXGetProcAddressARB("glGetString"), ... for every GL entry point,
//      glXGetProcAddressARB("glXGetCurrentDisplay") then calls it and gives
//        up with "GLX display is NULL" if it returns null,
//      glXQueryVersion(display, ...) and glXGetClientString(display, ...).
//    With no X server the real GLX answers nothing and VTK stops with
//    "GLEW could not be initialized". So this file defines those four GLX
//    functions itself and answers for the OSMesa context: entry points come
//    from OSMesaGetProcAddress, the display is a dummy non-null pointer that
//    only our own glXQueryVersion / glXGetClientString ever receive, the
//    version is GLX 1.4 and the extension list is empty.
//    For GLEW (a shared library) to see our definitions they must be in the
//    executable's dynamic symbol table, which is searched before any shared
//    library's: render/CMakeLists.txt adds the linker option
//    --export-dynamic-symbol for each of them to every program that links
//    clogsim_render (GNU ld would export them anyway when it meets libGLEW's
//    references at link time; the option makes sure).
//
// 2. VTK also calls the OpenGL 1.x functions (glClear, glViewport,
//    glReadPixels, ...) directly; they are bound to libOpenGL.so.0, glvnd's
//    dispatcher, which does nothing without a GLX or EGL context. libOSMesa
//    exports the same names, so linking libOSMesa into the executable ahead
//    of the GL libraries (they only come in as dependencies of VTK and GLEW)
//    makes the dynamic linker bind those calls to OSMesa.
//
// Both bindings are checked at run time by checkSymbolBinding() below, so a
// wrong link line fails with a message instead of producing black frames.
//
// The VTK headers come first: GL/glx.h drags in Xlib.h, whose macros (None,
// Bool, Status, ...) must not leak into them.
#include "HeadlessGL.h"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextRenderer.h>

#include <cstring>
#include <stdexcept>
#include <string>
// After osmesa.h: declares the four functions below with C linkage, so a
// signature that drifted from the real GLX one would not compile.
#include <GL/glx.h>

// ---- the GLX answers (see point 1 above) --------------------------------------
namespace {
// Never dereferenced: GLEW only hands it back to the two functions below.
char dummyDisplay;
constexpr const char* kGlxVendor = "clogsim OSMesa shim";
constexpr const char* kGlxVersion = "1.4";
}  // namespace

extern "C" {

Display* glXGetCurrentDisplay(void) { return reinterpret_cast<Display*>(&dummyDisplay); }

Bool glXQueryVersion(Display*, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return True;
}

const char* glXGetClientString(Display*, int name) {
  switch (name) {
    case GLX_VENDOR:
      return kGlxVendor;
    case GLX_VERSION:
      return kGlxVersion;
    default:  // GLX_EXTENSIONS: none
      return "";
  }
}

__GLXextFuncPtr glXGetProcAddressARB(const GLubyte* procName) {
  const char* name = reinterpret_cast<const char*>(procName);
  if (!name) return nullptr;
  if (std::strncmp(name, "glX", 3) == 0) {
    // GLEW fetches glXGetCurrentDisplay this way; every other GLX entry point
    // is reported missing, which GLEW takes as "that GLX version or extension
    // is unavailable" and VTK never needs.
    if (std::strcmp(name, "glXGetCurrentDisplay") == 0)
      return reinterpret_cast<__GLXextFuncPtr>(&glXGetCurrentDisplay);
    if (std::strcmp(name, "glXQueryVersion") == 0) return reinterpret_cast<__GLXextFuncPtr>(&glXQueryVersion);
    if (std::strcmp(name, "glXGetClientString") == 0)
      return reinterpret_cast<__GLXextFuncPtr>(&glXGetClientString);
    if (std::strcmp(name, "glXGetProcAddressARB") == 0)
      return reinterpret_cast<__GLXextFuncPtr>(&glXGetProcAddressARB);
    return nullptr;
  }
  return reinterpret_cast<__GLXextFuncPtr>(OSMesaGetProcAddress(name));
}

}  // extern "C"

namespace clogsim::render {
namespace {

std::string sharedObjectOf(void* address) {
  Dl_info info{};
  if (!address || dladdr(address, &info) == 0 || !info.dli_fname) return "(nowhere)";
  return info.dli_fname;
}

// Point 1 and 2 above, checked the way the dynamic linker resolves them for
// GLEW and VTK: a lookup from the global scope.
void checkSymbolBinding() {
  void* procAddress = dlsym(RTLD_DEFAULT, "glXGetProcAddressARB");
  if (procAddress != reinterpret_cast<void*>(&glXGetProcAddressARB)) {
    throw std::runtime_error(
        "headless rendering: GLEW would call glXGetProcAddressARB from " + sharedObjectOf(procAddress) +
        ", not clogsim's OSMesa answer; link the program with clogsim_render's link options "
        "(-Wl,--export-dynamic-symbol=glX...) so the executable exports it");
  }
  void* glClearAddress = dlsym(RTLD_DEFAULT, "glClear");
  const std::string from = sharedObjectOf(glClearAddress);
  if (from.find("OSMesa") == std::string::npos) {
    throw std::runtime_error("headless rendering: plain gl* calls resolve to " + from +
                             ", not libOSMesa; link libOSMesa before the VTK and GL libraries");
  }
}

std::string glString(GLenum name) {
  using GetString = const GLubyte* (*)(GLenum);
  auto getString = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
  const GLubyte* s = getString ? getString(name) : nullptr;
  return s ? reinterpret_cast<const char*>(s) : "";
}

OSMesaContext osmesa(void* context) { return static_cast<OSMesaContext>(context); }

}  // namespace

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("OffscreenContext: size must be positive, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  }
  checkSymbolBinding();
  // VTK 9 needs OpenGL 3.2 core; llvmpipe gives the newest core version it has
  // (4.5 with Mesa 22) when asked for at least 3.2.
  // clang-format off
  const int attributes[] = {
      OSMESA_FORMAT, OSMESA_RGBA,
      OSMESA_DEPTH_BITS, 24,
      OSMESA_STENCIL_BITS, 8,
      OSMESA_ACCUM_BITS, 0,
      OSMESA_PROFILE, OSMESA_CORE_PROFILE,
      OSMESA_CONTEXT_MAJOR_VERSION, 3,
      OSMESA_CONTEXT_MINOR_VERSION, 2,
      0};
  // clang-format on
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) throw std::runtime_error("OSMesa could not create an OpenGL 3.2 core context");
  context_ = context;
  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  makeCurrent();
  glVersion_ = glString(GL_VERSION);
  glRenderer_ = glString(GL_RENDERER);
}

OffscreenContext::~OffscreenContext() {
  if (context_) OSMesaDestroyContext(osmesa(context_));
}

void OffscreenContext::makeCurrent() {
  if (isCurrent()) return;
  if (!OSMesaMakeCurrent(osmesa(context_), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

bool OffscreenContext::isCurrent() const { return OSMesaGetCurrentContext() == osmesa(context_); }

// ---- the VTK window -------------------------------------------------------------
namespace {

// vtkGenericOpenGLRenderWindow asks its owner, through events, to make the
// context current and whether it is; the client data is the OffscreenContext.
void onMakeCurrent(vtkObject*, unsigned long, void* clientData, void*) {
  static_cast<OffscreenContext*>(clientData)->makeCurrent();
}
void onIsCurrent(vtkObject*, unsigned long, void* clientData, void* callData) {
  *static_cast<bool*>(callData) = static_cast<OffscreenContext*>(clientData)->isCurrent();
}
// Errors raised while VTK initialises OpenGL are collected here and rethrown.
void onError(vtkObject*, unsigned long, void* clientData, void* callData) {
  auto* errors = static_cast<std::string*>(clientData);
  if (!errors->empty()) *errors += "; ";
  *errors += callData ? static_cast<const char*>(callData) : "unknown VTK error";
}

}  // namespace

vtkSmartPointer<vtkGenericOpenGLRenderWindow> makeRenderWindow(OffscreenContext& context) {
  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window->SetSize(context.width(), context.height());
  // Never try to show anything: VTK keeps rendering into its own framebuffer
  // object and we read the pixels back from there.
  window->SetOffScreenRendering(true);
  window->SetMultiSamples(0);  // keeps frames identical run to run; anti-alias in the scene if wanted

  auto addCallback = [&](unsigned long event, void (*fn)(vtkObject*, unsigned long, void*, void*),
                         void* clientData) {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(fn);
    command->SetClientData(clientData);
    window->AddObserver(event, command);
  };
  addCallback(vtkCommand::WindowMakeCurrentEvent, &onMakeCurrent, &context);
  addCallback(vtkCommand::WindowIsCurrentEvent, &onIsCurrent, &context);
  window->SetSupportsOpenGL(true);
  window->SetIsDirect(true);
  window->SetReadyForRendering(true);

  std::string errors;
  vtkNew<vtkCallbackCommand> errorCommand;
  errorCommand->SetCallback(&onError);
  errorCommand->SetClientData(&errors);
  const unsigned long errorTag = window->AddObserver(vtkCommand::ErrorEvent, errorCommand);

  context.makeCurrent();
  window->InitializeFromCurrentContext();  // runs glewInit() and VTK's OpenGL checks
  window->RemoveObserver(errorTag);

  int major = 0, minor = 0;
  window->GetOpenGLVersion(major, minor);  // reports 2.0 unless initialisation succeeded
  if (!errors.empty() || major * 10 + minor < 32) {
    throw std::runtime_error("VTK could not initialise OpenGL on the OSMesa context (" + context.glVersion() +
                             "): " + (errors.empty() ? "version below 3.2" : errors));
  }
  // Without vtk_module_autoinit (render/CMakeLists.txt) vtkRenderer::New()
  // gives a base class that draws nothing, and text needs FreeType's override:
  // both fail silently as black or text-less frames, so check them here.
  if (!vtkSmartPointer<vtkRenderer>::New()->IsA("vtkOpenGLRenderer") || !vtkTextRenderer::GetInstance()) {
    throw std::runtime_error(
        "VTK's OpenGL2 and FreeType object factories are not registered: compile the sources that "
        "include VTK headers with vtk_module_autoinit (see render/CMakeLists.txt)");
  }
  return window;
}

}  // namespace clogsim::render
