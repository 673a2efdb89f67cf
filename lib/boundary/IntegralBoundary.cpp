// The INTEGRAL boundary pass (boundary/IntegralBoundary.h).
#include "boundary/IntegralBoundary.h"

#include "boundary/IntegralGamma.h"
#include "boundary/IntegralSegmentClosedForm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph {

namespace {
constexpr std::uint8_t fluidType = static_cast<std::uint8_t>(ParticleType::fluid);

// Whether the foot of x on the element's plane (at signed distance d) lies on the element.
template <int D>
bool footOnElement(const Vec<D>& x, const Vec<D>* v, const Vec<D>& n, Real d) {
    const Vec<D> p = x - n * d;
    if constexpr (D == 2) {
        const Vec<D> t = v[1] - v[0];
        const Real u = dot(p - v[0], t);
        return u >= 0 && u <= dot(t, t);
    } else {
        for (int k = 0; k < 3; ++k) {   // p on the inner side of every edge
            const Vec3 e = v[(k + 1) % 3] - v[k];
            if (dot(integral::cross(e, p - v[k]), n) < 0) return false;
        }
        return true;
    }
}
} // namespace

template <int D>
IntegralBoundary<D>::IntegralBoundary(BoundaryElementSet<D> elements, const Vec<D>& lo, const Vec<D>& hi)
    : e_(std::move(elements)), lo_(lo), hi_(hi) {
    elemRadius_.resize(e_.size());
    for (std::size_t s = 0; s < e_.size(); ++s) {
        Real r = 0;
        for (int k = 0; k < D; ++k) r = std::max(r, norm(e_.vertices[s][k] - e_.centre[s]));
        elemRadius_[s] = r;
    }
}

template <int D>
void IntegralBoundary<D>::setKernel(const IntegralKernel<D>& K) {
    K_ = K;
    if constexpr (D == 2) nCoef_ = integral::kernelCoefficientCount(K_);
    // Element grid: cells one (support + largest element radius) wide, so that every element
    // with a point inside the support of x has its centre in the 3^D cells around x.
    Real rMax = 0;
    for (Real r : elemRadius_) rMax = std::max(rMax, r);
    Vec<D> lo = lo_, hi = hi_;
    for (const auto& c : e_.centre)
        for (int k = 0; k < D; ++k) {
            lo[k] = std::min(lo[k], c[k]);
            hi[k] = std::max(hi[k], c[k]);
        }
    for (int k = 0; k < D; ++k) {
        lo[k] -= K_.R;
        hi[k] += K_.R;
    }
    egrid_.setup(lo, hi, K_.R + rMax, 1);
    egrid_.sort(e_.centre, eOrder_);
}

template <int D>
const IntegralInput<D>& IntegralBoundary<D>::update(const ParticleSet<D>& P, const std::vector<Real>& p,
                                                    const CellGrid<D>& grid, const PhysicsParameters<D>& prm) {
    if (!(K_.R > 0)) throw std::logic_error("IntegralBoundary: kernel not set");
    const std::size_t n = P.size(), ne = e_.size();
    const Vec<D> g = prm.gravity;
    const Real R2 = K_.R * K_.R;
    const Real invB = 1 / prm.B, invGamma = 1 / prm.gamma;

    // 1. Wall pressure per element (Shepard + hydrostatic, clamped at 0: a wall cannot pull).
    pS_.assign(ne, 0);
    rhoS_.assign(ne, prm.rho0);
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t s = 0; s < ne; ++s) {
        const Vec<D> xs = e_.centre[s];
        Real sw = 0, swp = 0;
        grid.forEachNeighbourRange(xs, [&](std::uint32_t b, std::uint32_t en) {
            for (std::uint32_t j = b; j < en; ++j) {
                if (P.type[j] != fluidType) continue;
                const Real r2 = norm2(xs - P.x[j]);
                if (r2 >= R2) continue;
                const Real w = K_.W(std::sqrt(r2)) * P.mass[j] / P.rho[j];
                sw += w;
                swp += w * (p[j] + P.rho[j] * dot(g, xs - P.x[j]));
            }
        });
        if (sw > 0) {
            const Real ps = std::max(Real(0), swp / sw);
            pS_[s] = ps;
            rhoS_[s] = prm.rho0 * std::pow(ps * invB + 1, invGamma);
        }
    }

    // 2-3. Surface terms and gamma per fluid particle.
    Real maxId = -1;
    for (std::size_t i = 0; i < n; ++i) maxId = std::max(maxId, Real(P.id[i]));
    const std::size_t nId = std::size_t(maxId + 1);
    if (gammaById_.size() < nId) {
        gammaById_.resize(nId, 1);
        gradById_.resize(nId, Vec<D>::zero());
        xById_.resize(nId, Vec<D>::zero());
        seen_.resize(nId, 0);
    }
    const bool anchor = evaluations_ % anchorEvery_ == 0;
    ++evaluations_;
    gamma_.resize(n);
    div_.resize(n);
    gradGamma_.resize(n);
    acc_.resize(n);
    std::size_t nearWall = 0, pairs = 0, repelled = 0;
    safetyStrength_ = prm.c0 * prm.c0 / (4 * safetyDistance_);   // c0^2 / dp
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : nearWall, pairs, repelled)
    for (std::size_t i = 0; i < n; ++i) {
        gamma_[i] = 1;
        div_[i] = 0;
        gradGamma_[i] = Vec<D>::zero();
        acc_[i] = Vec<D>::zero();
        if (P.type[i] != fluidType) continue;
        const Vec<D> xi = P.x[i];
        const Vec<D> ui = P.v[i];
        const Real rhoi = P.rho[i];
        // p_i^+ = max(p_i, 0) in the surface term: a wall does not pull fluid. With p_i < 0
        // (free-surface particles of a splash) the wall term would otherwise attract the
        // particle through the wall; the fluid sum's uncancelled p_i grad gamma_i / rho_i then
        // pushes it away from the wall instead (docs/boundary-conditions.md "INTEGRAL").
        const Real pri = std::max(p[i], Real(0)) / (rhoi * rhoi);
        const auto id = std::size_t(P.id[i]);
        const bool exact = anchor || !seen_[id];
        Real defect = 0;
        Vec<D> gg = Vec<D>::zero(), S = Vec<D>::zero();
        Real T = 0;
        std::size_t np = 0;
        Real dNear = safetyDistance_;   // nearest element plane with the foot on the element
        Vec<D> nNear = Vec<D>::zero();
        egrid_.forEachNeighbourRange(xi, [&](std::uint32_t b, std::uint32_t en) {
            for (std::uint32_t k = b; k < en; ++k) {
                const std::uint32_t s = eOrder_[k];
                if (norm(xi - e_.centre[s]) - elemRadius_[s] >= K_.R) continue;
                const Vec<D>* v = e_.vertices[s].data();
                // 2-D: int_s W dS in closed form (IntegralSegmentClosedForm.h); 3-D: eq. I-8
                Vec<D> ggs;
                if constexpr (D == 2) ggs = e_.normal[s] * wIntegralSegmentClosed(K_, nCoef_, xi, v[0], v[1], e_.normal[s]);
                else ggs = gradGammaElement<D>(K_, xi, v, e_.normal[s]);
                if (exact) defect += gammaDefectElement<D>(K_, xi, v, e_.normal[s]);
                gg += ggs;
                const Real rs = rhoS_[s];
                S += ggs * (rs * (pri + pS_[s] / (rs * rs)));
                T += dot(ui, ggs);   // u_s = 0: fixed walls
                const Real ds = dot(xi - v[0], e_.normal[s]);
                if (ds < dNear && footOnElement<D>(xi, v, e_.normal[s], ds)) {
                    dNear = ds;
                    nNear = e_.normal[s];
                }
                ++np;
            }
        });
        Real gam;
        if (exact) gam = 1 - defect;
        else gam = gammaById_[id] + Real(0.5) * dot(gradById_[id] + gg, xi - xById_[id]);
        gam = std::clamp(gam, gammaMin, Real(1));
        gammaById_[id] = gam;
        gradById_[id] = gg;
        xById_[id] = xi;
        seen_[id] = 1;
        gamma_[i] = gam;
        gradGamma_[i] = gg;
        // Impermeability safeguard (Monaghan 1994's repulsive wall force, only inside dp/4 of a
        // wall; docs/boundary-conditions.md "INTEGRAL"): gamma_i acceleration (c0^2/dp)(1 - d/d0)^2 n.
        if (dNear < safetyDistance_) {
            const Real q = 1 - dNear / safetyDistance_;
            S += nNear * (gam * safetyStrength_ * q * q);
            ++repelled;
        }
        acc_[i] = S;
        div_[i] = T;
        nearWall += np > 0;
        pairs += np;
    }
    nearWall_ = nearWall;
    pairs_ = pairs;
    repelled_ += repelled;
    pOverRho2_.resize(n);
    volume_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        pOverRho2_[i] = p[i] / (P.rho[i] * P.rho[i]);
        volume_[i] = P.mass[i] / P.rho[i];
    }
    in_.pOverRho2 = pOverRho2_.data();
    in_.volume = volume_.data();
    in_.gamma = gamma_.data();
    in_.surfaceAcc = acc_.data();
    in_.surfaceDiv = div_.data();
    return in_;
}

template class IntegralBoundary<2>;
template class IntegralBoundary<3>;

} // namespace sph
