#pragma once
// A block of n^D fluid particles on a jittered lattice, sorted by cell, with the equation of
// state evaluated: the common input of the pair-loop tests (tests/physics) and the pair-loop
// benchmark (tests/benchmarks).

#include "neighbours/CellGrid.h"
#include "physics/ForceModel.h"
#include "physics/TaitEquationOfState.h"

#include <cmath>
#include <random>

namespace sph::testing {

struct LatticeOptions {
    int n = 20;               // particles per axis
    double dp = 0.01;
    double jitter = 0;        // position noise, in dp
    double dv = 0;            // velocity noise [m/s]
    double drho = 0;          // relative density noise
    unsigned seed = 1;
    bool gravity = false;     // -9.81 along the last axis
    double c0 = 20;
    double alpha = 0.05;
    double nu = 1e-3;
    double cellRadiusOverH = 3;   // covers every kernel's support (quintic: 3h)
    int cellsPerRadius = 1;
};

template <int D>
struct LatticeScene {
    ParticleSet<D> P;
    PhysicsParameters<D> prm;
    CellGrid<D> grid;
    std::vector<Real> p, c;

    explicit LatticeScene(const LatticeOptions& o) {
        const double dp = o.dp;
        prm.rho0 = 1000;
        prm.gamma = 7;
        prm.c0 = o.c0;
        prm.B = prm.c0 * prm.c0 * prm.rho0 / prm.gamma;
        prm.h = 1.3 * dp;
        prm.eta2 = 0.01 * prm.h * prm.h;
        prm.alpha = o.alpha;
        prm.nu = o.nu;
        prm.delta = 0.1;
        prm.gravity = Vec<D>::zero();
        if (o.gravity) prm.gravity[D - 1] = -9.81;
        std::mt19937 rng(o.seed);
        std::uniform_real_distribution<double> u(-1, 1);
        const int n = o.n;
        const int total = D == 2 ? n * n : n * n * n;
        ParticleSet<D> raw;
        for (int q = 0; q < total; ++q) {
            const int idx[3] = {q % n, (q / n) % n, q / (n * n)};
            Vec<D> x, v;
            for (int k = 0; k < D; ++k) {
                x[k] = (idx[k] + 0.5) * dp + o.jitter * dp * u(rng);
                v[k] = o.dv * u(rng);
            }
            const Real rho = prm.rho0 * (1 + o.drho * u(rng));
            raw.push_back(x, v, rho, prm.rho0 * std::pow(dp, D), prm.h, ParticleType::fluid, q);
        }
        Vec<D> lo, hi;
        for (int k = 0; k < D; ++k) {
            lo[k] = -dp;
            hi[k] = (n + 1) * dp;
        }
        grid.setup(lo, hi, o.cellRadiusOverH * prm.h, o.cellsPerRadius);
        std::vector<std::uint32_t> perm;
        grid.sort(raw.x, perm);
        P = raw;
        for (std::size_t i = 0; i < perm.size(); ++i) {
            P.x[i] = raw.x[perm[i]];
            P.v[i] = raw.v[perm[i]];
            P.rho[i] = raw.rho[perm[i]];
            P.id[i] = raw.id[perm[i]];
        }
        updateEos();
    }

    void updateEos() {
        const TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
        p.resize(P.size());
        c.resize(P.size());
        for (std::size_t i = 0; i < P.size(); ++i) {
            p[i] = eos.pressure(P.rho[i]);
            c[i] = eos.soundSpeed(P.rho[i]);
        }
    }

    ForceResult<D> evaluate(const Schemes& s, const ViscositySettings& v) const {
        auto model = makeForceModel<D>(s, v, prm);
        ForceResult<D> out;
        model->evaluate(ForceInput<D>{P, p, c, grid, prm}, out);
        return out;
    }
};

} // namespace sph::testing
