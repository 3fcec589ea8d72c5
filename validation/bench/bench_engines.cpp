// Wall time per particle-step of each engine on the paper's scene (1000 grains
// + 200 plate grains), single-threaded, one velocity-Verlet step per iteration,
// starting from the prepared packing being driven at V_d. BM_step: frictionless
// grains (contact.mu = 0, the figures docs/performance.md records under that
// name); BM_step_friction: the default frictional model (mu = 0.5).
// Run: ./build/release/validation/bench/bench_engines --benchmark_min_time=2
// (--benchmark_filter=BM_rebuild_and_forces|BM_forces: the list build alone)
#include <benchmark/benchmark.h>

#include <map>

#include "granref/engine/cell_list_engine.hpp"
#include "granref/engine/reference_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/scene/stick_slip.hpp"
#include "granref/protocol/prepare.hpp"

using namespace granref;

namespace {
Params paper_params(double mu) {
  Params P;
  P.contact.mu = mu;
  return P;
}

const System& prepared_paper_scene(double mu = 0.0) {
  static std::map<double, System> prepared;
  auto it = prepared.find(mu);
  if (it != prepared.end()) return it->second;
  const System s = [mu] {
    const Params P = paper_params(mu);
    System sys = build_stick_slip(P);
    CellListEngine engine(engine_config_for(P));
    prepare_packing(sys, engine, P);
    start_drive(sys, engine, P);
    return sys;
  }();
  return prepared.emplace(mu, s).first->second;
}

template <class E>
void step_benchmark(benchmark::State& state, double mu) {
  const Params P = paper_params(mu);
  System s = prepared_paper_scene(mu);
  E engine(engine_config_for(P));
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  evaluate_forces(s, engine);
  for (auto _ : state) velocity_verlet_step(s, engine, cfg);
  const double particle_steps = double(state.iterations()) * double(s.p.size());
  state.counters["particles"] = double(s.p.size());
  // seconds per particle-step (printed with an SI prefix, e.g. 45n = 45 ns)
  state.counters["time_per_particle_step"] =
      benchmark::Counter(particle_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
template <class E>
void BM_step(benchmark::State& state) { step_benchmark<E>(state, 0.0); }
template <class E>
void BM_step_friction(benchmark::State& state) { step_benchmark<E>(state, 0.5); }

// One build of the cell list (binning, candidate pairs in canonical order)
// plus the force evaluation that follows it, on the same scene; BM_forces is
// that evaluation alone, so a build costs the difference. Argument: the skin
// in hundredths of d.
EngineConfig config_with_skin(const benchmark::State& state) {
  EngineConfig c = engine_config_for(paper_params(0.0));
  c.skin = 0.01 * double(state.range(0));
  return c;
}
void BM_rebuild_and_forces(benchmark::State& state) {
  System s = prepared_paper_scene();
  CellListEngine engine(config_with_skin(state));
  for (auto _ : state) {
    engine.invalidate();
    benchmark::DoNotOptimize(engine.compute_forces(s.p));
  }
}
void BM_forces(benchmark::State& state) {
  System s = prepared_paper_scene();
  CellListEngine engine(config_with_skin(state));
  for (auto _ : state) benchmark::DoNotOptimize(engine.compute_forces(s.p));
}
}  // namespace

BENCHMARK_TEMPLATE(BM_step, ReferenceEngine)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_step, CellListEngine)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_step_friction, CellListEngine)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_rebuild_and_forces)->Arg(5)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_forces)->Arg(5)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
