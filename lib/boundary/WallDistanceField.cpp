#include "boundary/WallDistanceField.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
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

    // Surface points s_w = x_w + d_w n_w. Each node takes the nearest valid one within reach
    // (below); the wall particles are bucketed in cubes of side reach / 4 for the fluid-side
    // test.
    constexpr int kBucketsPerReach = 4;
    const Real bsz = reach / kBucketsPerReach;
    const std::size_t nw = wallX.size();
    std::vector<Vec<D>> s(nw);
    for (std::size_t w = 0; w < nw; ++w) s[w] = wallX[w] + distance[w] * normal[w];
    int nb[D];
    std::size_t nBuckets = 1;
    for (int k = 0; k < D; ++k) {
        nb[k] = std::max(1, int(std::ceil((hi[k] - lo[k]) / bsz)) + 1);
        nBuckets *= std::size_t(nb[k]);
    }
    // clamped to the grid (a point outside it joins the edge bucket)
    auto bucketCoord = [&](const Vec<D>& x, int k) {
        const int c = int(std::floor((x[k] - lo[k]) / bsz));
        return std::clamp(c, 0, nb[k] - 1);
    };
    auto bucketOf = [&](const int* c) {
        std::size_t b = c[D - 1];
        for (int a = D - 2; a >= 0; --a) b = b * nb[a] + c[a];
        return b;
    };
    auto bucketize = [&](const std::vector<Vec<D>>& pts, std::vector<std::uint32_t>& first,
                         std::vector<std::uint32_t>& order) {
        first.assign(nBuckets + 1, 0);
        order.resize(pts.size());
        std::vector<std::size_t> bucket(pts.size());
        for (std::size_t w = 0; w < pts.size(); ++w) {
            int c[D];
            for (int k = 0; k < D; ++k) c[k] = bucketCoord(pts[w], k);
            bucket[w] = bucketOf(c);
            ++first[bucket[w] + 1];
        }
        for (std::size_t b = 0; b < nBuckets; ++b) first[b + 1] += first[b];
        std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
        for (std::size_t w = 0; w < pts.size(); ++w) order[fill[bucket[w]]++] = std::uint32_t(w);
    };

    // A surface point is kept only if it lies on the fluid side: no wall particle sits half a
    // lattice step beyond it along its normal (within a quarter step). A particle in the
    // corner block of a box takes the plane of one face, and its projection on that plane
    // lands inside the other face's wall: such a point would give nodes inside that wall a
    // positive distance, so it is dropped (the other particles' points cover the surface).
    std::vector<std::uint8_t> valid(nw, 1);
    if (probe > 0) {
        const Real tol = Real(0.25) * probe, tol2 = tol * tol;
        // the particle centres bucketed like the surface points; the buckets within tol of q
        const int span = std::max(1, int(std::ceil(tol / bsz)));
        std::vector<std::uint32_t> pStart, pOrder;
        bucketize(wallX, pStart, pOrder);
        for (std::size_t w = 0; w < nw; ++w) {
            const Vec<D> q = s[w] + probe * normal[w];
            int c[D];
            for (int k = 0; k < D; ++k) c[k] = bucketCoord(q, k);
            int o[D];
            for (int k = 0; k < D; ++k) o[k] = -span;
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
                while (k < D && ++o[k] > span) o[k++] = -span;
                if (k == D) break;
            }
        }
    }

    // Every node takes the valid surface point nearest to it with |x - s_w|^2 < reach^2, ties to
    // the lower index: the minimum of (d2, w) over those points, which does not depend on the
    // order they are visited in. It is found by scattering: node layers along the last axis,
    // and for each layer every point within reach of it updates the nodes of the layer within
    // its reach. A node searching the points of the 3^D buckets of side `reach` around it was
    // half the CPU time of a 136-step 3-D dam break (docs/performance.md, "LUST against DBC"):
    // most nodes are within reach of hundreds of points, while each point reaches only the
    // nodes of its ball. Same values to the bit (LustField.BuildEqualsBruteForce).
    phi_.assign(total, float(reach));
    const Real reach2 = reach * reach;
    constexpr int L = D - 1;
    // The valid points in order of s[L]. Points that repeat an earlier one bit for bit (s_w and
    // n_w: the layers of a flat wall share their surface point) are left out: the earlier one
    // has the same d2 at every node and wins the tie, and gives the same phi.
    std::vector<std::uint32_t> byLast;
    for (std::size_t w = 0; w < nw; ++w)
        if (valid[w]) byLast.push_back(std::uint32_t(w));
    {
        auto bits = [&](std::uint32_t w) {
            std::array<std::uint64_t, 2 * D> b;
            for (int k = 0; k < D; ++k) {
                b[k] = std::bit_cast<std::uint64_t>(s[w][k]);
                b[D + k] = std::bit_cast<std::uint64_t>(normal[w][k]);
            }
            return b;
        };
        std::sort(byLast.begin(), byLast.end(), [&](std::uint32_t u, std::uint32_t v) {
            const auto a = bits(u), b = bits(v);
            return a != b ? a < b : u < v;
        });
        byLast.erase(std::unique(byLast.begin(), byLast.end(),
                                 [&](std::uint32_t u, std::uint32_t v) { return bits(u) == bits(v); }),
                     byLast.end());
    }
    std::stable_sort(byLast.begin(), byLast.end(), [&](std::uint32_t u, std::uint32_t v) { return s[u][L] < s[v][L]; });
    const std::size_t layerSize = total / std::size_t(n_[L]);
#pragma omp parallel
    {
        std::vector<Real> best(layerSize);
        std::vector<std::int64_t> bestW(layerSize);
#pragma omp for schedule(dynamic, 1)
        for (int iz = 0; iz < n_[L]; ++iz) {
            std::fill(best.begin(), best.end(), reach2);
            std::fill(bestW.begin(), bestW.end(), std::int64_t(-1));
            const Real z = lo[L] + Real(iz) * cell;
            // d2 >= dz^2 in floating point too (sums of non-negative terms round up from their
            // largest): a point with dz^2 >= reach^2 updates no node of this layer
            auto first = std::lower_bound(byLast.begin(), byLast.end(), z - reach - cell,
                                          [&](std::uint32_t w, Real v) { return s[w][L] < v; });
            for (auto it = first; it != byLast.end() && s[*it][L] <= z + reach + cell; ++it) {
                const std::uint32_t w = *it;
                const Real dz = z - s[w][L];
                if (dz * dz >= reach2) continue;
                // the nodes of the layer within the disc's bounding box, a cell wider each side
                const Real rad = std::sqrt(reach2 - dz * dz) + cell;
                int i0[D], i1[D], idx[D];
                bool none = false;
                for (int k = 0; k < L; ++k) {
                    i0[k] = std::max(0, int(std::floor((s[w][k] - rad - lo[k]) * invCell_)));
                    i1[k] = std::min(n_[k] - 1, int(std::ceil((s[w][k] + rad - lo[k]) * invCell_)));
                    idx[k] = i0[k];
                    none = none || i0[k] > i1[k];
                }
                if (none) continue;
                for (;;) {
                    Vec<D> x;
                    std::size_t at = 0;
                    for (int k = L - 1; k >= 0; --k) at = at * std::size_t(n_[k]) + std::size_t(idx[k]);
                    for (int k = 0; k < L; ++k) x[k] = lo[k] + Real(idx[k]) * cell;
                    x[L] = z;
                    const Real d2 = norm2(x - s[w]);
                    if (d2 < best[at] || (d2 == best[at] && bestW[at] >= 0 && std::int64_t(w) < bestW[at])) {
                        best[at] = d2;
                        bestW[at] = w;
                    }
                    int k = 0;
                    while (k < L && ++idx[k] > i1[k]) {
                        idx[k] = i0[k];
                        ++k;
                    }
                    if (k == L) break;
                }
            }
            for (std::size_t at = 0; at < layerSize; ++at) {
                if (bestW[at] < 0) continue;
                Vec<D> x;
                std::size_t rest = at;
                for (int k = 0; k < L; ++k) {
                    x[k] = lo[k] + Real(rest % std::size_t(n_[k])) * cell;
                    rest /= std::size_t(n_[k]);
                }
                x[L] = z;
                const std::size_t w = std::size_t(bestW[at]);
                const Real v = dot(x - s[w], normal[w]);
                phi_[std::size_t(iz) * layerSize + at] = float(std::clamp(v, -reach, reach));
            }
        }
    }
}

template class WallDistanceField<2>;
template class WallDistanceField<3>;

} // namespace sph
