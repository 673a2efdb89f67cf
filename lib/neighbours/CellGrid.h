#pragma once
// Cell-linked list (DualSPHysics style): square/cubic cells of 1/k of the search radius over
// the fixed domain, particles sorted by cell with a stable counting sort so that each cell's
// particles are contiguous in memory. A particle's neighbours lie in the (2k+1)^D cells around
// its own; cells are numbered with x fastest, so the 2k+1 cells of one stencil row form one
// contiguous particle range. k = 1 (cells one radius wide) tests 27 cell volumes of radius^3
// in 3-D; k = 2 tests 15.6 of them, 42 % fewer candidate pairs for 25 ranges instead of 9.
// One sort serves every term of every force evaluation of a step.

#include "core/Config.h"
#include "core/Vec.h"

#include <cstdint>
#include <vector>

namespace sph {

template <int D>
class CellGrid {
public:
    // Cells of size >= radius / cellsPerRadius covering [lo, hi]; pairs closer than radius are
    // always in neighbouring stencil cells.
    void setup(const Vec<D>& lo, const Vec<D>& hi, Real radius, int cellsPerRadius = 1);

    // Stable counting sort of positions into cells. On return perm[k] is the old index of the
    // particle that goes to position k, and cellStart() is valid for the sorted order.
    // Every position must lie inside [lo, hi] (the caller excludes the others first).
    void sort(const std::vector<Vec<D>>& x, std::vector<std::uint32_t>& perm);
    // The same, keeping each particle's cell (unsorted order) in `cells`, a scratch array the
    // caller owns (markCellsOf() uses them).
    void sort(const std::vector<Vec<D>>& x, std::vector<std::uint32_t>& perm, std::vector<std::int64_t>& cells);

    Real cellSize() const { return cellSize_; }
    int cellsPerRadius() const { return k_; }
    std::int64_t cellCount() const { return nCells_; }
    const int* cellsPerAxis() const { return n_; }
    const std::vector<std::uint32_t>& cellStart() const { return start_; }

    // Cell axes are the grid's own (cells numbered with axis 0 fastest); grid axis a holds the
    // position component component(a), by default a itself (setSlowAxis).
    SPH_HOST_DEVICE int coord(const Vec<D>& x, int axis) const { return coordOf(x[comp_[axis]], axis); }
    // The cell coordinate along grid axis `axis` of the position component value `value`.
    SPH_HOST_DEVICE int coordOf(Real value, int axis) const {
        int c = static_cast<int>((value - lo_[axis]) * invCell_);
        return c < 0 ? 0 : (c >= n_[axis] ? n_[axis] - 1 : c);
    }
    int component(int axis) const { return comp_[axis]; }

    // Makes position component `axis` the grid's last (slowest) axis, the others keeping their
    // order: the single-evaluation pair loops cut the domain into strips along the last axis
    // (CellStrips.h), and two threads share the work of a scene evenly only if it spans many
    // strips. Renumbers the cells; call before sort(). Same cells, same pairs: only the order
    // of particles and pairs, and so the round-off, changes.
    void setSlowAxis(int axis);
    int slowAxis() const { return comp_[D - 1]; }

    std::int64_t cellOf(const Vec<D>& x) const {
        std::int64_t c = coord(x, D - 1);
        for (int a = D - 2; a >= 0; --a) c = c * n_[a] + coord(x, a);
        return c;
    }

    // Calls fn(begin, end) for each contiguous range of particles in the cells adjacent to the
    // cell containing xi (including it). Ranges are visited in a fixed order (deterministic).
    template <class Fn>
    SPH_HOST_DEVICE void forEachNeighbourRange(const Vec<D>& xi, Fn&& fn) const {
        const std::uint32_t* s = start_.data();
        forEachStencilRow(xi, [&](std::int64_t c0, std::int64_t c1) { fn(s[c0], s[c1 + 1]); });
    }

    // Marks the cells holding a particle for which keep(index) is true, from the cells that
    // sort(x, perm, cells) kept (index in the unsorted order). anyMarkedNear tells whether any
    // cell of the stencil around x is marked: a DBC wall particle with no fluid cell around it
    // has no interaction at all.
    template <class Keep>
    void markCellsOf(const std::vector<std::int64_t>& cells, Keep keep) {
        marked_.assign(static_cast<std::size_t>(nCells_), 0);
        for (std::size_t i = 0; i < cells.size(); ++i)
            if (keep(i)) marked_[static_cast<std::size_t>(cells[i])] = 1;
    }
    bool anyMarkedNear(const Vec<D>& x) const {
        if (marked_.empty()) return true;  // nothing marked yet: assume every cell may matter
        bool any = false;
        const std::uint8_t* m = marked_.data();
        forEachStencilRow(x, [&](std::int64_t row0, std::int64_t row1) {
            for (std::int64_t c = row0; c <= row1; ++c) any |= m[c] != 0;
        });
        return any;
    }

    // anyMarkedNear for every point of cell c (the stencil of a cell is that of its points).
    bool anyMarkedAroundCell(std::int64_t c) const {
        if (marked_.empty()) return true;
        bool any = false;
        const std::uint8_t* m = marked_.data();
        int cc[D];
        cellCoords(c, cc);
        forEachStencilRowAt(cc, [&](std::int64_t row0, std::int64_t row1) {
            for (std::int64_t r = row0; r <= row1; ++r) any |= m[r] != 0;
        });
        return any;
    }

    // The forward half of the stencil of cell c, for loops that take each pair once (Newton's
    // third law, physics/ForceEvaluation.h): the stencil cells numbered after c. A pair of
    // particles i < j (sorted order) closer than the radius has j either in c's own row after
    // i, or in one of the later rows of the stencil, never before i. Writes the particle ranges
    // [begin[r], end[r]): range 0 is c's own stencil row from the first particle of c (the
    // caller starts it after i), the others are the full stencil rows after it (k rows in 2-D,
    // k + k (2k + 1) in 3-D). Returns their count (at most maxForwardRanges()).
    int maxForwardRanges() const { return 1 + k_ + (D == 3 ? k_ * (2 * k_ + 1) : 0); }
    int forwardRanges(std::int64_t c, std::uint32_t* begin, std::uint32_t* end) const {
        const std::uint32_t* s = start_.data();
        const int k = k_;
        int cc[D];
        cellCoords(c, cc);
        const int x0 = cc[0] - k > 0 ? cc[0] - k : 0, x1 = cc[0] + k < n_[0] ? cc[0] + k : n_[0] - 1;
        const int y0 = cc[1] - k > 0 ? cc[1] - k : 0, y1 = cc[1] + k < n_[1] ? cc[1] + k : n_[1] - 1;
        const std::int64_t layer = c - (c % (std::int64_t(n_[0]) * n_[1]));   // first cell of c's layer (0 in 2-D)
        int m = 0;
        begin[m] = s[c];
        end[m++] = s[c - cc[0] + x1 + 1];
        for (int y = cc[1] + 1; y <= y1; ++y) {
            const std::int64_t row = layer + std::int64_t(y) * n_[0];
            begin[m] = s[row + x0];
            end[m++] = s[row + x1 + 1];
        }
        if constexpr (D == 3) {
            const int z1 = cc[2] + k < n_[2] ? cc[2] + k : n_[2] - 1;
            for (int z = cc[2] + 1; z <= z1; ++z)
                for (int y = y0; y <= y1; ++y) {
                    const std::int64_t row = (std::int64_t(z) * n_[1] + y) * n_[0];
                    begin[m] = s[row + x0];
                    end[m++] = s[row + x1 + 1];
                }
        } else {
            (void)y0;
        }
        return m;
    }

    // forwardRanges clipped to the cells that meet the box |x - xi|_inf <= R (the variable-h
    // loop: a refined particle's partners lie in a few of the cells sized for the largest
    // support). Same ranges, in the same order, each one shortened or left out; the cell
    // of c itself is always kept (range 0 starts at its first particle).
    int forwardRangesWithin(std::int64_t c, const Vec<D>& xi, Real R, std::uint32_t* begin, std::uint32_t* end) const {
        const std::uint32_t* s = start_.data();
        const int k = k_;
        int cc[D], lo[D], hi[D];
        cellCoords(c, cc);
        for (int a = 0; a < D; ++a) {
            const Real xa = xi[comp_[a]];
            const int l = coordOf(xa - R, a), u = coordOf(xa + R, a);
            lo[a] = l > cc[a] - k ? (l < cc[a] ? l : cc[a]) : cc[a] - k;   // in [cc - k, cc]
            hi[a] = u < cc[a] + k ? (u > cc[a] ? u : cc[a]) : cc[a] + k;   // in [cc, cc + k]
        }
        const std::int64_t layer = c - (c % (std::int64_t(n_[0]) * n_[1]));   // first cell of c's layer (0 in 2-D)
        int m = 0;
        begin[m] = s[c];
        end[m++] = s[c - cc[0] + hi[0] + 1];
        for (int y = cc[1] + 1; y <= hi[1]; ++y) {
            const std::int64_t row = layer + std::int64_t(y) * n_[0];
            begin[m] = s[row + lo[0]];
            end[m++] = s[row + hi[0] + 1];
        }
        if constexpr (D == 3) {
            for (int z = cc[2] + 1; z <= hi[2]; ++z)
                for (int y = lo[1]; y <= hi[1]; ++y) {
                    const std::int64_t row = (std::int64_t(z) * n_[1] + y) * n_[0];
                    begin[m] = s[row + lo[0]];
                    end[m++] = s[row + hi[0] + 1];
                }
        }
        return m;
    }

    // Cells per layer of the last (slowest) axis: layer L holds cells [L, L + 1) * layerCells().
    std::int64_t layerCells() const { return nCells_ / n_[D - 1]; }

private:
    void cellCoords(std::int64_t c, int* cc) const {
        for (int a = 0; a < D; ++a) {
            cc[a] = static_cast<int>(c % n_[a]);
            c /= n_[a];
        }
    }

    // Calls fn(first, last) with the first and last cell index of each stencil row around x.
    template <class Fn>
    void forEachStencilRow(const Vec<D>& xi, Fn&& fn) const {
        int cc[D];
        for (int a = 0; a < D; ++a) cc[a] = coord(xi, a);
        forEachStencilRowAt(cc, fn);
    }
    // The same around the cell with coordinates cc.
    template <class Fn>
    void forEachStencilRowAt(const int* cc, Fn&& fn) const {
        const int k = k_;
        const int cx = cc[0];
        const int x0 = cx - k > 0 ? cx - k : 0;
        const int x1 = cx + k < n_[0] ? cx + k : n_[0] - 1;
        const int cy = cc[1];
        const int y0 = cy - k > 0 ? cy - k : 0, y1 = cy + k < n_[1] ? cy + k : n_[1] - 1;
        if constexpr (D == 2) {
            for (int y = y0; y <= y1; ++y) fn(std::int64_t(y) * n_[0] + x0, std::int64_t(y) * n_[0] + x1);
        } else {
            const int cz = cc[2];
            const int z0 = cz - k > 0 ? cz - k : 0, z1 = cz + k < n_[2] ? cz + k : n_[2] - 1;
            for (int z = z0; z <= z1; ++z)
                for (int y = y0; y <= y1; ++y) {
                    const std::int64_t row = (std::int64_t(z) * n_[1] + y) * n_[0];
                    fn(row + x0, row + x1);
                }
        }
    }

    std::vector<std::uint8_t> marked_;
    Vec<D> loPhysical_{};
    int nPhysical_[D] = {};
    int comp_[D] = {};                   // position component of each grid axis
    Real lo_[D] = {};                    // lower corner along each grid axis
    Real cellSize_ = 0, invCell_ = 0;
    int k_ = 1;
    int n_[D] = {};
    std::int64_t nCells_ = 0;
    std::vector<std::uint32_t> start_;   // nCells + 1 offsets into the sorted order
    std::vector<std::uint32_t> fill_;    // scratch: next free slot of each cell
};

} // namespace sph
