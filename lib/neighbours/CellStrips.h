#pragma once
// The race-free schedule of the single-evaluation pair loops (physics/ForceEvaluation.h,
// physics/ForceEvaluationIntegral.h): strips of cell layers of the last axis, each one search
// radius (cellsPerRadius layers) thick. A pair found from a particle of strip s through its
// forward half-stencil (CellGrid::forwardRanges) has its partner in strip s or s + 1, so the
// even strips can run concurrently, then the odd ones; inside a strip the order is fixed, so
// a particle's sums take the same terms in the same order for any number of threads.

#include "neighbours/CellGrid.h"

#include <algorithm>
#include <cstdint>

namespace sph {

template <int D>
class CellStrips {
public:
    explicit CellStrips(const CellGrid<D>& grid)
        : k_(grid.cellsPerRadius()), layers_(grid.cellsPerAxis()[D - 1]),
          layerCells_(grid.layerCells()), count_((layers_ + k_ - 1) / k_) {}

    int count() const { return count_; }
    // First cell of strip s; firstCell(count()) is one past the last cell.
    std::int64_t firstCell(int s) const { return std::int64_t(std::min(s * k_, layers_)) * layerCells_; }

private:
    int k_;
    int layers_;
    std::int64_t layerCells_;
    int count_;
};

// The three phases of a single-evaluation loop over `strips` strips. Call it inside an
// `omp parallel` region (its loops are orphaned `omp for` work-sharing loops), with lambdas
// made inside that region so that they update the threads' own reduction variables:
//   zero(s):   clear the sums of strip s's particles;
//   pairs(s):  add each pair found from strip s to both of its particles;
//   finish(s): complete strip s's particles, once strips s and s - 1 have added their pairs.
// An even strip clears itself and the next strip before its pairs: in that phase no other
// task writes to either.
template <class Zero, class Pairs, class Finish>
void runCellStrips(int strips, Zero&& zero, Pairs&& pairs, Finish&& finish) {
#pragma omp for schedule(dynamic, 1)
    for (int q = 0; q < (strips + 1) / 2; ++q) {
        const int s = 2 * q;
        zero(s);
        if (s + 1 < strips) zero(s + 1);
        pairs(s);
    }
    // odd strips t, each finishing t and t + 1 (t = -1 finishes strip 0)
#pragma omp for schedule(dynamic, 1)
    for (int q = 0; q <= strips / 2; ++q) {
        const int t = 2 * q - 1;
        if (t >= 0) {
            pairs(t);
            finish(t);
        }
        if (t + 1 < strips) finish(t + 1);
    }
}

} // namespace sph
