#pragma once
// Per-cell candidate lists of wall elements for the 3-D INTEGRAL element loop
// (boundary/IntegralBoundary.cpp; docs/performance.md "Eighth session"). The walls do not move,
// so for every cell of a fine grid (cells a fraction of the reach wide) the element slots whose
// reach sphere (centre, sqrt(slotReach2)) meets the cell are listed once, in increasing slot
// order. A particle in the cell then visits its cell's list instead of the 27 cells of the
// element grid around it: every element within reach of any point of the cell is on the list
// (a superset of what the element loop keeps by its own test), and in the same order as the
// stencil rows visit the slots (the element grid numbers its slots by cell, x fastest, and its
// stencil rows are visited in increasing cell order), so the sums over the kept elements are
// the same sums, term by term. With cells of half the reach L the candidates lie within L of
// one cell (volume a^3 + 6 a^2 L + 3 pi a L^2 + 4/3 pi L^3 = 10.5 L^3 for a = L/2, Steiner's
// formula) instead of in a 3L cube (27 L^3): 2.6x fewer.

#include "core/Config.h"
#include "core/Vec.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sph::integral {

struct ElementCells {
    Real lo[3] = {0, 0, 0};
    Real cell = 0, invCell = 0;
    int n[3] = {0, 0, 0};
    std::vector<std::uint32_t> start;   // per cell, offsets into slot (n0 n1 n2 + 1)
    std::vector<std::uint32_t> slot;    // the element slots of each cell, increasing

    // Cells of size `cellSize` over [boxLo, boxHi]; centre[k] and reach2[k] of slot k.
    void build(const Vec3& boxLo, const Vec3& boxHi, Real cellSize, const std::vector<Vec3>& centre,
               const std::vector<Real>& reach2) {
        cell = cellSize;
        invCell = 1 / cellSize;
        std::int64_t nc = 1;
        for (int a = 0; a < 3; ++a) {
            lo[a] = boxLo[a];
            n[a] = std::max(1, int(std::ceil((boxHi[a] - boxLo[a]) * invCell)));
            nc *= n[a];
        }
        start.assign(std::size_t(nc) + 1, 0);
        std::vector<std::uint32_t> fill;   // pass 1: next free entry of each cell
        // two passes (count, fill) over the slots in increasing order: each list comes out sorted
        for (int pass = 0; pass < 2; ++pass) {
            if (pass == 1) {
                for (std::size_t c = 0; c < std::size_t(nc); ++c) start[c + 1] += start[c];
                slot.resize(start[std::size_t(nc)]);
                fill.assign(start.begin(), start.end() - 1);
            }
            for (std::size_t k = 0; k < centre.size(); ++k) {
                // the box distance test is made against a cell grown by 1e-9 of its size on every
                // side and the reach grown by 1e-9: a particle that the truncation of
                // (x - lo) / cell puts in a cell lies in it to round-off (1e-16 of the box)
                const Real L2 = reach2[k] * (1 + Real(1e-9)), L = std::sqrt(L2);
                const Real eps = Real(1e-9) * cell;
                int c0[3], c1[3];
                for (int a = 0; a < 3; ++a) {
                    c0[a] = std::clamp(int(std::floor((centre[k][a] - L - lo[a]) * invCell)) - 1, 0, n[a] - 1);
                    c1[a] = std::clamp(int(std::floor((centre[k][a] + L - lo[a]) * invCell)) + 1, 0, n[a] - 1);
                }
                for (int z = c0[2]; z <= c1[2]; ++z)
                    for (int y = c0[1]; y <= c1[1]; ++y)
                        for (int x = c0[0]; x <= c1[0]; ++x) {
                            const int ic[3] = {x, y, z};
                            Real d2 = 0;
                            for (int a = 0; a < 3; ++a) {
                                // the edge cells extend to infinity: a particle past the box is
                                // clamped into them (cellOf)
                                const Real b0 = ic[a] == 0 ? -HUGE_VAL : lo[a] + ic[a] * cell - eps;
                                const Real b1 = ic[a] == n[a] - 1 ? HUGE_VAL : lo[a] + (ic[a] + 1) * cell + eps;
                                const Real v = centre[k][a];
                                const Real g = v < b0 ? b0 - v : (v > b1 ? v - b1 : Real(0));
                                d2 += g * g;
                            }
                            if (d2 >= L2) continue;
                            const std::size_t c = (std::size_t(z) * n[1] + y) * n[0] + x;
                            if (pass == 0) ++start[c + 1];
                            else slot[fill[c]++] = std::uint32_t(k);
                        }
            }
        }
    }

    // The cell of x (clamped to the grid, as the lists' edge cells reach past it).
    std::size_t cellOf(const Vec3& x) const {
        std::size_t c = 0;
        for (int a = 2; a >= 0; --a) {
            const Real t = (x[a] - lo[a]) * invCell;
            // NaN and far-out positions are clamped (the comparison first: no overflow of int)
            const int i = !(t > 0) ? 0 : (t >= Real(n[a]) ? n[a] - 1 : int(t));
            c = c * std::size_t(n[a]) + std::size_t(i);
        }
        return c;
    }
};

} // namespace sph::integral
