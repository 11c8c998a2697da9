// headless_demo: renders the demo scene with no X server and writes a PNG.
//   headless_demo [output.png] [frames]
// Writes the first frame, and prints the OpenGL driver and timings: setting
// up, the first frame (shader compilation), and the mean over `frames` of a
// redraw and of a changed scene, each read back into memory.
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "DemoScene.h"
#include "HeadlessGL.h"
#include "ImageIO.h"

using namespace clogsim::render;

int main(int argc, char** argv) {
  const std::string output = argc > 1 ? argv[1] : "headless_demo.png";
  const int frames = argc > 2 ? std::atoi(argv[2]) : 10;
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  try {
    const auto t0 = Clock::now();
    OffscreenContext context(1280, 720);
    auto window = makeRenderWindow(context);
    const auto t1 = Clock::now();
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    DemoScene scene = DemoScene::example();
    const double aspect = 1280.0 / 720.0;
    buildDemoScene(renderer, scene, aspect);
    window->Render();  // the first frame also compiles the shaders
    auto image = captureImage(window);
    const auto t2 = Clock::now();

    // The same scene drawn again and read back (llvmpipe rasterises lazily,
    // so a frame is only finished once its pixels are read).
    for (int i = 0; i < frames; ++i) {
      window->Render();
      captureImage(window);
    }
    const auto t3 = Clock::now();
    // A new scene every frame (discs moved, caption changed), as in a movie.
    for (int i = 0; i < frames; ++i) {
      DemoScene next = scene;
      for (DemoDisc& d : next.discs) d.x += 0.1 * (i + 1);
      next.caption = "frame " + std::to_string(i + 1);
      renderer->RemoveAllViewProps();
      buildDemoScene(renderer, next, aspect);
      window->Render();
      captureImage(window);
    }
    const auto t4 = Clock::now();
    writePng(image, output);  // the first frame
    const auto t5 = Clock::now();

    std::printf("OpenGL: %s (%s)\n", context.glVersion().c_str(), context.glRenderer().c_str());
    std::printf("context + window:        %.3f s\n", seconds(t0, t1));
    std::printf("first frame + read back: %.3f s\n", seconds(t1, t2));
    if (frames > 0) {
      std::printf("redraw + read back:      %.4f s (mean of %d)\n", seconds(t2, t3) / frames, frames);
      std::printf("new scene + read back:   %.4f s (mean of %d)\n", seconds(t3, t4) / frames, frames);
    }
    std::printf("PNG write:               %.4f s\nwrote %s\n", seconds(t4, t5), output.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "headless_demo: %s\n", e.what());
    return 1;
  }
}
