#pragma once
// Signed distance to the wall surface on a background grid (LUST, docs/boundary-conditions.md):
// positive in the fluid, negative in the solid, built once at start-up from the wall particles'
// positions, normals and distances (core/BoundaryParticleData.h) and then only interpolated.
//
// Construction: wall particle w stands for the surface point s_w = x_w + d_w n_w and the local
// plane through s_w with normal n_w (pointing into the fluid). A grid node x takes the signed
// distance to the plane of the NEAREST surface point, phi(x) = (x - s_w) . n_w. On a flat wall
// this is the exact signed distance (so the bilinear / trilinear interpolation of it is exact
// too); near an edge or corner the nearest point's plane switches with the side the node is
// on, which keeps the sign right on both sides of a concave fluid corner (surface points that
// do not lie on the fluid side are dropped first: a box's corner-block particles project onto
// one face's plane inside the other face's wall; see build()). Nodes farther than `reach` from
// every surface point get +reach: only the sign and the fact phi >= reach matter there (the
// LUST stencil is never asked that far from a wall). The nearest point's plane makes phi
// smaller than the true distance beyond a convex solid corner (a wedge tip), sign still right.
// Values are stored as float: phi is needed to ~1e-7 m at most, and it halves the memory of
// the 3-D grid (cells of dp/2).

#include "core/Config.h"
#include "core/Vec.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace sph {

template <int D>
class WallDistanceField {
public:
    // Nodes lo + i cell (i = 0..n) cover [lo, hi]; surface points from the wall particles.
    // probe (dp/2 on the case lattice; 0 = keep every point): a surface point s_w with a wall
    // particle within probe/4 of s_w + probe n_w is not on the fluid side and is dropped.
    void build(const std::vector<Vec<D>>& wallX, const std::vector<Vec<D>>& normal, const std::vector<Real>& distance,
               const Vec<D>& lo, const Vec<D>& hi, Real cell, Real reach, Real probe);

    bool empty() const { return phi_.empty(); }
    Real cellSize() const { return cell_; }
    Real reach() const { return reach_; }
    std::size_t nodeCount() const { return phi_.size(); }
    const int* nodesPerAxis() const { return n_; }
    Real node(const int* idx) const { return phi_[flat(idx)]; }

    // Multilinear interpolation of the node values (clamped to the grid: linear extrapolation
    // from the edge cell outside it). Branch-free apart from the clamps.
    SPH_HOST_DEVICE Real value(const Vec<D>& x) const {
        int i[D];
        Real f[D];
        for (int k = 0; k < D; ++k) {
            const Real t = (x[k] - lo_[k]) * invCell_;
            int c = static_cast<int>(std::floor(t));
            c = c < 0 ? 0 : (c > n_[k] - 2 ? n_[k] - 2 : c);
            i[k] = c;
            f[k] = t - Real(c);
        }
        const float* p = phi_.data();
        if constexpr (D == 2) {
            const std::size_t b = std::size_t(i[1]) * n_[0] + i[0];
            const Real v0 = p[b] + f[0] * (p[b + 1] - p[b]);
            const Real v1 = p[b + n_[0]] + f[0] * (p[b + n_[0] + 1] - p[b + n_[0]]);
            return v0 + f[1] * (v1 - v0);
        } else {
            const std::size_t sy = n_[0], sz = std::size_t(n_[0]) * n_[1];
            const std::size_t b = i[2] * sz + i[1] * sy + i[0];
            auto row = [&](std::size_t o) { return Real(p[o]) + f[0] * (Real(p[o + 1]) - Real(p[o])); };
            const Real v00 = row(b), v10 = row(b + sy), v01 = row(b + sz), v11 = row(b + sy + sz);
            const Real v0 = v00 + f[1] * (v10 - v00), v1 = v01 + f[1] * (v11 - v01);
            return v0 + f[2] * (v1 - v0);
        }
    }

private:
    std::size_t flat(const int* idx) const {
        std::size_t c = idx[D - 1];
        for (int a = D - 2; a >= 0; --a) c = c * n_[a] + idx[a];
        return c;
    }

    std::vector<float> phi_;
    Vec<D> lo_{};
    Real cell_ = 0, invCell_ = 0, reach_ = 0;
    int n_[D] = {};
};

} // namespace sph
