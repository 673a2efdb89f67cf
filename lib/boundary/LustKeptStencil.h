#pragma once
// Which points of the LUST stencil lie in the solid, tabulated per lattice node once at
// start-up (docs/performance.md, "LUST against DBC"). A fluid particle's stencil is anchored to
// the case-lattice point nearest to it (boundary/LustStencil.h), and whether stencil point q
// lies in the solid, phi(centre + o_q) < 0, depends on that node alone: the walls are fixed. So
// each node keeps a bit mask of its solid offsets, and the pair loop tests only those against
// the kernel support of x_i and interpolates the distance grid only at the ones inside it.
// Before, every near-wall particle tested all stencil points against the support (179 in 3-D at
// h/dp 1.3) and interpolated the grid at the 80 or so inside it, every step; now it tests the
// 50 or so solid ones and interpolates at the 25 or so it keeps.
//
// Only the nodes that can anchor a near-wall particle are listed: phi(node) in
// (-dp, nearWall + dp) (a particle with 0 <= phi(x_i) < nearWall lies within dp sqrt(D)/2 of its
// node). For any other node, or a node outside the lattice box, find() answers "not listed" and
// addLustFictitious tests the whole stencil as before: the table changes the cost, never a
// result (LustKept.TableEqualsDirectSelection in tests/boundary/LustTest.cpp). Memory: 4 bytes
// per lattice node of the box and 8 bytes per 64 stencil points per listed node (0.95 MB for
// the damBreak3D tutorial at dp 0.03, 17,960 particles; the distance grid is 2.8 MB).

#include "boundary/LustStencil.h"
#include "boundary/WallDistanceField.h"

#include <cstdint>
#include <vector>

namespace sph {

template <int D>
class LustKeptStencil {
public:
    // The solid offsets of one node: bit q % 64 of mask[q / 64]; mask null: not listed.
    struct Span {
        const std::uint64_t* mask = nullptr;
        int words = 0;
    };

    // Lists the nodes anchor + dp m of the lattice that cover [lo, hi] (the distance grid's box).
    void build(const WallDistanceField<D>& field, const LustStencil<D>& stencil, const Vec<D>& anchor, Real dp,
               const Vec<D>& lo, const Vec<D>& hi, Real nearWall);

    // m: the node's lattice coordinates (nearbyint((x - anchor) / dp), integer-valued).
    SPH_HOST_DEVICE Span find(const Real* m) const {
        std::size_t node = 0;
        for (int k = D - 1; k >= 0; --k) {
            const long c = long(m[k]) - mLo_[k];
            if (c < 0 || c >= n_[k]) return Span{};
            node = node * std::size_t(n_[k]) + std::size_t(c);
        }
        const std::int32_t r = row_[node];
        if (r < 0) return Span{};
        return Span{mask_.data() + std::size_t(r) * std::size_t(words_), words_};
    }

    std::size_t nodeCount() const { return row_.size(); }
    std::size_t listedCount() const { return words_ > 0 ? mask_.size() / std::size_t(words_) : 0; }
    std::size_t bytes() const { return row_.size() * sizeof(std::int32_t) + mask_.size() * sizeof(std::uint64_t); }

private:
    std::vector<std::int32_t> row_;     // per node: its row of mask_, -1 where not listed
    std::vector<std::uint64_t> mask_;   // words_ per listed node
    int words_ = 0;
    long mLo_[D] = {};
    int n_[D] = {};
};

} // namespace sph
