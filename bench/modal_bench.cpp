// Assembly plus the laboratory eigen-solution of SCOLE, default mesh and finer meshes.
// Run: build/bench/scole_bench  (results and machine in docs/performance.md)
#include <benchmark/benchmark.h>

#include "scole/model/modes.hpp"
#include "scole/model/statics.hpp"
#include "scole/sim/scenario.hpp"

namespace {

const scole::sim::Scenario& Lab() {
  static const scole::sim::Scenario s =
      scole::sim::LoadScenario(std::string(SCOLE_SOURCE_DIR) + "/data/configs/scole-lab.yaml");
  return s;
}

// Build (mesh, matrices, B placement) + statics + linearisation + 24 lowest modes.
void BM_LabModes(benchmark::State& state) {
  scole::model::ModelSpec spec = Lab().model;
  spec.refinement = static_cast<int>(state.range(0));
  int dof = 0;
  for (auto _ : state) {
    const auto sc = scole::model::Spacecraft::Build(spec, {true, Lab().environment.gravity});
    const auto eq = scole::model::SolveGravityEquilibrium(sc, Lab().environment.gravity);
    const auto modes = scole::model::ComputeModes(sc, scole::model::LinearizedStiffness(sc, eq), 24);
    benchmark::DoNotOptimize(modes.eigenvalues.data());
    dof = sc.num_hybrid();
  }
  state.counters["dof"] = dof;
}
BENCHMARK(BM_LabModes)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

void BM_SpaceModes(benchmark::State& state) {
  scole::model::ModelSpec spec = Lab().model;
  spec.refinement = static_cast<int>(state.range(0));
  int dof = 0;
  for (auto _ : state) {
    const auto sc = scole::model::Spacecraft::Build(spec, {false, 0.0});
    const auto modes = scole::model::ComputeModes(sc, sc.K_elastic(), 20);
    benchmark::DoNotOptimize(modes.eigenvalues.data());
    dof = sc.num_hybrid();
  }
  state.counters["dof"] = dof;
}
BENCHMARK(BM_SpaceModes)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
