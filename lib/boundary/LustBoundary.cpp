#include "boundary/LustBoundary.h"

#include "core/InputError.h"

#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

namespace sph {

namespace {
constexpr std::uint8_t kWall = static_cast<std::uint8_t>(ParticleType::wall);
constexpr std::uint8_t kFluid = static_cast<std::uint8_t>(ParticleType::fluid);
} // namespace

template <int D>
void LustBoundary<D>::build(const ParticleSet<D>& P, const BoundaryParticleData<D>& walls, Real dp, Real support,
                            const PhysicsParameters<D>& prm, const Vec<D>& lo, const Vec<D>& hi) {
    std::unordered_map<std::int64_t, std::size_t> byId;
    byId.reserve(walls.size());
    for (std::size_t w = 0; w < walls.size(); ++w) byId.emplace(walls.id[w], w);
    std::vector<Vec<D>> x, n;
    std::vector<Real> d;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != kWall) continue;
        auto it = byId.find(P.id[i]);
        if (it == byId.end())
            throw RunError("wall particle " + std::to_string(P.id[i]) +
                           " has no normal in constant/boundaryParticles.h5: re-run sphPreProcess");
        x.push_back(P.x[i]);
        n.push_back(walls.normal[it->second]);
        d.push_back(walls.distance[it->second]);
    }
    Vec<D> a = lo, b = hi;
    for (int k = 0; k < D; ++k) {
        a[k] -= support;
        b[k] += support;
    }
    // cells of dp/2: phi is exact on flat walls (linear), and at the first fluid point of a box
    // corner the interpolated distance is 0.08 dp short (docs/boundary-conditions.md)
    field_.build(x, n, d, a, b, Real(0.5) * dp, 2 * support + dp, Real(0.5) * dp);
    // anchored stencil: every lattice offset that can come within the support of x_i
    stencil_ = makeLustStencil<D>(dp, support + Real(0.5) * std::sqrt(Real(D)) * dp + Real(1e-9) * dp, true);
    support_ = support;
    in_ = LustInput<D>{};
    in_.field = &field_;
    in_.offset = stencil_.offset.data();
    in_.count = int(stencil_.offset.size());
    if (!x.empty()) in_.anchor = x.front();   // wall particles stand on the case lattice
    in_.dp = dp;
    in_.volume = stencil_.volume;
    in_.nearWall = support;
    in_.support2 = support * support;
    in_.selfR2 = Real(1e-18) * support * support;
    in_.dMin = Real(0.25) * dp;
    in_.rho0 = prm.rho0;
    in_.invGamma = 1 / prm.gamma;
    in_.B = prm.B;
    in_.gravity = prm.gravity;
    // the walls are fixed: which stencil points of a lattice node lie in the solid is listed
    // once here instead of interpolated every step (boundary/LustKeptStencil.h)
    kept_.build(field_, stencil_, in_.anchor, dp, a, b, in_.nearWall);
    in_.kept = &kept_;
}

template <int D>
const LustInput<D>& LustBoundary<D>::input(std::size_t n) {
    wallAcc_.resize(n);
    in_.wallAcc = wallAcc_.data();
    return in_;
}

template <int D>
std::vector<Vec<D>> LustBoundary<D>::wallParticleForces(const ParticleSet<D>& P, const CellGrid<D>& grid) const {
    std::int64_t maxId = -1;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == kWall) maxId = std::max(maxId, P.id[i]);
    std::vector<Vec<D>> f(std::size_t(maxId + 1), Vec<D>::zero());
    if (wallAcc_.size() != P.size()) return f;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != kFluid || norm2(wallAcc_[i]) == 0) continue;
        Real best = std::numeric_limits<Real>::infinity();
        std::int64_t bestId = -1;
        grid.forEachNeighbourRange(P.x[i], [&](std::uint32_t b, std::uint32_t e) {
            for (std::uint32_t j = b; j < e; ++j) {
                if (P.type[j] != kWall) continue;
                const Real r2 = norm2(P.x[i] - P.x[j]);
                if (r2 < best) {
                    best = r2;
                    bestId = P.id[j];
                }
            }
        });
        if (bestId >= 0) f[std::size_t(bestId)] -= P.mass[i] * wallAcc_[i];
    }
    return f;
}

template class LustBoundary<2>;
template class LustBoundary<3>;

} // namespace sph
