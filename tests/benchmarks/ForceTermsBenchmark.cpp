// Cost of each physics term in the pair loop: the same particles evaluated with each policy
// combination. A term that is off is compiled out (NoDensityDiffusion), so "off" is the
// baseline loop itself; the cost of a term is the difference to that baseline.
#include "support/LatticeScene.h"

#include <benchmark/benchmark.h>

#include <random>

using namespace sph;

namespace {

template <int D>
struct Scene : sph::testing::LatticeScene<D> {
    Scene(int n, int cellsPerRadius)
        : sph::testing::LatticeScene<D>([&] {
              sph::testing::LatticeOptions o;
              o.n = n;
              o.jitter = 0.1;
              o.dv = 0.1;
              o.drho = 0.001;
              o.seed = 3;
              o.gravity = true;
              o.c0 = 30;
              o.alpha = 0.01;
              o.nu = 1e-6;
              o.cellRadiusOverH = 2.05;   // Wendland support 2h plus the solver's skin
              o.cellsPerRadius = cellsPerRadius;
              return o;
          }()) {}
};

template <int D>
void run(benchmark::State& st, ViscosityType vt, DensityDiffusionType dt, int cellsPerRadius = 1, double delta = 0.1) {
    static Scene<D> scenes[2] = {Scene<D>(D == 2 ? 200 : 34, 1), Scene<D>(D == 2 ? 200 : 34, 2)};  // 40,000 / 39,304 particles
    Scene<D>& scene = scenes[cellsPerRadius - 1];
    Schemes s;
    s.densityDiffusion = dt;
    ViscositySettings v;
    v.type = vt;
    PhysicsParameters<D> prm = scene.prm;
    prm.delta = delta;
    auto model = makeForceModel<D>(s, v, prm);
    ForceResult<D> out;
    for (auto _ : st) {
        model->evaluate(ForceInput<D>{scene.P, scene.p, scene.c, scene.grid, prm}, out);
        benchmark::DoNotOptimize(out.acc.data());
    }
    st.counters["particles/s"] =
        benchmark::Counter(double(scene.P.size()) * st.iterations(), benchmark::Counter::kIsRate);
    st.SetLabel(model->name() + ", " + std::to_string(cellsPerRadius) + " cell(s) per support");
}

} // namespace

#define SPH_BENCH(name, D, visc, diff)                                                               \
    static void name(benchmark::State& st) { run<D>(st, ViscosityType::visc, DensityDiffusionType::diff); } \
    BENCHMARK(name)->Unit(benchmark::kMillisecond)->UseRealTime()

SPH_BENCH(Forces2D_Artificial_NoDiffusion, 2, artificial, none);
SPH_BENCH(Forces2D_Artificial_Molteni, 2, artificial, molteni);
SPH_BENCH(Forces2D_Artificial_Fourtakas, 2, artificial, fourtakas);
SPH_BENCH(Forces2D_Laminar_NoDiffusion, 2, laminar, none);
SPH_BENCH(Forces3D_Artificial_NoDiffusion, 3, artificial, none);
SPH_BENCH(Forces3D_Artificial_Molteni, 3, artificial, molteni);
SPH_BENCH(Forces3D_Artificial_Fourtakas, 3, artificial, fourtakas);
SPH_BENCH(Forces3D_Laminar_NoDiffusion, 3, laminar, none);

// What "off" would cost if it were a run-time setting: the Molteni term evaluated with
// delta = 0 (computed, multiplied by zero) against NoDensityDiffusion (compiled out).
static void Forces2D_Artificial_MolteniDeltaZero(benchmark::State& st) {
    run<2>(st, ViscosityType::artificial, DensityDiffusionType::molteni, 1, 0.0);
}
BENCHMARK(Forces2D_Artificial_MolteniDeltaZero)->Unit(benchmark::kMillisecond)->UseRealTime();

// Cell size: cells of half the support (k = 2) against cells of one support (k = 1).
static void Forces2D_Artificial_Molteni_HalfCells(benchmark::State& st) {
    run<2>(st, ViscosityType::artificial, DensityDiffusionType::molteni, 2);
}
BENCHMARK(Forces2D_Artificial_Molteni_HalfCells)->Unit(benchmark::kMillisecond)->UseRealTime();
static void Forces3D_Artificial_Molteni_HalfCells(benchmark::State& st) {
    run<3>(st, ViscosityType::artificial, DensityDiffusionType::molteni, 2);
}
BENCHMARK(Forces3D_Artificial_Molteni_HalfCells)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
