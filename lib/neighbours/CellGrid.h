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

    Real cellSize() const { return cellSize_; }
    int cellsPerRadius() const { return k_; }
    std::int64_t cellCount() const { return nCells_; }
    const int* cellsPerAxis() const { return n_; }
    const std::vector<std::uint32_t>& cellStart() const { return start_; }

    SPH_HOST_DEVICE int coord(const Vec<D>& x, int axis) const {
        int c = static_cast<int>((x[axis] - lo_[axis]) * invCell_);
        return c < 0 ? 0 : (c >= n_[axis] ? n_[axis] - 1 : c);
    }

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

    // Marks the cells holding a particle for which keep(index) is true (after sort(); the
    // positions are the sorted ones). anyMarkedNear tells whether any cell of the stencil around
    // x is marked: a DBC wall particle with no fluid cell around it has no interaction at all.
    template <class Keep>
    void markCells(const std::vector<Vec<D>>& x, Keep keep) {
        marked_.assign(static_cast<std::size_t>(nCells_), 0);
        for (std::size_t i = 0; i < x.size(); ++i)
            if (keep(i)) marked_[static_cast<std::size_t>(cellOf(x[i]))] = 1;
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

private:
    // Calls fn(first, last) with the first and last cell index of each stencil row around x.
    template <class Fn>
    void forEachStencilRow(const Vec<D>& xi, Fn&& fn) const {
        const int k = k_;
        const int cx = coord(xi, 0);
        const int x0 = cx - k > 0 ? cx - k : 0;
        const int x1 = cx + k < n_[0] ? cx + k : n_[0] - 1;
        const int cy = coord(xi, 1);
        const int y0 = cy - k > 0 ? cy - k : 0, y1 = cy + k < n_[1] ? cy + k : n_[1] - 1;
        if constexpr (D == 2) {
            for (int y = y0; y <= y1; ++y) fn(std::int64_t(y) * n_[0] + x0, std::int64_t(y) * n_[0] + x1);
        } else {
            const int cz = coord(xi, 2);
            const int z0 = cz - k > 0 ? cz - k : 0, z1 = cz + k < n_[2] ? cz + k : n_[2] - 1;
            for (int z = z0; z <= z1; ++z)
                for (int y = y0; y <= y1; ++y) {
                    const std::int64_t row = (std::int64_t(z) * n_[1] + y) * n_[0];
                    fn(row + x0, row + x1);
                }
        }
    }

    std::vector<std::uint8_t> marked_;
    Vec<D> lo_{};
    Real cellSize_ = 0, invCell_ = 0;
    int k_ = 1;
    int n_[D] = {};
    std::int64_t nCells_ = 0;
    std::vector<std::uint32_t> start_;   // nCells + 1 offsets into the sorted order
    std::vector<std::uint32_t> cellIdx_; // scratch: cell of each particle (old order)
    std::vector<std::uint32_t> fill_;    // scratch: next free slot of each cell
};

} // namespace sph
