// Benchmarks of engine/world and engine/robot: Bullet steps, the 16 sensor rays, asset loading.
// Speed is measured here, never in tests. Part of officebot_bench (main in render_bench.cpp).
#include <benchmark/benchmark.h>

#include "officebot/robot/robot.hpp"

#ifndef OFFICEBOT_SOURCE_DIR
#error "OFFICEBOT_SOURCE_DIR must be defined"
#endif

namespace {

using namespace officebot;

const world::OfficeModel& office() {
  static const world::OfficeModel o = world::load_office(std::string(OFFICEBOT_SOURCE_DIR) + "/assets/office/office.yaml");
  return o;
}
const robot::RobotModel& khepera() {
  static const robot::RobotModel m = robot::load_robot(std::string(OFFICEBOT_SOURCE_DIR) + "/assets/robots/khepera2.yaml");
  return m;
}

// The robot circles in the corridor so that every step has contacts to test but none to resolve.
void BM_PhysicsStep(benchmark::State& state) {
  world::World w(office());
  robot::Robot r(khepera(), w, {0.8, 0.6, 0.0});
  r.set_wheels(6, 8);
  for (auto _ : state) {
    w.step();
    r.after_step();
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsStep);

void BM_IrRays8(benchmark::State& state) {
  world::World w(office());
  robot::Robot r(khepera(), w, {0.5, 0.52, 0.3});
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(r.read_ir(rng));
}
BENCHMARK(BM_IrRays8);

void BM_LightSensors8(benchmark::State& state) {
  world::World w(office());
  robot::Robot r(khepera(), w, {0.4, 1.0, 0.3});
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(r.read_light(rng));
}
BENCHMARK(BM_LightSensors8);

// The physics part of a control step: one 32 ms step (4 sub-steps) plus all 16 sensors.
void BM_StepWithSensors(benchmark::State& state) {
  world::World w(office());
  robot::Robot r(khepera(), w, {0.8, 0.6, 0.0});
  r.set_wheels(6, 8);
  Rng rng(1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(r.read_ir(rng));
    benchmark::DoNotOptimize(r.read_light(rng));
    w.step();
    r.after_step();
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepWithSensors);

void BM_LoadOffice(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(world::load_office(std::string(OFFICEBOT_SOURCE_DIR) + "/assets/office/office.yaml"));
  }
  state.SetLabel("assimp OBJ + YAML");
}
BENCHMARK(BM_LoadOffice)->Unit(benchmark::kMillisecond);

void BM_BuildWorld(benchmark::State& state) {
  for (auto _ : state) {
    world::World w(office());
    benchmark::DoNotOptimize(w.steps());
  }
}
BENCHMARK(BM_BuildWorld)->Unit(benchmark::kMicrosecond);

}  // namespace

