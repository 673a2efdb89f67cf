#include "functions/ForcesLust.h"

#include "boundary/LustBoundary.h"
#include "boundary/LustFictitious.h"
#include "boundary/LustFictitiousVariableH.h"
#include "core/InputError.h"
#include "functions/ParticleBuckets.h"
#include "io/BoundaryParticlesFile.h"
#include "kernels/CubicSpline.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"
#include "physics/ArtificialViscosity.h"
#include "physics/ForceEvaluationVariableH.h"
#include "physics/LaminarViscosity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sph {

namespace {

constexpr auto kFluid = static_cast<std::uint8_t>(ParticleType::fluid);
constexpr auto kWall = static_cast<std::uint8_t>(ParticleType::wall);

// Where the reactions go: the force of fictitious particle k on fluid particle i acts, reversed,
// on the wall particle at x_k (the stencil stands on the case lattice, as the wall particles do,
// so x_k is a wall particle's position wherever the wall's layers reach; elsewhere the nearest
// wall particle), as a DBC wall particle takes the reaction of its own pair force.
template <int D>
struct WallReactions {
    const ParticleSet<D>* walls;
    const ParticleBuckets<D>* buckets;
    Vec<D>* fp;   // per wall particle
    Vec<D>* fv;
    Real mi = 0;  // mass of the current fluid particle i
    void add(const Vec<D>& xk, const Vec<D>& ap, const Vec<D>& av) const {
        Real best = std::numeric_limits<Real>::infinity();
        std::size_t bw = walls->size();
        buckets->forEachCandidate(xk, [&](std::uint32_t w) {
            const Real r2 = norm2(xk - walls->x[w]);
            if (r2 < best || (r2 == best && w < bw)) {   // walls are in id order: ties to the lower id
                best = r2;
                bw = w;
            }
        });
        if (bw == walls->size()) return;
        fp[bw] -= mi * ap;
        fv[bw] -= mi * av;
    }
};

// Handed to addLustFictitious as the viscosity policy: called once for every kept fictitious
// particle k of i, with the pair's context. It recomputes the pair's pressure term exactly as
// addLustFictitious does (the same p_k from lustPressure, the same expression) and the case's
// viscous term into its own sum, and sends both to the wall particle at x_k = x_i - x_ik. It
// adds nothing to the acceleration addLustFictitious sums, which is then the pressure part.
template <class Viscosity, int D>
struct SplitPairs {
    Viscosity inner;
    const LustInput<D>* L;
    Real pi;
    Vec<D> xi;
    const WallReactions<D>* out;
    void addAcceleration(const PairContext<D>& c, Vec<D>&) const {
        const Real pk = lustPressure(*L, c.rhoi, pi, c.xij);
        const Vec<D> ap = (-(c.mj * (pi + pk) / (c.rhoi * c.rhoj) * c.F)) * c.xij;
        Vec<D> av = Vec<D>::zero();
        inner.addAcceleration(c, av);
        out->add(xi - c.xij, ap, av);
    }
};

template <int D>
PhysicsParameters<D> parameters(const FunctionContext& ctx) {
    PhysicsParameters<D> prm;
    prm.rho0 = ctx.rho0;
    prm.gamma = ctx.gamma;
    prm.B = ctx.B;
    prm.c0 = std::sqrt(ctx.B * ctx.gamma / ctx.rho0);
    for (int k = 0; k < D; ++k) prm.gravity[k] = ctx.gravity[k];
    prm.h = ctx.hOverDp * ctx.dp;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = ctx.viscosity.alpha;
    prm.nu = ctx.viscosity.nu;
    return prm;
}

template <int D>
Real supportOf(const FunctionContext& ctx, Real h) {
    switch (ctx.kernel) {
        case KernelType::cubicSpline: return CubicSpline<D>(h).support();
        case KernelType::quinticSpline: return QuinticSpline<D>(h).support();
        case KernelType::wendlandC2: break;
    }
    return WendlandC2<D>(h).support();
}

// Every fluid particle (indices `fluid`, in id order) through the solver's addLustFictitious
// with the case's kernel, its pair reactions sent to the wall particles (WallReactions). With
// variable resolution a particle's fictitious particles are those of the variable-h loop
// (addLustFictitiousVariableH: kernel, viscosity, eta^2 and lattice at the particle's own h and
// mass); an unrefined particle (h = h0 and the base mass) goes through addLustFictitious as before.
template <int D, class Kernel, class Viscosity>
void react(const ParticleSet<D>& P, const std::vector<std::size_t>& fluid, const LustInput<D>& L,
           const PhysicsParameters<D>& prm, const Viscosity& visc, WallReactions<D>& out) {
    const Kernel kernel(prm.h);
    const TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
    for (std::size_t t = 0; t < fluid.size(); ++t) {
        const std::size_t i = fluid[t];
        const Real rhoi = P.rho[i];
        const Real pi = eos.pressure(rhoi), ci = eos.soundSpeed(rhoi);
        Real drho = 0, mu = 0;
        Vec<D> a = Vec<D>::zero();
        out.mi = P.mass[i];
        const Real hi = P.h[i], si = prm.h / hi;
        Real sFi = si * si;
        for (int d = 0; d < D; ++d) sFi *= si;
        const Real eta2i = si == 1 ? prm.eta2 : prm.eta2 / (prm.h * prm.h) * hi * hi;   // as the loop
        const SplitPairs<Viscosity, D> split{viscosityAtH(visc, hi), &L, pi, P.x[i], &out};
        addLustFictitiousVariableH<D>(L, t, kernel, kernel.support(), si, sFi, P.mass[i], split, eos, eta2i, hi, P.x[i],
                                      P.v[i], rhoi, pi, ci, a, drho, mu);
    }
}

template <int D, class Kernel>
void withViscosity(const FunctionContext& ctx, const ParticleSet<D>& P, const std::vector<std::size_t>& fluid,
                   const LustInput<D>& L, const PhysicsParameters<D>& prm, WallReactions<D>& out) {
    // the same policy objects as the solver's force model (physics/ForceModelFactory.h)
    if (ctx.viscosity.type == ViscosityType::laminar)
        react<D, Kernel>(P, fluid, L, prm, LaminarViscosity{prm.nu}, out);
    else
        react<D, Kernel>(P, fluid, L, prm, ArtificialViscosity{prm.alpha, prm.h}, out);
}

} // namespace

template <int D>
LustWallForces<D>::LustWallForces(const FunctionContext& ctx) : ctx_(ctx) {
    const auto file = ctx.caseDir / "constant" / "boundaryParticles.h5";
    if (!std::filesystem::exists(file))
        throw RunError(file.string() + " is missing: forces with boundary lust needs the wall normals (re-run sphPreProcess)");
    if (!ctx.hasDomain)
        throw RunError("forces with boundary lust: the state file holds no domain (domainMin*/domainMax*): re-run sphPreProcess");
    data_ = readBoundaryParticles<D>(file);
}

template <int D>
LustWallForces<D>::~LustWallForces() = default;

// The wall particles do not move: the first sample's set, in id order, builds the distance
// grid exactly as the solver does (its anchor, the first wall particle, is then the lowest id
// at runtime and offline alike).
template <int D>
void LustWallForces<D>::build(const ParticleSet<D>& P) {
    std::vector<std::size_t> w;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == kWall) w.push_back(i);
    std::sort(w.begin(), w.end(), [&](std::size_t a, std::size_t b) { return P.id[a] < P.id[b]; });
    walls_ = ParticleSet<D>{};
    walls_.reserve(w.size());
    for (std::size_t i : w)
        walls_.push_back(P.x[i], P.v[i], P.rho[i], P.mass[i], P.h[i], ParticleType::wall, P.id[i], P.level[i]);
    const PhysicsParameters<D> prm = parameters<D>(ctx_);
    Vec<D> lo, hi;
    for (int k = 0; k < D; ++k) {
        lo[k] = ctx_.domainMin[k];
        hi[k] = ctx_.domainMax[k];
    }
    lust_ = std::make_unique<LustBoundary<D>>();
    lust_->build(walls_, data_, ctx_.dp, supportOf<D>(ctx_, prm.h), prm, lo, hi);
}

template <int D>
WallForces LustWallForces<D>::sum(const ParticleSet<D>& P, const std::vector<FunctionContext::WallPatch>& patches,
                                  const Vector3& cofr) {
    if (!lust_) build(P);
    const PhysicsParameters<D> prm = parameters<D>(ctx_);
    // the fluid particles the solver computes with (inside the domain), in id order: every sum
    // below runs in an order that does not depend on how the particles are stored
    std::vector<std::size_t> fluid;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != kFluid) continue;
        bool inside = true;
        for (int k = 0; k < D; ++k) inside = inside && P.x[i][k] >= ctx_.domainMin[k] && P.x[i][k] <= ctx_.domainMax[k];
        if (inside) fluid.push_back(i);
    }
    std::sort(fluid.begin(), fluid.end(), [&](std::size_t a, std::size_t b) { return P.id[a] < P.id[b]; });
    const LustInput<D>& L = lust_->input(fluid.size());
    // a fictitious particle lies within the support of a fluid particle and in the solid; the
    // wall particle nearest to it is found within one lattice step
    ParticleBuckets<D> buckets;
    buckets.build(walls_, ParticleType::wall, 2 * ctx_.dp / prm.h);
    fp_.assign(walls_.size(), Vec<D>::zero());
    fv_.assign(walls_.size(), Vec<D>::zero());
    WallReactions<D> out{&walls_, &buckets, fp_.data(), fv_.data()};
    switch (ctx_.kernel) {
        case KernelType::cubicSpline: withViscosity<D, CubicSpline<D>>(ctx_, P, fluid, L, prm, out); break;
        case KernelType::quinticSpline: withViscosity<D, QuinticSpline<D>>(ctx_, P, fluid, L, prm, out); break;
        case KernelType::wendlandC2: withViscosity<D, WendlandC2<D>>(ctx_, P, fluid, L, prm, out); break;
    }
    WallForces sum;
    for (std::size_t w = 0; w < walls_.size(); ++w) {
        bool member = false;
        for (const auto& p : patches) member = member || inPatch(p, walls_.id[w], walls_.x[w]);
        if (member) addWallForce(sum, walls_.x[w], cofr, fp_[w], fv_[w]);
    }
    return sum;
}

template class LustWallForces<2>;
template class LustWallForces<3>;

} // namespace sph
