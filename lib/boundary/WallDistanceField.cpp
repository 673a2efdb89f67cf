#include "boundary/WallDistanceField.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace sph {

template <int D>
void WallDistanceField<D>::build(const std::vector<Vec<D>>& wallX, const std::vector<Vec<D>>& normal,
                                 const std::vector<Real>& distance, const Vec<D>& lo, const Vec<D>& hi, Real cell,
                                 Real reach, Real probe) {
    if (wallX.size() != normal.size() || wallX.size() != distance.size())
        throw std::invalid_argument("WallDistanceField: positions, normals and distances differ in length");
    if (!(cell > 0) || !(reach > 0)) throw std::invalid_argument("WallDistanceField: cell and reach must be > 0");
    cell_ = cell;
    invCell_ = 1 / cell;
    reach_ = reach;
    lo_ = lo;
    std::size_t total = 1;
    for (int k = 0; k < D; ++k) {
        n_[k] = std::max(2, int(std::ceil((hi[k] - lo[k]) * invCell_)) + 1);
        total *= std::size_t(n_[k]);
    }

    // Surface points s_w = x_w + d_w n_w, bucketed in cells of size `reach` so that a node's
    // nearest surface point within reach lies in the 3^D buckets around it.
    const std::size_t nw = wallX.size();
    std::vector<Vec<D>> s(nw);
    for (std::size_t w = 0; w < nw; ++w) s[w] = wallX[w] + distance[w] * normal[w];
    int nb[D];
    std::size_t nBuckets = 1;
    for (int k = 0; k < D; ++k) {
        nb[k] = std::max(1, int(std::ceil((hi[k] - lo[k]) / reach)) + 1);
        nBuckets *= std::size_t(nb[k]);
    }
    auto bucketCoord = [&](const Vec<D>& x, int k) {
        const int c = int(std::floor((x[k] - lo[k]) / reach));
        return std::clamp(c, 0, nb[k] - 1);
    };
    auto bucketOf = [&](const int* c) {
        std::size_t b = c[D - 1];
        for (int a = D - 2; a >= 0; --a) b = b * nb[a] + c[a];
        return b;
    };
    std::vector<std::uint32_t> start(nBuckets + 1, 0), order(nw);
    std::vector<std::size_t> bucket(nw);
    for (std::size_t w = 0; w < nw; ++w) {
        int c[D];
        for (int k = 0; k < D; ++k) c[k] = bucketCoord(s[w], k);
        bucket[w] = bucketOf(c);
        ++start[bucket[w] + 1];
    }
    for (std::size_t b = 0; b < nBuckets; ++b) start[b + 1] += start[b];
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t w = 0; w < nw; ++w) order[fill[bucket[w]]++] = std::uint32_t(w);
    }

    // A surface point is kept only if it lies on the fluid side: no wall particle sits half a
    // lattice step beyond it along its normal (within a quarter step). A particle in the
    // corner block of a box takes the plane of one face, and its projection on that plane
    // lands inside the other face's wall: such a point would give nodes inside that wall a
    // positive distance, so it is dropped (the other particles' points cover the surface).
    std::vector<std::uint8_t> valid(nw, 1);
    if (probe > 0) {
        const Real tol2 = Real(0.25) * probe * Real(0.25) * probe;
        // bucket the particle centres like the surface points
        std::vector<std::uint32_t> pStart(nBuckets + 1, 0), pOrder(nw);
        std::vector<std::size_t> pBucket(nw);
        for (std::size_t w = 0; w < nw; ++w) {
            int c[D];
            for (int k = 0; k < D; ++k) c[k] = bucketCoord(wallX[w], k);
            pBucket[w] = bucketOf(c);
            ++pStart[pBucket[w] + 1];
        }
        for (std::size_t b = 0; b < nBuckets; ++b) pStart[b + 1] += pStart[b];
        std::vector<std::uint32_t> fill(pStart.begin(), pStart.end() - 1);
        for (std::size_t w = 0; w < nw; ++w) pOrder[fill[pBucket[w]]++] = std::uint32_t(w);
        for (std::size_t w = 0; w < nw; ++w) {
            const Vec<D> q = s[w] + probe * normal[w];
            int c[D];
            for (int k = 0; k < D; ++k) c[k] = bucketCoord(q, k);
            int o[D];
            for (int k = 0; k < D; ++k) o[k] = -1;
            for (;;) {
                int cc[D];
                bool ok = true;
                for (int k = 0; k < D; ++k) {
                    cc[k] = c[k] + o[k];
                    ok = ok && cc[k] >= 0 && cc[k] < nb[k];
                }
                if (ok) {
                    const std::size_t b = bucketOf(cc);
                    for (std::uint32_t t = pStart[b]; t < pStart[b + 1]; ++t)
                        if (norm2(wallX[pOrder[t]] - q) < tol2) valid[w] = 0;
                }
                int k = 0;
                while (k < D && ++o[k] > 1) o[k++] = -1;
                if (k == D) break;
            }
        }
    }

    phi_.assign(total, float(reach));
    const Real reach2 = reach * reach;
#pragma omp parallel for schedule(static)
    for (std::size_t node = 0; node < total; ++node) {
        Vec<D> x;
        std::size_t rest = node;
        for (int k = 0; k < D; ++k) {
            x[k] = lo[k] + Real(rest % std::size_t(n_[k])) * cell;
            rest /= std::size_t(n_[k]);
        }
        int c[D];
        for (int k = 0; k < D; ++k) c[k] = bucketCoord(x, k);
        Real best = reach2;
        std::int64_t bestW = -1;
        int o[D];
        for (int k = 0; k < D; ++k) o[k] = -1;
        // all 3^D bucket offsets
        for (;;) {
            int cc[D];
            bool ok = true;
            for (int k = 0; k < D; ++k) {
                cc[k] = c[k] + o[k];
                ok = ok && cc[k] >= 0 && cc[k] < nb[k];
            }
            if (ok) {
                const std::size_t b = bucketOf(cc);
                for (std::uint32_t q = start[b]; q < start[b + 1]; ++q) {
                    const std::uint32_t w = order[q];
                    if (!valid[w]) continue;
                    const Real d2 = norm2(x - s[w]);
                    // ties (several layers share one surface point): the lower index, deterministic
                    if (d2 < best || (d2 == best && bestW >= 0 && std::int64_t(w) < bestW)) {
                        best = d2;
                        bestW = w;
                    }
                }
            }
            int k = 0;
            while (k < D && ++o[k] > 1) o[k++] = -1;
            if (k == D) break;
        }
        if (bestW >= 0) {
            const Real v = dot(x - s[bestW], normal[bestW]);
            phi_[node] = float(std::clamp(v, -reach, reach));
        }
    }
}

template class WallDistanceField<2>;
template class WallDistanceField<3>;

} // namespace sph
