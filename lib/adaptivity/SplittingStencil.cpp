#include "adaptivity/SplittingStencil.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sph {

namespace {

void addNormalised(std::vector<std::array<Real, 3>>& dirs, Real x, Real y, Real z) {
    const Real n = std::sqrt(x * x + y * y + z * z);
    dirs.push_back({x / n, y / n, z / n});
}

} // namespace

bool SplittingStencil::hasCentre() const {
    for (const auto& d : dirs)
        if (d[0] == 0 && d[1] == 0 && d[2] == 0) return true;
    return false;
}

std::vector<std::array<Real, 3>> SplittingStencil::offsets(Real eps, Real h) const {
    std::vector<std::array<Real, 3>> out;
    out.reserve(dirs.size());
    for (const auto& d : dirs) out.push_back({eps * h * d[0], eps * h * d[1], eps * h * d[2]});
    return out;
}

SplittingStencil makeSplittingStencil(StencilType type) {
    SplittingStencil s{type, "", 0, {}};
    const Real phi = std::numbers::phi;
    switch (type) {
    case StencilType::Square:
        s.name = "square";
        s.dim = 2;
        for (int sx : {1, -1})
            for (int sy : {1, -1}) addNormalised(s.dirs, sx, sy, 0);
        break;
    case StencilType::Hexagonal:
        s.name = "hexagonal";
        s.dim = 2;
        s.dirs.push_back({0, 0, 0});
        for (int k = 0; k < 6; ++k) {
            const Real a = k * std::numbers::pi / 3;
            s.dirs.push_back({std::cos(a), std::sin(a), 0});
        }
        break;
    case StencilType::Cube:
        s.name = "cube";
        s.dim = 3;
        s.dirs.push_back({0, 0, 0});
        for (int sx : {1, -1})
            for (int sy : {1, -1})
                for (int sz : {1, -1}) addNormalised(s.dirs, sx, sy, sz);
        break;
    case StencilType::Icosahedron:
        s.name = "icosahedron";
        s.dim = 3;
        s.dirs.push_back({0, 0, 0});
        // (0, +-1, +-phi) and its cyclic permutations.
        for (Real a : {Real(1), Real(-1)})
            for (Real b : {phi, -phi}) {
                addNormalised(s.dirs, 0, a, b);
                addNormalised(s.dirs, a, b, 0);
                addNormalised(s.dirs, b, 0, a);
            }
        break;
    case StencilType::Dodecahedron:
        s.name = "dodecahedron";
        s.dim = 3;
        s.dirs.push_back({0, 0, 0});
        for (int sx : {1, -1})
            for (int sy : {1, -1})
                for (int sz : {1, -1}) addNormalised(s.dirs, sx, sy, sz);
        // (0, +-1/phi, +-phi) and its cyclic permutations.
        for (Real a : {1 / phi, -1 / phi})
            for (Real b : {phi, -phi}) {
                addNormalised(s.dirs, 0, a, b);
                addNormalised(s.dirs, a, b, 0);
                addNormalised(s.dirs, b, 0, a);
            }
        break;
    }
    return s;
}

SplittingStencil makeSplittingStencil(const std::string& name) {
    for (StencilType t : {StencilType::Square, StencilType::Hexagonal, StencilType::Cube, StencilType::Icosahedron,
                          StencilType::Dodecahedron}) {
        SplittingStencil s = makeSplittingStencil(t);
        if (s.name == name) return s;
    }
    throw std::invalid_argument("unknown splitting stencil '" + name +
                                "' (square, hexagonal, cube, icosahedron, dodecahedron)");
}

std::vector<std::string> splittingStencilNames() {
    return {"square", "hexagonal", "cube", "icosahedron", "dodecahedron"};
}

} // namespace sph
