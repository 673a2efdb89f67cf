#include "adaptivity/FreeSurfaceDetection.h"

#include "kernels/WendlandC2.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sph {

template <int D>
std::vector<Real> positionDivergence(const ParticleSet<D>& P) {
    const std::size_t n = P.size();
    std::vector<Real> gamma(n, 0);
    if (n == 0) return gamma;
    // Buckets of the largest support: the neighbours of i lie in the 3^D buckets around it.
    Real hMax = 0;
    Vec<D> lo, hi;
    for (int a = 0; a < D; ++a) {
        lo[a] = 1e300;
        hi[a] = -1e300;
    }
    for (std::size_t i = 0; i < n; ++i) {
        hMax = std::max(hMax, P.h[i]);
        for (int a = 0; a < D; ++a) {
            lo[a] = std::min(lo[a], P.x[i][a]);
            hi[a] = std::max(hi[a], P.x[i][a]);
        }
    }
    Real cell = WendlandC2<D>::supportOverH * hMax;
    int nb[D];
    auto count = [&] {
        double c = 1;
        for (int a = 0; a < D; ++a) c *= std::floor((hi[a] - lo[a]) / cell) + 1;
        return c;
    };
    while (count() > double(1 << 24)) cell *= 2;   // a particle far out: coarser buckets, same result
    std::size_t total = 1;
    for (int a = 0; a < D; ++a) {
        nb[a] = int(std::floor((hi[a] - lo[a]) / cell)) + 1;
        total *= std::size_t(nb[a]);
    }
    auto coord = [&](const Vec<D>& x, int a) { return std::clamp(int(std::floor((x[a] - lo[a]) / cell)), 0, nb[a] - 1); };
    auto flat = [&](const int* c) {
        std::size_t b = 0;
        for (int a = D - 1; a >= 0; --a) b = b * std::size_t(nb[a]) + std::size_t(c[a]);
        return b;
    };
    std::vector<std::uint32_t> start(total + 1, 0), order(n);
    std::vector<std::size_t> bucket(n);
    for (std::size_t i = 0; i < n; ++i) {
        int c[D];
        for (int a = 0; a < D; ++a) c[a] = coord(P.x[i], a);
        bucket[i] = flat(c);
        ++start[bucket[i] + 1];
    }
    for (std::size_t b = 0; b < total; ++b) start[b + 1] += start[b];
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i) order[fill[bucket[i]]++] = std::uint32_t(i);
    }
    constexpr auto fluid = static_cast<std::uint8_t>(ParticleType::fluid);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t ii = 0; ii < std::ptrdiff_t(n); ++ii) {
        const std::size_t i = std::size_t(ii);
        if (P.type[i] != fluid) continue;
        const WendlandC2<D> W(P.h[i]);
        const Real r2max = W.support() * W.support();
        int c[D], o[D];
        for (int a = 0; a < D; ++a) {
            c[a] = coord(P.x[i], a);
            o[a] = -1;
        }
        Real sum = 0;
        while (true) {
            int q[D];
            bool valid = true;
            for (int a = 0; a < D; ++a) {
                q[a] = c[a] + o[a];
                valid = valid && q[a] >= 0 && q[a] < nb[a];
            }
            if (valid) {
                const std::size_t b = flat(q);
                for (std::uint32_t k = start[b]; k < start[b + 1]; ++k) {
                    const std::size_t j = order[k];
                    const Real r2 = norm2(P.x[i] - P.x[j]);
                    // -V_j x_ij . grad_i W_ij = -V_j r^2 F(r) (F = W'/r < 0; the self term is 0)
                    if (r2 < r2max && r2 > 0) sum -= P.mass[j] / P.rho[j] * r2 * W.F(std::sqrt(r2));
                }
            }
            int a = 0;
            while (a < D && ++o[a] > 1) o[a++] = -1;
            if (a == D) break;
        }
        gamma[i] = sum;
    }
    return gamma;
}

template <int D>
std::vector<Vec<D>> freeSurfaceParticles(const ParticleSet<D>& P, Real threshold) {
    if (!(threshold > 0)) threshold = kFreeSurfaceDivergenceFraction * D;
    const std::vector<Real> gamma = positionDivergence(P);
    std::vector<Vec<D>> out;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == static_cast<std::uint8_t>(ParticleType::fluid) && gamma[i] < threshold) out.push_back(P.x[i]);
    return out;
}

template std::vector<Real> positionDivergence<2>(const ParticleSet<2>&);
template std::vector<Real> positionDivergence<3>(const ParticleSet<3>&);
template std::vector<Vec<2>> freeSurfaceParticles<2>(const ParticleSet<2>&, Real);
template std::vector<Vec<3>> freeSurfaceParticles<3>(const ParticleSet<3>&, Real);

} // namespace sph
