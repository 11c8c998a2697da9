#include "RenderBench.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include <chrono>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>

#include "DepositKymograph.h"
#include "FlowView.h"
#include "MicroscopeView.h"
#include "Montage.h"
#include "ImageIO.h"
#include "HeadlessGL.h"
#include "LinePlot.h"
#include "RunPlots.h"
#include "core/Files.h"
#include "core/StopSignal.h"

namespace clogsim::render {
namespace {

using Clock = std::chrono::steady_clock;

// Mean frames per second of `frame(i)` over n calls, after one untimed call.
double framesPerSecond(int n, const std::function<void(int)>& frame) {
  frame(-1);
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    StopSignal::checkStop("the render benchmark");
    frame(i);
  }
  return n / std::chrono::duration<double>(Clock::now() - t0).count();
}

FlowField capillaryField(int step) {
  FlowField f;
  f.nx = 450;
  f.ny = 75;
  f.values.resize(static_cast<std::size_t>(f.nx) * f.ny);
  for (int j = 0; j < f.ny; ++j) {
    const double s = (j + 0.5) / f.ny;
    for (int i = 0; i < f.nx; ++i) {
      const double wobble = 0.1 * std::sin(0.05 * i + 0.3 * step + 0.2 * j);
      f.values[static_cast<std::size_t>(i) + static_cast<std::size_t>(f.nx) * j] = 0.8 * s * (1 - s) * (1 + wobble);
    }
  }
  return f;
}

// 191 discs of radius 1.5 (4 % of 450 x 75), deterministic: a row on each
// wall over the first third, mounds on it, the rest free in the stream.
DiscSet capillaryDiscs(int step) {
  DiscSet d;
  const double r = 1.5;
  int n = 0;
  for (double y = 4.0; y < 150.0; y += 3.1, ++n) {
    d.add(r, y, r, DiscState::OnWall);
    d.add(75.0 - r, y + 1.5, r, DiscState::OnWall);
    if (n % 5 < 3) d.add(r + 2.7, y + 1.5, r, DiscState::Deposit);
  }
  std::uint64_t z = 12345;
  auto next = [&z] {  // a small LCG: the same scene every time
    z = z * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(z >> 11) / 9007199254740992.0;
  };
  while (d.size() < 191) {
    const double x = 6.0 + 63.0 * next(), y = 450.0 * next();
    d.add(x, std::fmod(y + 0.8 * step, 450.0), r, DiscState::Free);
  }
  return d;
}

CoverageHistory capillaryCoverage() {
  CoverageHistory h;
  h.length = 450.0;
  for (int k = 0; k < 100; ++k) {
    h.times.push_back(1000.0 * k);
    for (int w = 0; w < 2; ++w) {
      std::vector<double> row;
      for (int s = 0; s < 90; ++s) row.push_back(std::min(1.0, k / 100.0 * std::exp(-s / (30.0 + 10 * w))));
      h.wall[w].push_back(row);
    }
  }
  return h;
}

CsvTable profileTable() {
  std::ostringstream csv;
  csv << "# x: a0; vy, vx, *_fit, *_analytic: a0/t0; density: particles per a0^2\n"
         "x,vy,vx,density,vy_fit,vy_analytic\n";
  for (int i = 0; i < 75; ++i) {
    const double x = i + 0.5, p = x * (75 - x) / (75.0 * 75.0) * 0.8;
    csv << x << ',' << p * (1 + 0.01 * std::sin(i)) << ",0,5," << p * 1.01 << ',' << p << '\n';
  }
  return CsvTable::parse(csv.str(), "synthetic profile");
}

CsvTable seriesTable() {
  std::ostringstream csv;
  csv << "# time: t0; mean_vx, mean_vy: a0/t0\nstep,time,mean_vx,mean_vy\n";
  for (int i = 0; i < 120; ++i) csv << i * 500 << ',' << i * 50 << ",0," << 0.13 * (1 - std::exp(-i / 30.0)) << '\n';
  return CsvTable::parse(csv.str(), "synthetic time series");
}

void save(const RenderBenchOptions& o, vtkImageData* image, const std::string& name) {
  if (!o.saveDir.empty()) writePng(image, o.saveDir + "/" + name);
}

}  // namespace

int benchRender(const RenderBenchOptions& o) {
  if (!o.saveDir.empty()) prepareOutputDirectory(o.saveDir);
  OffscreenContext context(o.width, o.height);
  std::printf("render benchmark: %dx%d, %d frames per view, %s (%s)\n", o.width, o.height, o.frames,
              context.glRenderer().c_str(), context.glVersion().c_str());

  {
    FlowView view(context);
    vtkSmartPointer<vtkImageData> last;
    const double fps = framesPerSecond(o.frames, [&](int i) {
      last = view.render(capillaryField(i), "t = " + std::to_string(i) + " t0   k/k0 = 1.00");
    });
    std::printf("  flow view (450 x 75 cells, kept window)  %7.1f frames/s  (render + read back)\n", fps);
    vtkNew<vtkPNGWriter> png;
    png->WriteToMemoryOn();
    png->SetInputData(last);
    const double pngFps = framesPerSecond(o.frames, [&](int) {
      png->Modified();
      png->Write();
    });
    std::printf("  PNG encoding of a flow frame               %7.1f frames/s\n", pngFps);
    save(o, last, "bench_flow.png");
  }
  {
    FlowView view(context);
    vtkSmartPointer<vtkImageData> last;
    const double fps = framesPerSecond(o.frames, [&](int i) {
      last = view.render(capillaryField(i), capillaryDiscs(i), "t = " + std::to_string(i) + " t0   k/k0 = 1.00");
    });
    std::printf("  flow view with 191 discs (kept window)     %7.1f frames/s\n", fps);
    save(o, last, "bench_flow_discs.png");
  }
  {
    MicroscopeView view(context);
    vtkSmartPointer<vtkImageData> last;
    const double fps = framesPerSecond(o.frames, [&](int i) {
      last = view.render(75.0, 450.0, capillaryDiscs(i), "t = " + std::to_string(i) + " t0");
    });
    std::printf("  microscope view (191 discs, kept window)  %7.1f frames/s\n", fps);
    save(o, last, "bench_microscope.png");
  }
  {
    vtkSmartPointer<vtkImageData> last;
    const CoverageHistory history = capillaryCoverage();
    const double fps = framesPerSecond(o.frames, [&](int) { last = renderDepositKymograph(context, history); });
    std::printf("  deposit map, 2 x 90 x 100 (new window)     %7.1f frames/s\n", fps);
    save(o, last, "bench_deposits.png");
    std::vector<MontageFrame> frames;
    for (int k = 0; k < 4; ++k) frames.push_back({capillaryDiscs(40 * k), "t = " + std::to_string(40 * k) + " t0"});
    MontageOptions mo;
    mo.microscope.windowStart = 100.0;
    mo.microscope.windowLength = 100.0;
    const double montageFps =
        framesPerSecond(o.frames, [&](int) { last = renderMontage(context, 75.0, 450.0, frames, mo); });
    std::printf("  montage of 4 microscope tiles (new window) %7.1f frames/s\n", montageFps);
    save(o, last, "bench_montage.png");
  }
  const CsvTable profile = profileTable();
  vtkSmartPointer<vtkImageData> last;
  const double profileFps =
      framesPerSecond(o.frames, [&](int) { last = renderPlot(context, profilePlot(profile)); });
  save(o, last, "bench_profile.png");
  std::printf("  profile plot (new window per frame)        %7.1f frames/s\n", profileFps);
  const CsvTable series = seriesTable();
  SeriesPlotOptions so;
  so.y = {"mean_vy"};
  const double seriesFps =
      framesPerSecond(o.frames, [&](int) { last = renderPlot(context, seriesPlot(series, so)); });
  save(o, last, "bench_series.png");
  std::printf("  time-series plot (new window per frame)    %7.1f frames/s\n", seriesFps);
  return 0;
}

}  // namespace clogsim::render
