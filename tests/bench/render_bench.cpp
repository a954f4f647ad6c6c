// Rendering speed: the robot camera (OsmesaCamera::capture_into) at 80x60, 160x120 and 320x240,
// each beside a bare OSMesa frame of the same meshes at the same size (its own context drawing
// into the OSMesa buffer, a minimal shader, one draw call, depth test and back-face culling like
// the camera, glReadPixels in RGBA), and the top-down figure. At the end, a table of
// camera / bare ratios (the camera's target: within 1.1x).
//
//   ./officebot_bench_render [--benchmark_filter=...] [--benchmark_min_time=0.5]
// Run it with LP_NUM_THREADS=0 (the render library sets it when unset) on an idle core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "officebot/render/bare_frame.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/render/png.hpp"
#include "officebot/render/top_down.hpp"
#include "officebot/world/office.hpp"

namespace {

using namespace officebot;

const world::OfficeModel& office() {
  static const world::OfficeModel model =
      world::load_office(std::filesystem::path(OFFICEBOT_SOURCE_DIR) / "assets/office/office.yaml");
  return model;
}

robot::CameraIntrinsics intrinsics(int width) {
  robot::CameraIntrinsics i;
  i.width = width;
  i.height = width * 3 / 4;
  return i;
}

// The bare baseline: render::BareFrame (raw OSMesa, one draw call of the same meshes).
class BareOsmesa {
 public:
  explicit BareOsmesa(int width) : frame_(office(), intrinsics(width), render::benchmark_view()) {}
  void frame() { frame_.frame(); }
  [[nodiscard]] const std::vector<std::uint8_t>& pixels() const { return frame_.pixels(); }

 private:
  render::BareFrame frame_;
};

void BM_BareOsmesa(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  BareOsmesa bare(width);
  for (int i = 0; i < 20; ++i) bare.frame();  // shader variants are compiled on first use
  for (auto _ : state) {
    bare.frame();
    benchmark::DoNotOptimize(bare.pixels().data());
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareOsmesa)->Arg(80)->Arg(160)->Arg(320)->Unit(benchmark::kMicrosecond);

void BM_Camera(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  static render::OsmesaCamera camera(office());
  const world::SceneState scene = camera.renderer().start_state();
  const auto pose = render::benchmark_view();
  const auto in = intrinsics(width);
  Image image;
  for (int i = 0; i < 20; ++i) camera.capture_into(scene, pose, in, image);
  for (auto _ : state) {
    camera.capture_into(scene, pose, in, image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Camera)->Arg(80)->Arg(160)->Arg(320)->Unit(benchmark::kMicrosecond);

// Through the port: a new Image each frame (what robot::CameraPort callers get).
void BM_CameraCapturePort(benchmark::State& state) {
  static render::OsmesaCamera camera(office());
  robot::CameraPort& port = camera;
  const world::SceneState scene = camera.renderer().start_state();
  const auto pose = render::benchmark_view();
  const auto in = intrinsics(160);
  for (auto _ : state) {
    Image image = port.capture(scene, pose, in);
    benchmark::DoNotOptimize(image.rgb.data());
  }
}
BENCHMARK(BM_CameraCapturePort)->Unit(benchmark::kMicrosecond);

// Two trajectories of 2,000 points each (an episode's worth at one point per step).
std::vector<render::Trajectory> episode_trajectories() {
  std::vector<render::Trajectory> out(2);
  out[0].label = "room 2 -> room 1";
  out[0].colour = {0.8f, 0.1f, 0.45f};
  out[1].label = "room 4 -> room 3";
  out[1].colour = {0.1f, 0.35f, 0.8f};
  for (int i = 0; i < 2000; ++i) {
    const double t = i / 1999.0;
    out[0].points.emplace_back(1.2 - 0.8 * t, 0.6 + 0.35 * std::sin(M_PI * t) + 0.005 * std::sin(40 * t));
    out[1].points.emplace_back(1.3 - 0.9 * t, 0.6 - 0.35 * std::sin(M_PI * t) + 0.005 * std::cos(40 * t));
  }
  return out;
}

void BM_TopDownFigure(benchmark::State& state) {
  static render::TopDownFigure figure(office());
  const auto trajectories = episode_trajectories();
  for (auto _ : state) {
    Image image = figure.render(trajectories, "Fig. 4");
    benchmark::DoNotOptimize(image.rgb.data());
  }
}
BENCHMARK(BM_TopDownFigure)->Unit(benchmark::kMillisecond);

void BM_TopDownFigureToPng(benchmark::State& state) {
  static render::TopDownFigure figure(office());
  const auto trajectories = episode_trajectories();
  const auto path = std::filesystem::temp_directory_path() / "officebot-bench-top-down.png";
  for (auto _ : state) render::write_png(figure.render(trajectories, "Fig. 4"), path);
  std::filesystem::remove(path);
}
BENCHMARK(BM_TopDownFigureToPng)->Unit(benchmark::kMillisecond);

// Console output as usual; the fastest repetition of each benchmark (real and CPU time per
// iteration) kept for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  struct Times {
    double real = 1e30, cpu = 1e30;
  };
  std::map<std::string, Times> best;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.iterations <= 0) continue;
      Times& t = best[run.run_name.str()];
      t.real = std::min(t.real, run.real_accumulated_time / static_cast<double>(run.iterations));
      t.cpu = std::min(t.cpu, run.cpu_accumulated_time / static_cast<double>(run.iterations));
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  // CPU time is the thread's own (all rasterising happens in it with LP_NUM_THREADS=0), so it
  // holds up on a shared machine; real time includes waiting for a core.
  std::printf("\nCamera vs bare OSMesa (fastest repetition; --benchmark_repetitions=5 on a busy machine)\n");
  std::printf("%-9s %11s %11s %7s   %11s %11s %7s\n", "size", "camera cpu", "bare cpu", "ratio", "camera real",
              "bare real", "ratio");
  for (int w : {80, 160, 320}) {
    const auto c = reporter.best.find("BM_Camera/" + std::to_string(w));
    const auto b = reporter.best.find("BM_BareOsmesa/" + std::to_string(w));
    if (c == reporter.best.end() || b == reporter.best.end()) continue;
    std::printf("%4dx%-4d %9.1fus %9.1fus %7.3f   %9.1fus %9.1fus %7.3f\n", w, w * 3 / 4, c->second.cpu * 1e6,
                b->second.cpu * 1e6, c->second.cpu / b->second.cpu, c->second.real * 1e6, b->second.real * 1e6,
                c->second.real / b->second.real);
  }
  benchmark::Shutdown();
  return 0;
}
