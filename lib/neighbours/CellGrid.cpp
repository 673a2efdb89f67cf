#include "neighbours/CellGrid.h"

#include <cmath>
#include <stdexcept>

namespace sph {

template <int D>
void CellGrid<D>::setup(const Vec<D>& lo, const Vec<D>& hi, Real radius, int cellsPerRadius) {
    if (!(radius > 0) || cellsPerRadius < 1) throw std::invalid_argument("CellGrid: radius and cells per radius must be positive");
    k_ = cellsPerRadius;
    const Real cellSize = radius / cellsPerRadius;
    loPhysical_ = lo;
    cellSize_ = cellSize;
    invCell_ = 1 / cellSize;
    nCells_ = 1;
    for (int a = 0; a < D; ++a) {
        const Real extent = hi[a] - lo[a];
        nPhysical_[a] = extent > 0 ? static_cast<int>(std::ceil(extent * invCell_)) : 1;
        if (nPhysical_[a] < 1) nPhysical_[a] = 1;
        nCells_ *= nPhysical_[a];
    }
    if (nCells_ > (std::int64_t(1) << 31))
        throw std::runtime_error("CellGrid: domain too large for the kernel support (over 2^31 cells)");
    start_.assign(static_cast<std::size_t>(nCells_) + 1, 0);
    marked_.clear();
    setSlowAxis(D - 1);
}

template <int D>
void CellGrid<D>::setSlowAxis(int axis) {
    if (axis < 0 || axis >= D) throw std::invalid_argument("CellGrid: slow axis out of range");
    int g = 0;
    for (int a = 0; a < D; ++a)
        if (a != axis) comp_[g++] = a;
    comp_[D - 1] = axis;
    for (int a = 0; a < D; ++a) {
        n_[a] = nPhysical_[comp_[a]];
        lo_[a] = loPhysical_[comp_[a]];
    }
    marked_.clear();   // cell numbers changed: the marks are those of the next sort
}

template <int D>
void CellGrid<D>::sort(const std::vector<Vec<D>>& x, std::vector<std::uint32_t>& perm) {
    std::vector<std::int64_t> cells;
    sort(x, perm, cells);
}

template <int D>
void CellGrid<D>::sort(const std::vector<Vec<D>>& x, std::vector<std::uint32_t>& perm, std::vector<std::int64_t>& cells) {
    // Counting sort: serial, stable and O(N + cells); a few percent of a force evaluation, which
    // the pair loop dominates. The cell of each particle is computed once and kept in the
    // caller's scratch (FluidSolver lends the id-gather scratch: no per-particle array of its own).
    const std::size_t n = x.size();
    cells.resize(n);
    std::fill(start_.begin(), start_.end(), 0u);
    for (std::size_t i = 0; i < n; ++i) {
        const std::int64_t c = cellOf(x[i]);
        cells[i] = c;
        ++start_[c + 1];
    }
    for (std::int64_t c = 0; c < nCells_; ++c) start_[c + 1] += start_[c];
    perm.resize(n);
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) perm[fill_[cells[i]]++] = static_cast<std::uint32_t>(i);
}

template class CellGrid<2>;
template class CellGrid<3>;

} // namespace sph
