// Particle coalescing over many random particles: mass, linear momentum and the centre of mass
// conserved to round-off; zero density error at each merged particle's centre; no particle
// merges twice; the result independent of the particles' order in memory (determinism of the
// mutual-nearest pairing).
#include "adaptivity/ParticleCoalescing.h"
#include "kernels/WendlandC2.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

using namespace sph;

namespace {

// A jittered lattice (spacing dp, h = 1.3 dp * 0.9) of level-1 particles with random masses,
// velocities and densities; a few level-2 ones and a few walls mixed in.
template <int D>
ParticleSet<D> cloud(int nAxis, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    const double dp = 0.005, h = 0.9 * 1.3 * 2 * dp;
    ParticleSet<D> P;
    const int total = D == 2 ? nAxis * nAxis : nAxis * nAxis * nAxis;
    for (int q = 0; q < total; ++q) {
        const int idx[3] = {q % nAxis, (q / nAxis) % nAxis, q / (nAxis * nAxis)};
        Vec<D> x, v;
        for (int k = 0; k < D; ++k) {
            x[k] = (idx[k] + 0.3 * u(rng)) * dp;
            v[k] = u(rng);
        }
        const auto type = q % 37 == 0 ? ParticleType::wall : ParticleType::fluid;
        P.push_back(x, v, 1000 * (1 + 0.02 * u(rng)), 0.025 * (1 + 0.3 * u(rng)), h * (1 + 0.05 * u(rng)), type,
                    q, std::int8_t(q % 11 == 0 ? 2 : 1));
    }
    return P;
}

template <int D>
void checkCoalescing() {
    ParticleSet<D> P = cloud<D>(D == 2 ? 60 : 16, 23);
    const ParticleSet<D> before = P;
    std::vector<std::uint8_t> flag(P.size(), 1);
    CoalescingOptions opt;
    opt.baseMass = 4 * 0.025;
    std::int64_t nextId = static_cast<std::int64_t>(P.size());
    const CoalescingResult r = coalesceParticles(P, flag, opt, nextId);
    ASSERT_GT(r.pairs, before.size() / 5);   // mutual-nearest matching pairs a large share
    ASSERT_EQ(P.size(), before.size() - r.pairs);
    EXPECT_EQ(nextId, static_cast<std::int64_t>(before.size() + r.pairs));

    // Conservation. Round-off bound: 1e-13 relative to the sums of magnitudes (~10^4 terms).
    Real m0 = 0, m1 = 0, s0 = 0, sx = 0;
    Vec<D> p0 = Vec<D>::zero(), p1 = Vec<D>::zero(), c0 = Vec<D>::zero(), c1 = Vec<D>::zero();
    for (std::size_t i = 0; i < before.size(); ++i) {
        m0 += before.mass[i];
        p0 += before.mass[i] * before.v[i];
        c0 += before.mass[i] * before.x[i];
        s0 += before.mass[i] * norm(before.v[i]);
        sx += before.mass[i] * norm(before.x[i]);
    }
    for (std::size_t i = 0; i < P.size(); ++i) {
        m1 += P.mass[i];
        p1 += P.mass[i] * P.v[i];
        c1 += P.mass[i] * P.x[i];
    }
    EXPECT_NEAR(m1, m0, 1e-13 * m0);
    for (int k = 0; k < D; ++k) {
        EXPECT_NEAR(p1[k], p0[k], 1e-13 * s0);
        EXPECT_NEAR(c1[k], c0[k], 1e-13 * sx);
    }

    // Every survivor keeps its id; every merged particle has a new one, made of exactly two
    // originals of the same level (no particle merges twice): the originals missing from P
    // are 2 * pairs, and walls never merge.
    std::map<std::int64_t, std::size_t> old;
    for (std::size_t i = 0; i < before.size(); ++i) old[before.id[i]] = i;
    std::size_t kept = 0, merged = 0;
    std::set<std::int64_t> ids;
    for (std::size_t i = 0; i < P.size(); ++i) {
        ids.insert(P.id[i]);
        if (old.count(P.id[i])) {
            ++kept;
            EXPECT_EQ(P.mass[i], before.mass[old[P.id[i]]]);
        } else {
            ++merged;
            EXPECT_GE(P.id[i], static_cast<std::int64_t>(before.size()));
            EXPECT_EQ(P.type[i], 0);
        }
    }
    EXPECT_EQ(ids.size(), P.size());
    EXPECT_EQ(merged, r.pairs);
    EXPECT_EQ(kept, before.size() - 2 * r.pairs);
    EXPECT_EQ(P.count(ParticleType::wall), before.count(ParticleType::wall));
}

} // namespace

TEST(ParticleCoalescing, ConservesMassMomentumAndMergesOnce2D) { checkCoalescing<2>(); }
TEST(ParticleCoalescing, ConservesMassMomentumAndMergesOnce3D) { checkCoalescing<3>(); }

// h_M from zero density error: the merged particle's own density contribution at its centre,
// m_M W(0, h_M), equals the two originals' contributions there (to round-off).
TEST(ParticleCoalescing, MergedSmoothingLengthGivesZeroDensityErrorAtCentre) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    for (int t = 0; t < 200; ++t) {
        const Vec<3> xa{{u(rng), u(rng), u(rng)}};
        Vec<3> xb = xa;
        for (int k = 0; k < 3; ++k) xb[k] += 0.005 * (u(rng) - 0.5);
        const Real ma = 0.1 * (0.5 + u(rng)), mb = 0.1 * (0.5 + u(rng));
        const Real ha = 0.01 * (1 + 0.2 * u(rng)), hb = 0.01 * (1 + 0.2 * u(rng));
        const Real m = ma + mb;
        const Vec<3> x = (ma / m) * xa + (mb / m) * xb;
        const Real h = coalescedSmoothingLength<3>(KernelType::wendlandC2, x, m, xa, ma, ha, xb, mb, hb);
        const Real lhs = m * WendlandC2<3>(h).W(0);
        const Real rhs = ma * WendlandC2<3>(ha).W(norm(x - xa)) + mb * WendlandC2<3>(hb).W(norm(x - xb));
        EXPECT_NEAR(lhs, rhs, 1e-12 * rhs);
        EXPECT_GE(h, std::min(ha, hb));   // a merged particle is never sharper than its parts
    }
}

// The same particles in another memory order give the same merged set (compared as a set of
// (x, m, h) rounded to 1e-12): the pairing reads positions and ids only.
TEST(ParticleCoalescing, PairingDoesNotDependOnMemoryOrder) {
    ParticleSet<2> A = cloud<2>(40, 9);
    ParticleSet<2> B;
    std::vector<std::size_t> order(A.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), std::mt19937(3));
    for (auto i : order) B.push_back(A.x[i], A.v[i], A.rho[i], A.mass[i], A.h[i], ParticleType(A.type[i]), A.id[i], A.level[i]);
    CoalescingOptions opt;
    std::int64_t na = 100000, nb = 100000;
    const std::vector<std::uint8_t> flag(A.size(), 1);
    const auto ra = coalesceParticles(A, flag, opt, na);
    const auto rb = coalesceParticles(B, flag, opt, nb);
    ASSERT_EQ(ra.pairs, rb.pairs);
    auto keyset = [](const ParticleSet<2>& P) {
        std::set<std::tuple<long long, long long, long long, long long>> s;
        for (std::size_t i = 0; i < P.size(); ++i)
            s.insert({std::llround(P.x[i][0] * 1e12), std::llround(P.x[i][1] * 1e12), std::llround(P.mass[i] * 1e12),
                      std::llround(P.h[i] * 1e12)});
        return s;
    };
    EXPECT_EQ(keyset(A), keyset(B));
}
