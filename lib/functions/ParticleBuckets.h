#pragma once
// A uniform bucket grid over the particles of one type (fluid, or walls), rebuilt for each
// sample: cells at least one kernel support wide over the particles' bounding box, so every
// particle whose kernel reaches a point x lies in the 3^D cells around x. Building is O(N)
// (a counting sort of indices); a query visits about 3^D cells' worth of particles instead of
// all N. Sampling 200k particles at 10 probes thus costs one pass over the particles plus a
// few thousand kernel evaluations.

#include "core/ParticleSet.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace sph {

template <int D>
class ParticleBuckets {
public:
    // Particles of type `type`; cells of size >= supportOverH * max h.
    void build(const ParticleSet<D>& P, ParticleType type, double supportOverH) {
        idx_.clear();
        start_.clear();
        count_ = 0;
        maxSupport_ = 0;
        const auto t = static_cast<std::uint8_t>(type);
        std::vector<std::uint32_t> members;
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (P.type[i] != t || !isFinite(P.x[i])) continue;
            members.push_back(static_cast<std::uint32_t>(i));
            maxSupport_ = std::max(maxSupport_, supportOverH * P.h[i]);
        }
        count_ = members.size();
        if (members.empty() || !(maxSupport_ > 0)) return;
        Vec<D> lo, hi;
        for (int k = 0; k < D; ++k) {
            lo[k] = std::numeric_limits<double>::infinity();
            hi[k] = -lo[k];
        }
        for (auto i : members)
            for (int k = 0; k < D; ++k) {
                lo[k] = std::min(lo[k], P.x[i][k]);
                hi[k] = std::max(hi[k], P.x[i][k]);
            }
        // Cells no smaller than the support; grown if the box would need far more cells than
        // there are particles (a few stray droplets far away).
        double cell = maxSupport_;
        for (;;) {
            double cells = 1;
            for (int k = 0; k < D; ++k) cells *= std::floor((hi[k] - lo[k]) / cell) + 1;
            if (cells <= 4.0 * double(members.size()) + 64) break;
            cell *= 1.5;
        }
        cell_ = cell;
        inv_ = 1 / cell;
        lo_ = lo;
        std::size_t nCells = 1;
        for (int k = 0; k < D; ++k) {
            n_[k] = static_cast<int>(std::floor((hi[k] - lo[k]) * inv_)) + 1;
            nCells *= static_cast<std::size_t>(n_[k]);
        }
        start_.assign(nCells + 1, 0);
        std::vector<std::uint32_t> cellOf(members.size());
        for (std::size_t m = 0; m < members.size(); ++m) {
            std::size_t c = 0;
            for (int k = D - 1; k >= 0; --k) {
                int ck = static_cast<int>((P.x[members[m]][k] - lo_[k]) * inv_);
                ck = std::clamp(ck, 0, n_[k] - 1);
                c = c * static_cast<std::size_t>(n_[k]) + static_cast<std::size_t>(ck);
            }
            cellOf[m] = static_cast<std::uint32_t>(c);
            ++start_[c + 1];
        }
        for (std::size_t c = 0; c < nCells; ++c) start_[c + 1] += start_[c];
        idx_.resize(members.size());
        std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
        for (std::size_t m = 0; m < members.size(); ++m) idx_[fill[cellOf[m]]++] = members[m];
    }

    std::size_t count() const { return count_; }
    bool empty() const { return idx_.empty(); }
    double maxSupport() const { return maxSupport_; }

    // Calls fn(j) for every particle j of the grid whose cell touches the support around x
    // (a superset of the particles within maxSupport() of x), in a fixed order.
    template <class Fn>
    void forEachCandidate(const Vec<D>& x, Fn&& fn) const {
        if (idx_.empty()) return;
        int c0[D], c1[D];
        for (int k = 0; k < D; ++k) {
            const double f = (x[k] - lo_[k]) * inv_;
            if (!(f > -2.0 && f < double(n_[k]) + 1.0)) return;   // far outside (or NaN)
            const int c = static_cast<int>(std::floor(f));
            c0[k] = std::max(c - 1, 0);
            c1[k] = std::min(c + 1, n_[k] - 1);
            if (c0[k] > c1[k]) return;
        }
        if constexpr (D == 2) {
            for (int y = c0[1]; y <= c1[1]; ++y) {
                const std::size_t row = std::size_t(y) * std::size_t(n_[0]);
                visit(start_[row + std::size_t(c0[0])], start_[row + std::size_t(c1[0]) + 1], fn);
            }
        } else {
            for (int z = c0[2]; z <= c1[2]; ++z)
                for (int y = c0[1]; y <= c1[1]; ++y) {
                    const std::size_t row =
                        (std::size_t(z) * std::size_t(n_[1]) + std::size_t(y)) * std::size_t(n_[0]);
                    visit(start_[row + std::size_t(c0[0])], start_[row + std::size_t(c1[0]) + 1], fn);
                }
        }
    }

private:
    template <class Fn>
    void visit(std::uint32_t b, std::uint32_t e, Fn& fn) const {
        for (std::uint32_t k = b; k < e; ++k) fn(idx_[k]);
    }

    Vec<D> lo_{};
    double cell_ = 0, inv_ = 0, maxSupport_ = 0;
    int n_[D] = {};
    std::size_t count_ = 0;
    std::vector<std::uint32_t> start_;   // cells + 1 offsets into idx_ (x fastest)
    std::vector<std::uint32_t> idx_;     // particle indices sorted by cell
};

} // namespace sph
