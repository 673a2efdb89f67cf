#include "boundary/LustKeptStencil.h"

#include <cmath>

namespace sph {

template <int D>
void LustKeptStencil<D>::build(const WallDistanceField<D>& field, const LustStencil<D>& stencil, const Vec<D>& anchor,
                               Real dp, const Vec<D>& lo, const Vec<D>& hi, Real nearWall) {
    std::size_t total = 1;
    for (int k = 0; k < D; ++k) {
        mLo_[k] = long(std::floor((lo[k] - anchor[k]) / dp));
        const long mHi = long(std::ceil((hi[k] - anchor[k]) / dp));
        n_[k] = int(std::max(1L, mHi - mLo_[k] + 1));
        total *= std::size_t(n_[k]);
    }
    const int count = int(stencil.offset.size());
    words_ = (count + 63) / 64;
    row_.assign(total, -1);
    mask_.clear();
    if (field.empty()) return;
    // the node's centre exactly as lustCentre computes it (anchor + dp * an integer-valued m)
    auto centreOf = [&](std::size_t node) {
        Vec<D> c;
        for (int k = 0; k < D; ++k) {
            const long m = mLo_[k] + long(node % std::size_t(n_[k]));
            node /= std::size_t(n_[k]);
            c[k] = anchor[k] + dp * Real(m);
        }
        return c;
    };
    // which nodes are listed (in node order), then their masks
    std::int32_t rows = 0;
    for (std::size_t node = 0; node < total; ++node) {
        const Real phiNode = field.value(centreOf(node));
        if (phiNode > -dp && phiNode < nearWall + dp) row_[node] = rows++;
    }
    mask_.assign(std::size_t(rows) * std::size_t(words_), 0);
#pragma omp parallel for schedule(static)
    for (std::size_t node = 0; node < total; ++node) {
        if (row_[node] < 0) continue;
        const Vec<D> c = centreOf(node);
        std::uint64_t* m = mask_.data() + std::size_t(row_[node]) * std::size_t(words_);
        for (int q = 0; q < count; ++q)
            if (field.value(c + stencil.offset[q]) < 0) m[q / 64] |= std::uint64_t(1) << (q % 64);
    }
}

template class LustKeptStencil<2>;
template class LustKeptStencil<3>;

} // namespace sph
