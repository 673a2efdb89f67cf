// Cost of each physics term in the pair loop: the same particles evaluated with each policy
// combination. A term that is off is compiled out (NoDensityDiffusion), so "off" is the
// baseline loop itself; the cost of a term is the difference to that baseline.
#include "neighbours/CellGrid.h"
#include "physics/ForceModel.h"
#include "physics/TaitEquationOfState.h"

#include <benchmark/benchmark.h>

#include <random>

using namespace sph;

namespace {

template <int D>
struct Scene {
    ParticleSet<D> P;
    PhysicsParameters<D> prm;
    CellGrid<D> grid;
    std::vector<Real> p, c;

    Scene(int n, int cellsPerRadius) {
        const double dp = 0.01;
        prm.rho0 = 1000;
        prm.gamma = 7;
        prm.c0 = 30;
        prm.B = prm.c0 * prm.c0 * prm.rho0 / prm.gamma;
        prm.h = 1.3 * dp;
        prm.eta2 = 0.01 * prm.h * prm.h;
        prm.alpha = 0.01;
        prm.nu = 1e-6;
        prm.delta = 0.1;
        prm.gravity = Vec<D>::zero();
        prm.gravity[D - 1] = -9.81;
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-1, 1);
        const int total = D == 2 ? n * n : n * n * n;
        for (int q = 0; q < total; ++q) {
            const int idx[3] = {q % n, (q / n) % n, q / (n * n)};
            Vec<D> x, v;
            for (int k = 0; k < D; ++k) {
                x[k] = (idx[k] + 0.5 + 0.1 * u(rng)) * dp;
                v[k] = 0.1 * u(rng);
            }
            P.push_back(x, v, 1000 * (1 + 0.001 * u(rng)), 1000 * std::pow(dp, D), prm.h, ParticleType::fluid, q);
        }
        Vec<D> lo = Vec<D>::zero(), hi;
        for (int k = 0; k < D; ++k) {
            lo[k] = -dp;
            hi[k] = (n + 1) * dp;
        }
        grid.setup(lo, hi, 2.05 * prm.h, cellsPerRadius);
        std::vector<std::uint32_t> perm;
        grid.sort(P.x, perm);
        ParticleSet<D> S = P;
        for (std::size_t i = 0; i < perm.size(); ++i) {
            S.x[i] = P.x[perm[i]];
            S.v[i] = P.v[perm[i]];
            S.rho[i] = P.rho[perm[i]];
        }
        P = S;
        TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
        for (auto r : P.rho) {
            p.push_back(eos.pressure(r));
            c.push_back(eos.soundSpeed(r));
        }
    }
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
