#pragma once
// A spatially graded target smoothing length for the relaxation of split and merged particles
// (SmoothingLengthRelaxation.h; docs/variable-resolution.md, "Graded smoothing length").
//
// Why: relaxing a daughter's h all the way to its volume value h_v = h0 (m/m0)^(1/D) makes h
// jump by 2 (square stencil, 2-D) between a coarse particle and its level-1 neighbours at a
// region edge. The variable-h momentum form (Vacondio et al. 2013, ForceEvaluationVariableH.h)
// has no grad-h correction; its zeroth-order consistency error grows with the change of h
// across a support, and the ungraded relaxation made the still water unstable there (31 % of
// sqrt(g H) at 1 s). The target is therefore bounded by a largest gradient g of h:
//
//     h_T(x) = max_j ( h_v,j - g |x - x_j| ),        h_T,i = max(h_v,i, h_T(x_i)),
//
// the smallest g-Lipschitz function above every particle's volume h (the lower envelope of
// cones, as the size fields of mesh generators are graded). A fine particle far inside a
// region reaches its own h_v; next to a coarse particle its target is near h0 and falls with
// slope g, so a level-1 square daughter (h_v = h0/2) reaches h_v at h0/(2g) from the coarse
// particles (g = 0.2: 2.5 h0, a little more than one coarse support). Walls count with their h.
//
// How: the envelope is evaluated on a background lattice of spacing h0/2 covering the
// particles that are relaxed, grown by the reach (h_v,max - h_v,min)/g beyond which no cone can
// raise a target. Each particle seeds the 2^D corners of its cell with h_v,j - g |corner - x_j|
// (exact Euclidean), a two-pass chamfer sweep (Borgefors 1986) propagates the max-plus
// envelope with the 3^D - 1 neighbour steps weighted by their Euclidean lengths, and a relaxed
// particle reads h_T by multilinear interpolation. The chamfer length overestimates the
// Euclidean one by at most 8 % (2-D) and 13 % (3-D), so the lattice envelope lies below the
// exact one by at most that share of g r and falls with a slope of at most about g (1 + lattice
// spacing / r) on the lattice. The result is a function of the positions, masses, levels and h
// flags only: max is exact and independent of the order in which particles seed, so it is
// bit-identical under any permutation, thread count or restart. Cost: O(particles + lattice
// nodes) per call, no neighbour list.

#include "adaptivity/MultilinearInterpolation.h"
#include "core/ParticleSet.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sph {

// The largest |grad h_T| by default (dimensionless): over one support 2h of a daughter h
// changes by 2g h = 40 %, against 100 % for the ungraded jump (measured in
// docs/variable-resolution.md).
inline constexpr Real kSmoothingLengthGradient = 0.2;

// A particle's smoothing length if it stood at its volume, h_v = h0 (m/m0)^(1/D) for a fluid
// particle that has been split or merged; h itself for base particles (level 0, h = h0) and walls.
template <int D>
inline Real volumeSmoothingLength(const ParticleSet<D>& P, std::size_t i, Real h0, Real invBaseMass) {
    constexpr auto fluid = static_cast<std::uint8_t>(ParticleType::fluid);
    if (P.type[i] != fluid || (P.level[i] == 0 && P.h[i] == h0)) return P.h[i];
    return h0 * std::pow(P.mass[i] * invBaseMass, Real(1) / D);
}

// Whether the relaxation touches particle i: split or merged fluid particles only.
template <int D>
inline bool relaxesSmoothingLength(const ParticleSet<D>& P, std::size_t i, Real h0) {
    constexpr auto fluid = static_cast<std::uint8_t>(ParticleType::fluid);
    return P.type[i] == fluid && !(P.level[i] == 0 && P.h[i] == h0);
}

template <int D>
class SmoothingLengthGrading {
public:
    // Writes hT[i] for every particle: the graded target for relaxed particles, h_i for the
    // others. gradient: g above (> 0).
    void targets(const ParticleSet<D>& P, Real h0, Real baseMass, Real gradient, std::vector<Real>& hT) {
        const std::size_t n = P.size();
        const Real invM = 1 / baseMass;
        hT.resize(n);
        hv_.resize(n);
        bool any = false;
        Real hvMin = 0, hvMax = 0;
        Vec<D> lo{}, hi{};
        for (std::size_t i = 0; i < n; ++i) {
            const Real v = volumeSmoothingLength(P, i, h0, invM);
            hv_[i] = v;
            hT[i] = v;
            hvMax = i == 0 ? v : std::max(hvMax, v);
            if (!relaxesSmoothingLength(P, i, h0)) continue;
            hvMin = any ? std::min(hvMin, v) : v;
            for (int a = 0; a < D; ++a) {
                lo[a] = any ? std::min(lo[a], P.x[i][a]) : P.x[i][a];
                hi[a] = any ? std::max(hi[a], P.x[i][a]) : P.x[i][a];
            }
            any = true;
        }
        if (!any || hvMax <= hvMin) return;   // nothing relaxed, or nothing above any cone's foot

        // The lattice: spacing h0/2 over the relaxed particles grown by the reach plus a cell.
        const Real dx = Real(0.5) * h0;
        const Real reach = (hvMax - hvMin) / gradient + dx;
        std::int64_t nodes = 1;
        for (int a = 0; a < D; ++a) {
            lo_[a] = lo[a] - reach;
            const Real len = hi[a] + reach - lo_[a];
            n_[a] = static_cast<int>(std::ceil(len / dx)) + 2;
            nodes *= n_[a];
        }
        f_.assign(static_cast<std::size_t>(nodes), 0);

        // Seeds: every particle inside the lattice's cells, its cone at its cell's corners.
        const Real inv = 1 / dx;
        for (std::size_t j = 0; j < n; ++j) {
            int c[D];
            bool inside = true;
            for (int a = 0; a < D; ++a) {
                const Real s = (P.x[j][a] - lo_[a]) * inv;
                if (!(s >= 0) || s >= n_[a] - 1) inside = false;
                c[a] = inside ? static_cast<int>(s) : 0;
            }
            if (!inside) continue;
            for (int corner = 0; corner < (1 << D); ++corner) {
                Real r2 = 0;
                std::int64_t idx = 0, stride = 1;
                for (int a = 0; a < D; ++a) {
                    const int k = c[a] + ((corner >> a) & 1);
                    const Real d = lo_[a] + k * dx - P.x[j][a];
                    r2 += d * d;
                    idx += k * stride;
                    stride *= n_[a];
                }
                Real& f = f_[static_cast<std::size_t>(idx)];
                f = std::max(f, hv_[j] - gradient * std::sqrt(r2));
            }
        }
        sweep(dx, gradient);

        // Multilinear interpolation at the relaxed particles (all inside the lattice).
        for (std::size_t i = 0; i < n; ++i) {
            if (!relaxesSmoothingLength(P, i, h0)) continue;
            int c[D];
            Real w[D];
            for (int a = 0; a < D; ++a) {
                const Real s = (P.x[i][a] - lo_[a]) * inv;
                c[a] = std::min(static_cast<int>(s), n_[a] - 2);
                w[a] = s - c[a];
            }
            const Real v = interpolateMultilinear<D>(f_.data(), n_, c, w);
            hT[i] = std::max(hv_[i], v);
        }
    }

private:
    // Two raster passes of the max-plus envelope f(n) = max(f(n), f(m) - g |n - m|) over the
    // 3^D - 1 lattice neighbours m: forward with the neighbours numbered before n, backward
    // with those after it (Borgefors 1986). Min-plus (here max-plus) linear, so exact for the
    // chamfer metric of every seed at once.
    void sweep(Real dx, Real gradient) {
        int off[27][D];
        Real drop[27];
        std::int64_t lin[27];
        int m = 0;
        const int total = D == 2 ? 9 : 27;
        for (int q = 0; q < total; ++q) {
            int d[3] = {q % 3 - 1, (q / 3) % 3 - 1, q / 9 - 1};
            std::int64_t l = 0, stride = 1;
            int nz = 0;
            for (int a = 0; a < D; ++a) {
                l += d[a] * stride;
                stride *= n_[a];
                nz += d[a] != 0;
            }
            if (l >= 0) continue;   // forward half: neighbours numbered before the node
            for (int a = 0; a < D; ++a) off[m][a] = d[a];
            drop[m] = gradient * dx * std::sqrt(Real(nz));
            lin[m] = l;
            ++m;
        }
        const std::int64_t nodes = static_cast<std::int64_t>(f_.size());
        for (int pass = 0; pass < 2; ++pass) {
            const int sign = pass == 0 ? 1 : -1;
            for (std::int64_t t = 0; t < nodes; ++t) {
                const std::int64_t node = pass == 0 ? t : nodes - 1 - t;
                int c[D];
                std::int64_t rem = node;
                for (int a = 0; a < D; ++a) {
                    c[a] = static_cast<int>(rem % n_[a]);
                    rem /= n_[a];
                }
                Real f = f_[static_cast<std::size_t>(node)];
                for (int q = 0; q < m; ++q) {
                    bool ok = true;
                    for (int a = 0; a < D; ++a) {
                        const int k = c[a] + sign * off[q][a];
                        ok = ok && k >= 0 && k < n_[a];
                    }
                    if (ok) f = std::max(f, f_[static_cast<std::size_t>(node + sign * lin[q])] - drop[q]);
                }
                f_[static_cast<std::size_t>(node)] = f;
            }
        }
    }

    std::vector<Real> hv_;
    std::vector<Real> f_;
    Real lo_[D] = {};
    int n_[D] = {};
};

} // namespace sph
