// The INTEGRAL boundary pass (boundary/IntegralBoundary.h).
#include "boundary/IntegralBoundary.h"

#include "boundary/IntegralGamma.h"
#include "boundary/IntegralKernelAtH.h"
#include "boundary/IntegralSegmentClosedForm.h"
#include "boundary/IntegralTriangleClosedForm.h"
#include "boundary/IntegralTriangleQuadrature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace sph {

namespace {
constexpr std::uint8_t fluidType = static_cast<std::uint8_t>(ParticleType::fluid);

// Whether the foot of x on the element's plane (at signed distance d) lies on the element,
// its edges included to round-off (1e-12 of the edge length squared): a foot on the edge two
// triangles share must count for at least one of them (both missed it, measured, for a foot on
// a quad's diagonal; IntegralSafeguardTest).
template <int D>
bool footOnElement(const Vec<D>& x, const Vec<D>* v, const Vec<D>& n, Real d) {
    const Vec<D> p = x - n * d;
    if constexpr (D == 2) {
        const Vec<D> t = v[1] - v[0];
        const Real u = dot(p - v[0], t), tt = dot(t, t);
        return u >= -Real(1e-12) * tt && u <= (1 + Real(1e-12)) * tt;
    } else {
        for (int k = 0; k < 3; ++k) {   // p on the inner side of every edge
            const Vec3 e = v[(k + 1) % 3] - v[k];
            if (dot(integral::cross(e, p - v[k]), n) < -Real(1e-12) * dot(e, e)) return false;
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
    if constexpr (D == 3) {
        edgeFrame_.resize(3 * e_.size());
        anchorB_.assign(3 * e_.size(), 0);
        for (std::size_t s = 0; s < e_.size(); ++s)
            for (int k = 0; k < 3; ++k)
                edgeFrame_[3 * s + k] = integral::edgeFrame(e_.vertices[s][k], e_.vertices[s][(k + 1) % 3], e_.normal[s]);
        // Shared edges: the same two vertices (exact coordinates: the element generators give
        // neighbours identical corners) in opposite order, on elements in the same plane
        // (normals and offsets equal to 1e-12: the contributions then agree to round-off).
        edgeId_.assign(3 * e_.size(), noEdge);
        std::map<std::array<Real, 6>, std::uint32_t> open;
        for (std::size_t s = 0; s < e_.size(); ++s)
            for (int k = 0; k < 3; ++k) {
                const Vec3 a = e_.vertices[s][k], b = e_.vertices[s][(k + 1) % 3];
                const auto it = open.find({b[0], b[1], b[2], a[0], a[1], a[2]});
                if (it != open.end()) {
                    const std::size_t o = it->second / 3;
                    const Real scale = elemRadius_[s] + elemRadius_[o];
                    if (dot(e_.normal[s], e_.normal[o]) > 1 - Real(1e-12) &&
                        std::fabs(dot(e_.normal[s], e_.centre[o] - e_.centre[s])) <= Real(1e-12) * scale) {
                        edgeId_[3 * s + k] = edgeId_[it->second] = std::uint32_t(nSharedEdges_++);
                        // this element's b is the first one's a (its anchor): frame negated
                        const integral::EdgeFrame& F = edgeFrame_[it->second];
                        edgeFrame_[3 * s + k] = {-F.t, -F.m};
                        anchorB_[3 * s + k] = 1;
                        open.erase(it);
                        continue;
                    }
                }
                open.emplace(std::array<Real, 6>{a[0], a[1], a[2], b[0], b[1], b[2]}, std::uint32_t(3 * s + k));
            }
    } else {
        // 2-D: end points shared by collinear neighbours (b of one segment = a of the next,
        // same line to 1e-12): F at the point (IntegralSegmentClosedForm.h) is computed once.
        edgeId_.assign(2 * e_.size(), noEdge);
        std::map<std::array<Real, 2>, std::uint32_t> open;   // end point b -> slot 2 s + 1
        for (std::size_t s = 0; s < e_.size(); ++s) open.emplace(std::array<Real, 2>{e_.vertices[s][1][0], e_.vertices[s][1][1]}, std::uint32_t(2 * s + 1));
        for (std::size_t s = 0; s < e_.size(); ++s) {
            const Vec2 a = e_.vertices[s][0];
            const auto it = open.find({a[0], a[1]});
            if (it == open.end()) continue;
            const std::size_t o = it->second / 2;
            const Real scale = elemRadius_[s] + elemRadius_[o];
            if (o != s && dot(e_.normal[s], e_.normal[o]) > 1 - Real(1e-12) &&
                std::fabs(dot(e_.normal[s], e_.centre[o] - e_.centre[s])) <= Real(1e-12) * scale) {
                edgeId_[2 * s] = edgeId_[it->second] = std::uint32_t(nSharedEdges_++);
                open.erase(it);
            }
        }
    }
#ifdef _OPENMP
    edgeCache_.resize(std::size_t(omp_get_max_threads()));
#else
    edgeCache_.resize(1);
#endif
    kernelAtH_.resize(edgeCache_.size());
    candBuf_.resize(edgeCache_.size());
}

template <int D>
void IntegralBoundary<D>::setKernel(const IntegralKernel<D>& K) {
    K_ = K;
    if constexpr (D == 2) {
        nCoef_ = integral::kernelCoefficientCount(K_);
        nCoefM_ = integral::defectCoefficientCount(K_);
    }
    else triCounts_ = integral::triangleCounts(K_);
    reach2_.resize(e_.size());
    for (std::size_t s = 0; s < e_.size(); ++s) reach2_[s] = (K_.R + elemRadius_[s]) * (K_.R + elemRadius_[s]);
    buildElementGrid(K_.h);
}

// Element grid: cells one (support + largest element radius) wide, so that every element with
// a point inside the support of x has its centre in the 3^D cells around x; the support is that
// at hReach (h0, or with variable resolution the rung above the largest h: update()).
template <int D>
void IntegralBoundary<D>::buildElementGrid(Real hReach) {
    egridH_ = hReach;
    const Real R = hReach == K_.h ? K_.R : K_.qR * hReach;
    Real rMax = 0;
    for (Real r : elemRadius_) rMax = std::max(rMax, r);
    Vec<D> lo = lo_, hi = hi_;
    for (const auto& c : e_.centre)
        for (int k = 0; k < D; ++k) {
            lo[k] = std::min(lo[k], c[k]);
            hi[k] = std::max(hi[k], c[k]);
        }
    for (int k = 0; k < D; ++k) {
        lo[k] -= R;
        hi[k] += R;
    }
    egrid_.setup(lo, hi, R + rMax, 1);
    egrid_.sort(e_.centre, eOrder_);
    slotCentre_.resize(eOrder_.size());
    slotReach2_.resize(eOrder_.size());
    for (std::size_t k = 0; k < eOrder_.size(); ++k) {
        const std::uint32_t s = eOrder_[k];
        slotCentre_[k] = e_.centre[s];
        // the margin keeps the pre-filter a superset of the loop's own test against round-off
        // (its R + radius from the particle's own h, at most R here)
        slotReach2_[k] = (R + elemRadius_[s]) * (R + elemRadius_[s]) * (1 + Real(1e-9));
    }
    if constexpr (D == 3) {
        gaussPoints_.resize(eOrder_.size());
        for (std::size_t k = 0; k < eOrder_.size(); ++k) {
            const auto& v = e_.vertices[eOrder_[k]];
            gaussPoints_[k] = integral::triangleGaussPoints(v[0], v[1], v[2]);
        }
        // the per-cell candidate lists, cells half the element grid's (IntegralElementCells.h)
        ecells_.build(lo, hi, Real(0.5) * (R + rMax), slotCentre_, slotReach2_);
    }
}

template <int D>
const IntegralInput<D>& IntegralBoundary<D>::update(const ParticleSet<D>& P, const std::vector<Real>& p,
                                                    const CellGrid<D>& grid, const PhysicsParameters<D>& prm) {
    if (!(K_.R > 0)) throw std::logic_error("IntegralBoundary: kernel not set");
    const std::size_t n = P.size(), ne = e_.size();
    const Vec<D> g = prm.gravity;
    const Real R2 = K_.R * K_.R;
    const Real invB = 1 / prm.B, invGamma = 1 / prm.gamma;
    // 3-D, between anchors: the 7-point rule's coefficient count (the same at every h: the
    // moments scale) and its nearness limit, squared
    [[maybe_unused]] const int nW = integral::polynomialCount(K_.w, K_.nPieces);
    [[maybe_unused]] constexpr Real gaussNear2 = integral::gaussMinDistanceOverRadius * integral::gaussMinDistanceOverRadius;

    // Variable resolution: the fluid particles whose h differs from h0 take the pass at their
    // own h (boundary/IntegralBoundary.h); the element grid reaches the largest support, on the
    // ladder h0 1.05^k (a function of the current particles: a restart builds the same grid).
    atOwnH_.assign(n, 0);
    Real hMax = K_.h;
    for (std::size_t i = 0; i < n; ++i)
        if (P.type[i] == fluidType && std::fabs(P.h[i] - K_.h) > Real(1e-12) * K_.h) {
            atOwnH_[i] = 1;
            hMax = std::max(hMax, P.h[i]);
        }
    {
        Real rung = K_.h;
        while (rung < hMax) rung *= Real(1.05);
        if (rung != egridH_) buildElementGrid(rung);
    }
    const std::uint8_t* ownH = atOwnH_.data();

    // 1. Wall pressure per element (Shepard + hydrostatic, clamped at 0: a wall cannot pull).
    // Only fluid particles count: the fluid ones of each cell are listed first (in the sorted
    // order, so each element's sum runs over the same j in the same order as a scan of the
    // cells would), and the element's stencil rows read only those; the wall particles, most
    // of a 3-D tank's particles, are not visited.
    {
        const std::int64_t nc = grid.cellCount();
        const std::uint32_t* cs = grid.cellStart().data();
        fluidStart_.resize(std::size_t(nc) + 1);
        fluidIdx_.resize(n);
        fluidX_.resize(n);
        // and, when asked (setWallLists), the wall particles of each cell likewise, for the
        // wall-lattice sum G^w_i of the pair loop (physics/ForceEvaluationIntegral.h: the same j
        // in the same order as its scan of the cells that skipped the fluid, V_j the same
        // expression as volume_ below)
        const bool walls = wallLists_;
        if (walls) {
            wallStart_.resize(std::size_t(nc) + 1);
            wallX_.resize(n);
            wallVol_.resize(n);
        }
        std::uint32_t m = 0, mw = 0;
        for (std::int64_t c = 0; c < nc; ++c) {
            fluidStart_[std::size_t(c)] = m;
            if (walls) wallStart_[std::size_t(c)] = mw;
            for (std::uint32_t j = cs[c]; j < cs[c + 1]; ++j)
                if (P.type[j] == fluidType) {
                    if constexpr (D == 3) fluidX_[m] = P.x[j];
                    fluidIdx_[m++] = j;
                } else if (walls) {
                    wallX_[mw] = P.x[j];
                    wallVol_[mw++] = P.mass[j] / P.rho[j];
                }
        }
        fluidStart_[std::size_t(nc)] = m;
        if (walls) wallStart_[std::size_t(nc)] = mw;
    }
    // the pre-filter buffers (element loop: a stencil row of slots; wall pressure: of fluid particles)
    for (auto& c : candBuf_)
        if (c.size() < std::max(eOrder_.size(), n)) c.resize(std::max(eOrder_.size(), n));
    pS_.assign(ne, 0);
    rhoS_.assign(ne, prm.rho0);
    const std::uint32_t* fStart = fluidStart_.data();
    const std::uint32_t* fIdx = fluidIdx_.data();
    const Vec<D>* fX = fluidX_.data();
    const int kc = grid.cellsPerRadius();
    const int* nAxis = grid.cellsPerAxis();
    // 3-D pre-filter of a fluid particle's candidate elements (branch-free, from the packed
    // positions fluidX_): within the largest support of the fluid (h_max), with the margin of
    // slotReach2_, a superset of the pairs the sum keeps by its own tests below.
    const Real hR2 = (hMax == K_.h ? R2 : K_.qR * K_.qR * hMax * hMax) * (1 + Real(1e-9));
    // K_.W from the kernel's nonzero coefficients only: bit for bit K_.W, whose Horner sum over
    // all kMaxCoef stays exactly 0 through the zero leading ones (q >= 0)
    const int nWs = integral::polynomialCount(K_.w, K_.nPieces);
    auto kernelW = [&](Real r) {
        const Real q = r * K_.invH;
        return q >= K_.qR ? Real(0) : integral::horner(K_.w[K_.piece(q)], nWs, q);
    };
    // fluid particle j's Shepard weight W(x_s - x_j, h_j) V_j at squared distance r2 from an
    // element centre (false beyond its support); with its own h_j, s_j^D W(r s_j, h0), s_j = h0/h_j
    auto shepardWeight = [&](std::uint32_t j, Real r2, Real& w) {
        if (!ownH[j]) {
            if (r2 >= R2) return false;
            w = kernelW(std::sqrt(r2)) * P.mass[j] / P.rho[j];
            return true;
        }
        const Real sj = K_.h / P.h[j];
        const Real r = std::sqrt(r2) * sj;
        if (r >= K_.R) return false;
        Real sD = sj * sj;
        if constexpr (D == 3) sD *= sj;
        w = sD * kernelW(r) * P.mass[j] / P.rho[j];
        return true;
    };
    // The sums per element: 3-D by scatter from the fluid particles (below), 2-D gathered here
    // from the element's stencil rows.
    const std::size_t neGather = D == 2 ? ne : 0;
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t s = 0; s < neGather; ++s) {
        const Vec<D> xs = e_.centre[s];
        Real sw = 0, swp = 0;
        // the stencil rows of the cell of xs (as CellGrid::forEachNeighbourRange)
        int lo[D], hi[D];
        for (int a = 0; a < D; ++a) {
            const int c = grid.coord(xs, a);
            lo[a] = c - kc > 0 ? c - kc : 0;
            hi[a] = c + kc < nAxis[a] ? c + kc : nAxis[a] - 1;
        }
        auto row = [&](std::int64_t r) {
            const std::uint32_t qb = fStart[r + lo[0]], qe = fStart[r + hi[0] + 1];
            for (std::uint32_t q = qb; q < qe; ++q) {   // 2-D: few candidates, no pre-filter
                const std::uint32_t j = fIdx[q];
                Real w;
                if (!shepardWeight(j, norm2(xs - P.x[j]), w)) continue;
                sw += w;
                swp += w * (p[j] + P.rho[j] * dot(g, xs - P.x[j]));
            }
        };
        for (int y = lo[1]; y <= hi[1]; ++y) row(std::int64_t(y) * nAxis[0]);
        if (sw > 0) {
            const Real ps = std::max(Real(0), swp / sw);
            pS_[s] = ps;
            // ps = 0: rho0 exactly (pow(1, x) = 1), without the call
            if (ps > 0) rhoS_[s] = prm.rho0 * std::pow(ps * invB + 1, invGamma);
        }
    }

    // 3-D: the same sums by scatter. Each fluid particle j, in the order of the fluid lists
    // (increasing sorted index, the order in which an element's stencil rows met them), adds its
    // terms to the elements of its cell's candidate list (IntegralElementCells.h: every element
    // whose centre lies within the largest support of x_j is on it) that pass the same tests:
    // every element's sums get the same terms in the same order as the gather's, bit for bit,
    // while a dry element costs nothing and a particle next to a wall reads some 250 list entries
    // instead of an element's 125 particle cells (docs/performance.md "Eighth session"). Threads
    // own disjoint slot ranges (each visits every particle, its list cut to the range by
    // bisection: the lists are sorted), so no two add to one element and no element's order
    // depends on the thread count.
    if constexpr (D == 3) {
        const std::size_t nk = eOrder_.size();
        swK_.assign(nk, 0);
        swpK_.assign(nk, 0);
        const std::uint32_t nf = fStart[grid.cellCount()];
        const std::uint32_t* slots = ecells_.slot.data();
        Real* swK = swK_.data();
        Real* swpK = swpK_.data();
#pragma omp parallel
        {
            std::size_t t = 0, nt = 1;
#ifdef _OPENMP
            t = std::size_t(omp_get_thread_num());
            nt = std::size_t(omp_get_num_threads());
#endif
            std::uint32_t* cand = candBuf_[t].data();
            const std::uint32_t k0 = std::uint32_t(nk * t / nt), k1 = std::uint32_t(nk * (t + 1) / nt);
            for (std::uint32_t q = 0; q < nf; ++q) {
                const std::uint32_t j = fIdx[q];
                const Vec<D> xj = fX[q];
                const std::size_t c = ecells_.cellOf(xj);
                const std::uint32_t* lb = std::lower_bound(slots + ecells_.start[c], slots + ecells_.start[c + 1], k0);
                const std::uint32_t* le = std::lower_bound(lb, slots + ecells_.start[c + 1], k1);
                // pre-filter (branch-free): within the largest support of the fluid, a superset
                // of what the tests below keep
                std::uint32_t nCand = 0;
                for (const std::uint32_t* it = lb; it < le; ++it) {
                    cand[nCand] = *it;
                    nCand += norm2(slotCentre_[*it] - xj) < hR2;
                }
                for (std::uint32_t m = 0; m < nCand; ++m) {
                    const std::uint32_t k = cand[m];
                    const Vec<D> xs = slotCentre_[k];   // e_.centre[eOrder_[k]]
                    // the gather's arithmetic, unchanged
                    Real w;
                    if (!shepardWeight(j, norm2(xs - P.x[j]), w)) continue;
                    swK[k] += w;
                    swpK[k] += w * (p[j] + P.rho[j] * dot(g, xs - P.x[j]));
                }
            }
        }
#pragma omp parallel for schedule(static)
        for (std::size_t k = 0; k < nk; ++k) {
            const Real sw = swK[k], swp = swpK[k];
            if (sw > 0) {
                const std::size_t s = eOrder_[k];
                const Real ps = std::max(Real(0), swp / sw);
                pS_[s] = ps;
                if (ps > 0) rhoS_[s] = prm.rho0 * std::pow(ps * invB + 1, invGamma);
            }
        }
    }

    // p_s / rho_s^2 of the surface term, once per element (the same expression as per pair before)
    pOverRho2S_.resize(ne);
    for (std::size_t s = 0; s < ne; ++s) pOverRho2S_[s] = pS_[s] / (rhoS_[s] * rhoS_[s]);

    // 2-3. Surface terms and gamma per fluid particle.
    std::int64_t maxId = -1;   // in integers: a max through int -> double conversions was a latency chain
    for (std::size_t i = 0; i < n; ++i) maxId = std::max(maxId, std::int64_t(P.id[i]));
    const std::size_t nId = std::size_t(maxId + 1);
    if (gammaById_.size() < nId) {
        gammaById_.resize(nId, 1);
        hById_.resize(nId, 0);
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
    for (auto& c : edgeCache_)
            if (c.tag.size() != nSharedEdges_) {
                c.tag.assign(nSharedEdges_, 0);
                c.w.assign(nSharedEdges_, 0);
                c.c.assign(nSharedEdges_, 0);
            }
    std::size_t reused = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : nearWall, pairs, repelled, reused)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint64_t* cTag = nullptr;
        Real *cW = nullptr, *cC = nullptr;
        std::uint64_t tag = 0;
        {
#ifdef _OPENMP
            EdgeCache& cache = edgeCache_[std::size_t(omp_get_thread_num())];
#else
            EdgeCache& cache = edgeCache_[0];
#endif
            cTag = cache.tag.data();
            cW = cache.w.data();
            cC = cache.c.data();
            tag = ++cache.next;
        }
        (void)cTag, (void)cW, (void)cC, (void)tag;
#ifdef _OPENMP
        std::uint32_t* cand = candBuf_[std::size_t(omp_get_thread_num())].data();   // the element loop's pre-filter
#else
        std::uint32_t* cand = candBuf_[0].data();
#endif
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
        // the kernel at the particle's h (h0: the pass's own kernel, untouched)
        const IntegralKernel<D>* kp = &K_;
        if (ownH[i]) {
#ifdef _OPENMP
            IntegralKernel<D>& own = kernelAtH_[std::size_t(omp_get_thread_num())];
#else
            IntegralKernel<D>& own = kernelAtH_[0];
#endif
            own = integralKernelAt(K_, P.h[i]);
            kp = &own;
        }
        const IntegralKernel<D>& Ki = *kp;
        // exact on the first evaluation of an id and when h changed since the last one (the
        // transport integrates d gamma/dt = grad gamma . v at fixed h)
        const bool exact = anchor || !seen_[id] || hById_[id] != P.h[i];
        // safeguard at the particle's own spacing dp_i = (m_i/rho0)^(1/D) (h0: dp/4 as set)
        Real d0 = safetyDistance_, strength = safetyStrength_;
        if (ownH[i] && safetyDistance_ > 0) {
            const Real dpi = std::pow(P.mass[i] / prm.rho0, Real(1) / D);
            d0 = Real(0.25) * dpi;
            strength = prm.c0 * prm.c0 / dpi;
        }
        Real defect = 0;
        Vec<D> gg = Vec<D>::zero(), S = Vec<D>::zero();
        Real T = 0;
        std::size_t np = 0;
        // The safeguard's wall: the element plane nearest to x_i by |d| (within the support)
        // with the foot of x_i on the element; dNear its signed distance (d0: none). Nearest
        // by |d|, not by signed d: the far face of a body thinner than the support (the
        // SPHERIC 2 obstacle, 2.7 dp deep at dp 0.06) has d < 0 for every particle in front
        // of its near face, and as "the most penetrated wall" it pulled them through the body
        // (docs/boundary-conditions.md "INTEGRAL", safeguard; IntegralSafeguardTest).
        Real dNear = d0, aNear = Ki.R;
        Vec<D> nNear = Vec<D>::zero();
        // The element slots [b, en) (2-D: of a stencil row of the element grid; 3-D: entries of
        // the particle's cell list, list[b .. en)), in slot order.
        auto elementRange = [&](const std::uint32_t* list, std::uint32_t b, std::uint32_t en) {
            // The sums in locals for the range, written back at its end, so that the compiler
            // may keep them in registers (through the captured references each term could go
            // through memory); the same operations in the same order.
            Real defectL = defect, TL = T, dNearL = dNear, aNearL = aNear;
            Vec<D> ggL = gg, SL = S, nNearL = nNear;
            std::size_t npL = np, reusedL = reused;
            // 3-D: the slots possibly within reach, in slot order (slotReach2_), then the
            // loop's own test (2-D: few candidates, the test alone is as fast)
            std::uint32_t nCand = en - b;
            if constexpr (D == 3) {
                nCand = 0;
                for (std::uint32_t q = b; q < en; ++q) {
                    const std::uint32_t k = list[q];
                    cand[nCand] = k;
                    nCand += norm2(xi - slotCentre_[k]) < slotReach2_[k];
                }
            }
            for (std::uint32_t m = 0; m < nCand; ++m) {
                const std::uint32_t k = D == 3 ? cand[m] : b + m;
                const std::uint32_t s = eOrder_[k];
                const Real reach2 = ownH[i] ? (Ki.R + elemRadius_[s]) * (Ki.R + elemRadius_[s]) : reach2_[s];
                const Real dc2 = norm2(xi - e_.centre[s]);
                if (dc2 >= reach2) continue;   // no point of s within R
                const Vec<D>* v = e_.vertices[s].data();
                // int_s W dS (eq. I-8) and c_s (eq. I-4) in closed form: 2-D
                // IntegralSegmentClosedForm.h, 3-D IntegralTriangleClosedForm.h (both at once).
                Vec<D> ggs;
                if constexpr (D == 2) {
                    // F(t_b) - F(t_a); an end point shared with a collinear neighbour already
                    // done for this particle takes its F from the cache (the same value).
                    const Vec2 nS = e_.normal[s];
                    const Real ad = std::fabs(dot(xi - v[0], nS));
                    Real wInt = 0;
                    if (ad < Ki.R) {
                        const Real Tc = std::sqrt(Ki.R * Ki.R - ad * ad);
                        const Vec2 tS{-nS[1], nS[0]};   // unit direction a -> b
                        Real F[2];
                        for (int k = 0; k < 2; ++k) {
                            const std::uint32_t id = edgeId_[2 * s + k];
                            if (id != noEdge && cTag[id] == tag) {
                                F[k] = cW[id];
                                ++reusedL;
                            } else {
                                F[k] = segmentCumulative(Ki, nCoef_, ad, Tc, dot(v[k] - xi, tS));
                                if (id != noEdge) {
                                    cTag[id] = tag;
                                    cW[id] = F[k];
                                }
                            }
                        }
                        wInt = F[1] - F[0];
                    }
                    ggs = nS * wInt;
                    if (exact) defectL += gammaDefectSegmentClosed(Ki, nCoefM_, xi, v[0], v[1], nS);
                } else {
                    // Between anchors (grad gamma only), a small element not next to the
                    // particle: the 7-point rule (IntegralTriangleQuadrature.h: within 1e-4 of
                    // the closed form, about a sixth of its cost), on the slot's points computed
                    // once (buildElementGrid). Else the closed form.
                    const Real rS = elemRadius_[s];
                    Real wInt = 0;
                    if (!exact && rS <= integral::gaussMaxRadiusOverH * Ki.h && dc2 >= gaussNear2 * rS * rS) {
                        // No point of the triangle within the support: its points lie in the disk
                        // of radius rS about the centre in its plane, so no nearer to x_i than
                        // sqrt(dn^2 + max(0, rho - rS)^2) (dn, rho: x_i's distances from the plane
                        // and, in it, from the centre); the 7 points then all have W = 0 and the
                        // rule 0 exactly, as would the terms below (+-0): skipped. The margin 1e-9
                        // covers the round-off of the points and of the bound (docs/performance.md
                        // "Eighth session").
                        const Real dn = dot(xi - e_.centre[s], e_.normal[s]);
                        const Real rho2 = dc2 - dn * dn;
                        const Real gap = rho2 > rS * rS ? std::sqrt(rho2) - rS : Real(0);
                        if (dn * dn + gap * gap >= Ki.R * Ki.R * (1 + Real(1e-9))) {
                            ++npL;
                            continue;
                        }
                        wInt = wIntegralTriangleGauss7Points(Ki, nW, xi, gaussPoints_[k], e_.area[s]);
                    } else {
                        // Edge by edge; an edge shared with a coplanar element already done for
                        // this particle is that element's value negated.
                        // The part beyond the support once per triangle, from the angle it subtends
                        // (triangleAngle: no atan2 unless the foot is on an edge line).
                        const TriangleView f = triangleView(Ki, triCounts_, xi, v[0], e_.normal[s], exact);
                        Real sumC = 0;
                        if (f.inReach) {
                            integral::EdgeLine w[3];
                            for (int k = 0; k < 3; ++k) {
                                const Vec3& a = v[k];
                                const Vec3& b = v[(k + 1) % 3];
                                w[k] = integral::edgeLine(xi, a, b, anchorB_[3 * s + k] ? b : a, edgeFrame_[3 * s + k]);
                                const std::uint32_t id = edgeId_[3 * s + k];
                                Real pw, pc;
                                if (id != noEdge && cTag[id] == tag) {
                                    pw = -cW[id];
                                    pc = -cC[id];
                                    ++reusedL;
                                } else {
                                    edgeIntegralsClosed(Ki, triCounts_, f, w[k], pw, pc);
                                    if (id != noEdge) {
                                        cTag[id] = tag;
                                        cW[id] = pw;
                                        cC[id] = pc;
                                    }
                                }
                                wInt += pw;
                                sumC += pc;
                            }
                            const Real theta = triangleAngle(w);
                            wInt += f.pInf * theta;
                            sumC += f.phiInf * theta;
                        }
                        if (exact && f.inReach) defectL += triangleDefect(Ki, f, sumC);
                    }
                    ggs = e_.normal[s] * wInt;
                }
                ggL += ggs;
                const Real rs = rhoS_[s];
                SL += ggs * (rs * (pri + pOverRho2S_[s]));
                TL += dot(ui, ggs);   // u_s = 0: fixed walls
                const Real ds = dot(xi - v[0], e_.normal[s]);
                if (std::fabs(ds) < aNearL && footOnElement<D>(xi, v, e_.normal[s], ds)) {
                    aNearL = std::fabs(ds);
                    dNearL = ds;
                    nNearL = e_.normal[s];
                }
                ++npL;
            }
            defect = defectL;
            T = TL;
            dNear = dNearL;
            aNear = aNearL;
            gg = ggL;
            S = SL;
            nNear = nNearL;
            np = npL;
            reused = reusedL;
        };
        if constexpr (D == 3) {
            const std::size_t c = ecells_.cellOf(xi);
            elementRange(ecells_.slot.data(), ecells_.start[c], ecells_.start[c + 1]);
        } else {
            egrid_.forEachNeighbourRange(xi, [&](std::uint32_t b, std::uint32_t en) { elementRange(nullptr, b, en); });
        }
        Real gam;
        if (exact) gam = 1 - defect;
        else gam = gammaById_[id] + Real(0.5) * dot(gradById_[id] + gg, xi - xById_[id]);
        gam = std::clamp(gam, gammaMin, Real(1));
        gammaById_[id] = gam;
        gradById_[id] = gg;
        xById_[id] = xi;
        hById_[id] = P.h[i];
        seen_[id] = 1;
        gamma_[i] = gam;
        gradGamma_[i] = gg;
        // Impermeability safeguard (Monaghan 1994's repulsive wall force, only inside dp/4 of a
        // wall; docs/boundary-conditions.md "INTEGRAL"): gamma_i acceleration (c0^2/dp)(1 - d/d0)^2 n,
        // q = 1 - d/d0 at most 2 (d = -d0: a particle that crossed the wall by d0 in a step;
        // deeper, the push does not grow: it is already 4 c0^2/dp, 1.4e5 m/s^2 at dp 0.06).
        if (dNear < d0) {
            const Real q = std::min(1 - dNear / d0, Real(2));
            S += nNear * (gam * strength * q * q);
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
    sharedReused_ = reused;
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
    in_.fluidStart = fluidStart_.data();
    in_.fluidIdx = fluidIdx_.data();
    in_.wallStart = wallLists_ ? wallStart_.data() : nullptr;
    in_.wallX = wallLists_ ? wallX_.data() : nullptr;
    in_.wallVolume = wallLists_ ? wallVol_.data() : nullptr;
    return in_;
}

template <int D>
typename IntegralBoundary<D>::TransportState IntegralBoundary<D>::transportState(const std::vector<std::int64_t>& ids) const {
    TransportState s;
    s.evaluations = evaluations_;
    const std::size_t n = ids.size();
    s.gamma.assign(n, 1);
    s.h.assign(n, 0);
    s.gradGamma.assign(n, Vec<D>::zero());
    s.position.assign(n, Vec<D>::zero());
    s.seen.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const auto id = std::size_t(ids[i]);
        if (id >= seen_.size() || !seen_[id]) continue;
        s.gamma[i] = gammaById_[id];
        s.h[i] = hById_[id];
        s.gradGamma[i] = gradById_[id];
        s.position[i] = xById_[id];
        s.seen[i] = 1;
    }
    return s;
}

template <int D>
void IntegralBoundary<D>::setTransportState(const std::vector<std::int64_t>& ids, const TransportState& s) {
    const std::size_t n = ids.size();
    if (s.gamma.size() != n || s.h.size() != n || s.gradGamma.size() != n || s.position.size() != n ||
        s.seen.size() != n)
        throw std::invalid_argument("IntegralBoundary::setTransportState: arrays not of the particles' size");
    std::size_t nId = 0;
    for (std::size_t i = 0; i < n; ++i) nId = std::max(nId, std::size_t(ids[i]) + 1);
    gammaById_.assign(std::max(nId, gammaById_.size()), 1);
    hById_.assign(gammaById_.size(), 0);
    gradById_.assign(gammaById_.size(), Vec<D>::zero());
    xById_.assign(gammaById_.size(), Vec<D>::zero());
    seen_.assign(gammaById_.size(), 0);
    for (std::size_t i = 0; i < n; ++i) {
        if (!s.seen[i]) continue;
        const auto id = std::size_t(ids[i]);
        gammaById_[id] = s.gamma[i];
        hById_[id] = s.h[i];
        gradById_[id] = s.gradGamma[i];
        xById_[id] = s.position[i];
        seen_[id] = 1;
    }
    evaluations_ = s.evaluations;
}

template class IntegralBoundary<2>;
template class IntegralBoundary<3>;

} // namespace sph
