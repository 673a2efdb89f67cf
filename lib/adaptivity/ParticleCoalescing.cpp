#include "adaptivity/ParticleCoalescing.h"

#include "kernels/CubicSpline.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace sph {

namespace {

// The kernel at h = 1: W(r, h) = h^-D w(r/h).
template <int D>
Real unitKernel(KernelType k, Real q) {
    switch (k) {
        case KernelType::wendlandC2: return WendlandC2<D>(1).W(q);
        case KernelType::cubicSpline: return CubicSpline<D>(1).W(q);
        case KernelType::quinticSpline: return QuinticSpline<D>(1).W(q);
    }
    return 0;
}

Real powD(Real x, int D) { return D == 2 ? x * x : x * x * x; }

// Candidates hashed into cubic cells of one search radius, sorted by cell key.
template <int D>
struct CandidateGrid {
    Real cell = 1;
    std::vector<std::pair<std::int64_t, std::uint32_t>> entries;   // (key, candidate slot)

    std::int64_t key(const int* c) const {
        std::int64_t k = 0;
        for (int a = 0; a < D; ++a) k = k * 2097152 + (c[a] + 1048576);   // 21 bits per axis
        return k;
    }
    void coords(const Vec<D>& x, int* c) const {
        for (int a = 0; a < D; ++a) c[a] = static_cast<int>(std::floor(x[a] / cell));
    }
    template <class Fn>
    void forEachNear(const Vec<D>& x, Fn&& fn) const {
        int c[D];
        coords(x, c);
        int o[3] = {-1, -1, -1};
        const int total = D == 2 ? 9 : 27;
        for (int q = 0; q < total; ++q) {
            o[0] = q % 3 - 1;
            o[1] = (q / 3) % 3 - 1;
            o[2] = q / 9 - 1;
            int cc[D];
            for (int a = 0; a < D; ++a) cc[a] = c[a] + o[a];
            const std::int64_t k = key(cc);
            auto it = std::lower_bound(entries.begin(), entries.end(), std::make_pair(k, std::uint32_t(0)));
            for (; it != entries.end() && it->first == k; ++it) fn(it->second);
        }
    }
};

} // namespace

template <int D>
Real coalescedSmoothingLength(KernelType kernel, const Vec<D>& xM, Real mM, const Vec<D>& xa, Real ma, Real ha,
                              const Vec<D>& xb, Real mb, Real hb) {
    const Real ra = norm(xM - xa), rb = norm(xM - xb);
    const Real S = ma / powD(ha, D) * unitKernel<D>(kernel, ra / ha) + mb / powD(hb, D) * unitKernel<D>(kernel, rb / hb);
    if (!(S > 0)) return std::max(ha, hb);   // not reached for partners within one h
    return std::pow(mM * unitKernel<D>(kernel, 0) / S, Real(1) / D);
}

template <int D>
CoalescingResult coalesceParticles(ParticleSet<D>& P, const std::vector<std::uint8_t>& candidate,
                                   const CoalescingOptions& opt, std::int64_t& nextId) {
    CoalescingResult result;
    const std::size_t n = P.size();
    constexpr auto fluid = static_cast<std::uint8_t>(ParticleType::fluid);
    std::vector<std::uint32_t> cand;   // particle index of each candidate slot
    for (std::size_t i = 0; i < n; ++i)
        if (candidate[i] && P.type[i] == fluid) cand.push_back(static_cast<std::uint32_t>(i));
    const std::size_t nc = cand.size();
    if (nc < 2) return result;

    CandidateGrid<D> grid;
    Real hMax = 0;
    for (auto i : cand) hMax = std::max(hMax, P.h[i]);
    grid.cell = opt.searchRadiusOverH * hMax;
    grid.entries.resize(nc);
    for (std::size_t s = 0; s < nc; ++s) {
        int c[D];
        grid.coords(P.x[cand[s]], c);
        grid.entries[s] = {grid.key(c), static_cast<std::uint32_t>(s)};
    }
    std::sort(grid.entries.begin(), grid.entries.end());

    std::vector<std::uint8_t> taken(nc, 0);
    std::vector<std::int64_t> nearest(nc, -1);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;   // particle indices, first < second
    for (int round = 0; round < opt.rounds; ++round) {
#pragma omp parallel for schedule(dynamic, 64)
        for (std::size_t s = 0; s < nc; ++s) {
            nearest[s] = -1;
            if (taken[s]) continue;
            const std::uint32_t i = cand[s];
            const Vec<D> xi = P.x[i];
            auto best = std::make_tuple(std::numeric_limits<Real>::infinity(), std::numeric_limits<std::int64_t>::max());
            grid.forEachNear(xi, [&](std::uint32_t t) {
                if (t == s || taken[t]) return;
                const std::uint32_t j = cand[t];
                if (P.level[j] != P.level[i]) return;
                const Real rc = opt.searchRadiusOverH * Real(0.5) * (P.h[i] + P.h[j]);
                const Real d2 = norm2(xi - P.x[j]);
                if (d2 > rc * rc) return;
                // Symmetric pairing metric: distance, weighted against unequal masses so that
                // equal halves pair first (m/4 + m/4, then m/2 + m/2 with the square stencil)
                // rather than leaving odd remainders that find no partner.
                const Real w = d2 * (1 + 2 * std::fabs(std::log(P.mass[j] / P.mass[i])));
                const auto key = std::make_tuple(w, P.id[j]);
                if (key < best) {
                    best = key;
                    nearest[s] = t;
                }
            });
        }
        std::size_t found = 0;
        for (std::size_t s = 0; s < nc; ++s) {
            const std::int64_t t = nearest[s];
            if (t < 0 || static_cast<std::size_t>(t) <= s || nearest[t] != static_cast<std::int64_t>(s)) continue;
            pairs.emplace_back(cand[s], cand[t]);   // cand is increasing, so cand[s] < cand[t]
            taken[s] = taken[t] = 1;
            ++found;
        }
        if (found == 0) break;
    }
    if (pairs.empty()) return result;
    std::sort(pairs.begin(), pairs.end());

    std::vector<std::uint8_t> removed(n, 0);
    for (const auto& [a, b] : pairs) {
        const Real ma = P.mass[a], mb = P.mass[b], m = ma + mb;
        const Vec<D> x = (ma / m) * P.x[a] + (mb / m) * P.x[b];
        const Vec<D> v = (ma / m) * P.v[a] + (mb / m) * P.v[b];
        const Real rho = m / (ma / P.rho[a] + mb / P.rho[b]);
        const Real h = coalescedSmoothingLength<D>(opt.kernel, x, m, P.x[a], ma, P.h[a], P.x[b], mb, P.h[b]);
        int level = P.level[a];
        if (level > 0 && opt.baseMass > 0) {
            const Real nominalBelow = opt.baseMass / std::pow(Real(opt.daughters), level - 1);
            if (m >= opt.levelUpFraction * nominalBelow) --level;
        }
        P.x[a] = x;
        P.v[a] = v;
        P.rho[a] = rho;
        P.mass[a] = m;
        P.h[a] = h;
        P.id[a] = nextId++;
        P.level[a] = static_cast<std::int8_t>(level);
        removed[b] = 1;
    }
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (removed[i]) continue;
        if (k != i) {
            P.x[k] = P.x[i];
            P.v[k] = P.v[i];
            P.rho[k] = P.rho[i];
            P.mass[k] = P.mass[i];
            P.h[k] = P.h[i];
            P.type[k] = P.type[i];
            P.id[k] = P.id[i];
            P.level[k] = P.level[i];
        }
        ++k;
    }
    P.resize(k);
    result.pairs = pairs.size();
    return result;
}

template CoalescingResult coalesceParticles<2>(ParticleSet<2>&, const std::vector<std::uint8_t>&,
                                               const CoalescingOptions&, std::int64_t&);
template CoalescingResult coalesceParticles<3>(ParticleSet<3>&, const std::vector<std::uint8_t>&,
                                               const CoalescingOptions&, std::int64_t&);
template Real coalescedSmoothingLength<2>(KernelType, const Vec<2>&, Real, const Vec<2>&, Real, Real, const Vec<2>&,
                                          Real, Real);
template Real coalescedSmoothingLength<3>(KernelType, const Vec<3>&, Real, const Vec<3>&, Real, Real, const Vec<3>&,
                                          Real, Real);

} // namespace sph
