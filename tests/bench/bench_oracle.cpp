// The path oracle (engine/world/src/oracle.cpp) on the built-in office: building its grid once per
// office and door state, and one delivery's query (start -> departure place -> destination place).
#include <benchmark/benchmark.h>

#include "officebot/world/oracle.hpp"
#include "support/paths.hpp"

namespace {

using officebot::world::OfficeModel;
using officebot::world::Oracle;

const OfficeModel& office() {
  static const OfficeModel o = officebot::world::load_office(officebot::test::asset("office/office.yaml"));
  return o;
}

void BM_OracleBuild(benchmark::State& state) {
  officebot::world::OracleConfig c;
  c.cell = static_cast<double>(state.range(0)) * 1e-3;
  for (auto _ : state) {
    Oracle oracle(office(), c);
    benchmark::DoNotOptimize(oracle.free_cells());
  }
  state.SetLabel(std::to_string(state.range(0)) + " mm cells");
}
BENCHMARK(BM_OracleBuild)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

// Corridor start -> place2 -> place1 (the longest-but-one delivery, 3.02 m).
void BM_OracleDeliveryQuery(benchmark::State& state) {
  const Oracle oracle(office());
  for (auto _ : state) {
    const auto path = oracle.shortest_path({{0.10, 0.60}, {1.44, 1.07}, {0.18, 1.06}});
    benchmark::DoNotOptimize(path.length_m);
  }
}
BENCHMARK(BM_OracleDeliveryQuery)->Unit(benchmark::kMillisecond);

}  // namespace
