#pragma once
// Particle-splitting stencils (Feldman & Bonet 2007; Vacondio et al. 2013): the positions of the
// daughter particles relative to their mother. A stencil is a list of directions, each a unit
// vector or the zero vector (a daughter at the mother's position); the daughter k sits at
//   x_k = x_m + eps * h * dir_k,
// and carries h_k = alpha * h and m_k = lambda_k * m (lambda from SplittingWeights.h).
//
//   square       2-D,  4 daughters on the diagonals (+-1, +-1)/sqrt(2), no centre daughter
//   hexagonal    2-D,  1 centre + 6 on a regular hexagon (angles k pi/3)
//   cube         3-D,  1 centre + 8 on the cube vertices (+-1, +-1, +-1)/sqrt(3)
//   icosahedron  3-D,  1 centre + 12 on the icosahedron vertices (0, +-1, +-phi) and cyclic
//   dodecahedron 3-D,  1 centre + 20 on the dodecahedron vertices (for comparison with the seed)
// The centre daughter, where there is one, is always entry 0.

#include "core/Config.h"
#include "core/Vec.h"

#include <array>
#include <string>
#include <vector>

namespace sph {

enum class StencilType { Square, Hexagonal, Cube, Icosahedron, Dodecahedron };

struct SplittingStencil {
    StencilType type;
    std::string name;
    int dim;                                 // 2 or 3
    std::vector<std::array<Real, 3>> dirs;   // unit vectors or zero; z = 0 in 2-D

    int size() const { return static_cast<int>(dirs.size()); }
    bool hasCentre() const;

    // Daughter offsets x_k - x_m = eps * h * dir_k.
    std::vector<std::array<Real, 3>> offsets(Real eps, Real h) const;

    template <int D>
    std::vector<Vec<D>> offsetsVec(Real eps, Real h) const {
        std::vector<Vec<D>> out;
        out.reserve(dirs.size());
        for (const auto& d : dirs) {
            Vec<D> v;
            for (int c = 0; c < D; ++c) v[c] = eps * h * d[c];
            out.push_back(v);
        }
        return out;
    }
};

SplittingStencil makeSplittingStencil(StencilType type);
// Throws std::invalid_argument for an unknown name.
SplittingStencil makeSplittingStencil(const std::string& name);
// All stencil names, 2-D first.
std::vector<std::string> splittingStencilNames();

} // namespace sph
