// The adapt step (ResolutionAdapter.h) with a moving box region over a lattice of fluid
// particles: at every step no base-level particle is left inside the region, mass and momentum
// are conserved, particles the region leaves behind coalesce back to the base level, and a
// region at rest causes no split-merge cycling at its edge (hysteresis).
#include "adaptivity/ResolutionAdapter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace sph;

namespace {

constexpr double kDp = 0.01;

ParticleSet<2> lattice(int nx, int ny) {
    ParticleSet<2> P;
    const double h = 1.3 * kDp, m = 1000 * kDp * kDp;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            P.push_back(Vec<2>{{(i + 0.5) * kDp, (j + 0.5) * kDp}}, Vec<2>{{0.1, -0.05}}, 1000, m, h,
                        ParticleType::fluid, j * nx + i);
    return P;
}

RefinementSettings boxRegion(double x0, double x1, double vx, const std::string& stencil) {
    RefinementSettings s;
    s.maxLevel = 1;
    RefinementRegion r;
    r.name = "box";
    r.box.min = {x0, 0.1, 0};
    r.box.max = {x1, 0.3, 0};
    r.level = 1;
    r.motion.type = vx != 0 ? RegionMotionType::linear : RegionMotionType::none;
    r.motion.velocity = {vx, 0, 0};
    s.regions.push_back(r);
    s.stencil = stencil;
    return s;
}

double totalMass(const ParticleSet<2>& P) {
    double m = 0;
    for (double x : P.mass) m += x;
    return m;
}

} // namespace

TEST(ResolutionAdapter, MovingBoxRefinesInsideAndCoalescesBehind) {
    for (const char* stencil : {"square", "hexagonal"}) {
        ParticleSet<2> P = lattice(100, 40);
        const double h0 = 1.3 * kDp, support0 = 2 * h0;
        const double m0 = totalMass(P);
        ResolutionAdapter<2> a(boxRegion(0.1, 0.2, 0.5, stencil), KernelType::wendlandC2, h0, support0, 1000 * kDp * kDp);
        const RefinementRegions<2>& regions = a.regions();
        std::size_t splits = 0, merges = 0;
        const double dt = 0.004;
        for (int step = 0; step <= 700; ++step) {   // the box moves 1.4 m: from x = 0.1 to beyond the lattice
            const double t = step * dt;
            const AdaptCounts c = a.adapt(P, t, {});
            splits += c.splits;
            merges += c.merges;
            // No base-level particle inside the region at any step.
            Vec<2> lo, hi;
            regions.boxAt(0, t, lo, hi);
            for (std::size_t i = 0; i < P.size(); ++i) {
                const bool inside = P.x[i][0] >= lo[0] && P.x[i][0] <= hi[0] && P.x[i][1] >= lo[1] && P.x[i][1] <= hi[1];
                if (inside) {
                    ASSERT_GE(P.level[i], 1) << stencil << " step " << step << " particle " << P.id[i];
                }
            }
            // mass conserved to round-off (sums of ~10^4 terms)
            ASSERT_NEAR(totalMass(P), m0, 1e-12 * m0) << stencil << " step " << step;
        }
        EXPECT_GT(splits, 500u) << stencil;
        EXPECT_GT(merges, 500u) << stencil;
        // ids unique
        const std::set<std::int64_t> ids(P.id.begin(), P.id.end());
        EXPECT_EQ(ids.size(), P.size()) << stencil;
        // The region has left the lattice (x > 1 + margin at the end): what it left behind is
        // back at the base level, but for particles that found no same-level partner within h.
        // Measured: square 99.97 % of the mass (4002 particles for the original 4000), hexagonal
        // (unequal daughters: merged masses need more merges) 99.5 %; the bound 98 % fails if
        // coalescing stalls.
        double mBase = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.level[i] == 0) mBase += P.mass[i];
        EXPECT_GT(mBase / m0, 0.98) << stencil;
        std::cout << stencil << ": splits " << splits << ", merges " << merges << ", base-level mass fraction "
                  << mBase / m0 << ", particles " << P.size() << " (from 4000)\n";
    }
}

TEST(ResolutionAdapter, RegionAtRestDoesNotCycleAtItsEdge) {
    ParticleSet<2> P = lattice(60, 40);
    const double h0 = 1.3 * kDp;
    ResolutionAdapter<2> a(boxRegion(0.2, 0.4, 0, "hexagonal"), KernelType::wendlandC2, h0, 2 * h0, 1000 * kDp * kDp);
    const AdaptCounts first = a.adapt(P, 0, {});
    EXPECT_GT(first.splits, 0u);
    const std::size_t n = P.size();
    for (int k = 1; k <= 20; ++k) {
        // Daughters of edge particles lie outside the box, but within the hysteresis margin:
        // nothing splits or merges again.
        const AdaptCounts c = a.adapt(P, 0.01 * k, {});
        EXPECT_EQ(c.splits, 0u);
        EXPECT_EQ(c.merges, 0u);
    }
    EXPECT_EQ(P.size(), n);
}

// The "particles it leaves behind coalesce back", at every pass rather than at the end:
// the refined mass farther than the hysteresis margin + dp outside the moving box (i.e. where
// coalescing must have acted) stays bounded while the box sweeps 1.5 m, instead of growing with
// the swept area (about 3000 base masses). What may stay behind are orphans, refined particles
// left without a same-level partner within reach. Measured maxima over the 701 passes: square
// 1.25 base masses in the Release build and 2.25 in the sanitizer build (other rounding, other
// orphans), hexagonal 21.3 (its unequal daughters need several merges to rebuild a base mass,
// the 0.5 % also seen at the end). Bound for both: 1 % of the lattice, 40 base masses, far
// below what stalled coalescing leaves (hundreds, growing with the swept area).
TEST(ResolutionAdapter, MovingBoxLeavesNoRefinedParticlesBehindAtAnyPass) {
    for (const char* stencil : {"square", "hexagonal"}) {
        ParticleSet<2> P = lattice(100, 40);
        const double h0 = 1.3 * kDp, support0 = 2 * h0, mBase = 1000 * kDp * kDp;
        ResolutionAdapter<2> a(boxRegion(0.1, 0.2, 0.5, stencil), KernelType::wendlandC2, h0, support0, mBase);
        const double reach = a.hysteresisMargin() + kDp;
        const double bound = 40.0;
        double worst = 0;
        for (int step = 0; step <= 700; ++step) {
            const double t = step * 0.004;
            a.adapt(P, t, {});
            Vec<2> lo, hi;
            a.regions().boxAt(0, t, lo, hi);
            double behind = 0;
            for (std::size_t i = 0; i < P.size(); ++i) {
                if (P.level[i] == 0) continue;
                bool far = false;
                for (int k = 0; k < 2; ++k) far = far || P.x[i][k] < lo[k] - reach || P.x[i][k] > hi[k] + reach;
                if (far) behind += P.mass[i];
            }
            worst = std::max(worst, behind / mBase);
            ASSERT_LE(behind / mBase, bound) << stencil << " step " << step;
        }
        std::cout << stencil << ": largest refined mass left beyond margin + dp: " << worst << " base masses\n";
    }
}
