#pragma once
// The race-free schedule of the single-evaluation pair loops (physics/ForceEvaluation.h,
// physics/ForceEvaluationIntegral.h): strips of cell layers of the grid's last axis, each one search
// radius (cellsPerRadius layers) thick. A pair found from a particle of strip s through its
// forward half-stencil (CellGrid::forwardRanges) has its partner in strip s or s + 1, so the
// even strips can run concurrently, then the odd ones; inside a strip the order is fixed, so
// a particle's sums take the same terms in the same order for any number of threads.

#include "neighbours/CellGrid.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace sph {

template <int D>
class CellStrips {
public:
    explicit CellStrips(const CellGrid<D>& grid)
        : k_(grid.cellsPerRadius()), layers_(grid.cellsPerAxis()[D - 1]),
          layerCells_(grid.layerCells()), count_((layers_ + k_ - 1) / k_), start_(grid.cellStart().data()) {}

    int count() const { return count_; }
    // First cell of strip s; firstCell(count()) is one past the last cell.
    std::int64_t firstCell(int s) const { return std::int64_t(std::min(s * k_, layers_)) * layerCells_; }
    // Particles of strip s are [firstParticle(s), firstParticle(s + 1)) in the sorted order
    // (valid while the grid's sort is).
    std::uint32_t firstParticle(int s) const { return start_[firstCell(s)]; }
    std::uint32_t particleCount(int s) const { return firstParticle(s + 1) - firstParticle(s); }

private:
    int k_;
    int layers_;
    std::int64_t layerCells_;
    int count_;
    const std::uint32_t* start_;
};

// The position component the strips run along, for work spread over the box [lo, hi] (the
// fluid's bounding box): the last component while the box spans at least kStripsEnough strips
// along it, else the component it spans the most strips along, so that each phase of
// runCellStrips has tasks enough for the threads to share (a SPHERIC 2 tank is 0.55 m of water
// over 3.2 m: five strips along the vertical, and two threads with two or three tasks per
// phase). A change of axis changes the order of the sums, so the round-off: the threshold keeps
// the last axis wherever it already balances (tall tanks, the dam breaks' first half), and it
// depends on the box alone, not on the number of threads, so 1 and 2 threads choose the same
// and a restarted run chooses as the uninterrupted one did. Ties go to the last component.
inline constexpr long kStripsEnough = 16;
template <int D>
int bestStripAxis(const CellGrid<D>& grid, const Vec<D>& lo, const Vec<D>& hi) {
    const Real stripWidth = grid.cellsPerRadius() * grid.cellSize();
    auto stripsAlong = [&](int a) { return hi[a] > lo[a] ? static_cast<long>((hi[a] - lo[a]) / stripWidth) : 0L; };
    if (stripsAlong(D - 1) >= kStripsEnough) return D - 1;
    int best = D - 1;
    long bestStrips = -1;
    for (int a = D - 1; a >= 0; --a) {
        const long n = stripsAlong(a);
        if (n > bestStrips) {
            bestStrips = n;
            best = a;
        }
    }
    return best;
}

// The three phases of a single-evaluation loop over `strips` strips. Call it inside an
// `omp parallel` region (its loops are orphaned `omp for` work-sharing loops), with lambdas
// made inside that region so that they update the threads' own reduction variables:
//   zero(s):   clear the sums of strip s's particles;
//   pairs(s):  add each pair found from strip s to both of its particles;
//   finish(s): complete strip s's particles, once strips s and s - 1 have added their pairs;
//   cost(s):   an estimate of the work of pairs(s) (its particle count).
// An even strip clears itself and the next strip before its pairs: in that phase no other
// task writes to either. Inside a phase the tasks write to disjoint strips, so the order they
// run in does not change any sum: the costliest go first (longest-processing-time order), so
// that the threads finish a phase together instead of one waiting for the other's last strip.
template <class Zero, class Pairs, class Finish, class Cost>
void runCellStrips(int strips, Zero&& zero, Pairs&& pairs, Finish&& finish, Cost&& cost) {
    const int nEven = (strips + 1) / 2, nOdd = strips / 2 + 1;
    // every thread builds the same order (no synchronisation needed; a few hundred strips at most)
    std::vector<int> even(static_cast<std::size_t>(nEven)), odd(static_cast<std::size_t>(nOdd));
    std::vector<long long> costOf(static_cast<std::size_t>(strips) + 1);
    for (int s = 0; s < strips; ++s) costOf[static_cast<std::size_t>(s)] = static_cast<long long>(cost(s));
    costOf[static_cast<std::size_t>(strips)] = 0;
    auto byCost = [&](std::vector<int>& order, int first) {   // strips first, first + 2, ...
        for (std::size_t q = 0; q < order.size(); ++q) order[q] = static_cast<int>(q);
        auto c = [&](int q) { const int s = first + 2 * q; return s >= 0 && s < strips ? costOf[static_cast<std::size_t>(s)] : 0LL; };
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return c(a) > c(b); });
    };
    byCost(even, 0);
    byCost(odd, -1);
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < nEven; ++k) {
        const int s = 2 * even[static_cast<std::size_t>(k)];
        zero(s);
        if (s + 1 < strips) zero(s + 1);
        pairs(s);
    }
    // odd strips t, each finishing t and t + 1 (t = -1 finishes strip 0)
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < nOdd; ++k) {
        const int t = 2 * odd[static_cast<std::size_t>(k)] - 1;
        if (t >= 0) {
            pairs(t);
            finish(t);
        }
        if (t + 1 < strips) finish(t + 1);
    }
}

// The same with each strip's particle count as its cost.
template <int D, class Zero, class Pairs, class Finish>
void runCellStrips(const CellStrips<D>& strips, Zero&& zero, Pairs&& pairs, Finish&& finish) {
    runCellStrips(strips.count(), zero, pairs, finish, [&](int s) { return strips.particleCount(s); });
}

} // namespace sph
