// The cost of --video (render/src/episode_video.cpp): one video frame (compose: camera panel, top-down
// panel with path and robot, text; encode) for each codec, the same with the top-down background
// rendered again (a door toggled every frame), and a step that writes no frame. (`officebot bench`,
// [video], gives H.264 against mp4v as process CPU time over an episode.)
//
//   ./officebot_bench_video [--benchmark_filter=...] [--benchmark_repetitions=5]
// Run it with LP_NUM_THREADS=0 (the render library sets it when unset) on an idle core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "officebot/render/episode_video.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/world/world.hpp"

namespace {

using namespace officebot;
namespace fs = std::filesystem;

struct Assets {
  world::OfficeModel office = world::load_office(fs::path(OFFICEBOT_SOURCE_DIR) / "assets/office/office.yaml");
  robot::RobotModel model = robot::load_robot(fs::path(OFFICEBOT_SOURCE_DIR) / "assets/robots/khepera2.yaml");
};

const Assets& assets() {
  static const Assets a;
  return a;
}

// 32 camera frames of a walk east along the corridor, turning a little: the encoder sees frames
// that change as an episode's do.
const std::vector<Image>& walk() {
  static const std::vector<Image> frames = [] {
    render::OsmesaCamera camera(assets().office);
    const world::SceneState scene = camera.renderer().start_state();
    std::vector<Image> out;
    for (int i = 0; i < 32; ++i) {
      const double heading = 0.3 * std::sin(i * 0.2);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      pose.translation() = Eigen::Vector3d(0.15 + 0.01 * i, 0.60, 0.03);
      out.push_back(camera.capture(scene, pose, assets().model.camera));
    }
    return out;
  }();
  return frames;
}

// range(0): 0 = .mp4 with mp4v (H.264 forbidden), 1 = .avi (MJPG), 2 = .mp4 with H.264 (avc1);
// range(1): 1 = toggle a door every frame. Wall time: x264 also encodes on threads of its own.
void BM_VideoFrame(benchmark::State& state) {
  const bool avi = state.range(0) == 1, toggle = state.range(1) == 1;
  world::World world(assets().office);
  const fs::path file = fs::temp_directory_path() / (avi ? "officebot-bench-video.avi" : "officebot-bench-video.mp4");
  render::VideoOptions o;
  o.every = 1;
  o.forbid = state.range(0) == 0 ? std::vector<std::string>{"avc1"} : std::vector<std::string>{};
  o.quiet = true;
  {
    render::EpisodeVideo video(world, assets().model, file, o);
    sim::DeliveryRecord r;
    r.subgoal = "go-to-room 2";
    r.module = "navigate";
    r.behaviour = "follow-corridor";
    r.why = "the task module delegates to navigate";
    long step = 0;
    for (auto _ : state) {
      ++step;
      if (toggle) world.set_door_open(0, step % 2 == 0);
      r.step = step;
      r.time = 0.032 * static_cast<double>(step);
      r.pose = {0.15 + 0.0002 * static_cast<double>(step % 5000), 0.60, 0.3 * std::sin(static_cast<double>(step) * 0.2)};
      r.frame = &walk()[static_cast<std::size_t>(step) % walk().size()];
      video.on_step(r);
    }
    video.finish();
  }
  fs::remove(file);
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VideoFrame)->ArgsProduct({{0, 1, 2}, {0, 1}})->ArgNames({"codec", "rerender"})->Unit(benchmark::kMillisecond);

// A step between frames: the path point and the events only.
void BM_VideoStepWithoutFrame(benchmark::State& state) {
  world::World world(assets().office);
  const fs::path file = fs::temp_directory_path() / "officebot-bench-video-skip.mp4";
  render::VideoOptions o;
  o.every = 1 << 30;
  {
    render::EpisodeVideo video(world, assets().model, file, o);
    sim::DeliveryRecord r;
    r.subgoal = "go-to-room 2";
    long step = 0;
    for (auto _ : state) {
      r.step = ++step;
      r.pose = {0.15 + 0.0002 * static_cast<double>(step % 5000), 0.60, 0.0};
      video.on_step(r);
    }
    r.last = true;
    video.on_step(r);
    video.finish();
  }
  fs::remove(file);
}
BENCHMARK(BM_VideoStepWithoutFrame)->Iterations(200000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
