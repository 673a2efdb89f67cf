// Particle splitting: stencil geometry, the optimal daughter masses (constraint, symmetry,
// conservation), the quadrature of the density-error integrals (convergence, independent
// brute-force check) and the limit of a daughter identical to its mother.
#include "adaptivity/SplittingStencil.h"
#include "adaptivity/SplittingWeights.h"
#include "kernels/WendlandC2.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

using namespace sph;

namespace {

double sum(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s;
}

// Composite Simpson rule of f on [0, b] with n (even) intervals.
template <class Fn>
double simpson(Fn f, double b, int n) {
    const double dx = b / n;
    double s = f(0.0) + f(b);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(i * dx);
    return s * dx / 3;
}

struct Point {
    const char* stencil;
    double eps, alpha;
};
// One representative (eps, alpha) per stencil, near the middle of the map.
const Point kPoints[] = {
    {"square", 0.5, 0.7}, {"hexagonal", 0.5, 0.7}, {"cube", 0.6, 0.7}, {"icosahedron", 0.6, 0.7},
    {"dodecahedron", 0.6, 0.7},
};

} // namespace

TEST(SplittingStencil, CountsUnitDirectionsAndCentre) {
    const std::pair<const char*, int> expect[] = {
        {"square", 4}, {"hexagonal", 7}, {"cube", 9}, {"icosahedron", 13}, {"dodecahedron", 21}};
    for (const auto& [name, count] : expect) {
        const SplittingStencil s = makeSplittingStencil(std::string(name));
        EXPECT_EQ(s.size(), count) << name;
        EXPECT_EQ(s.dim, std::string(name) == "square" || std::string(name) == "hexagonal" ? 2 : 3) << name;
        EXPECT_EQ(s.hasCentre(), std::string(name) != "square") << name;
        for (int k = 0; k < s.size(); ++k) {
            const auto& d = s.dirs[k];
            const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            if (s.hasCentre() && k == 0) {
                EXPECT_EQ(n, 0.0) << name;
            } else {
                EXPECT_NEAR(n, 1.0, 1e-14) << name << " " << k;
            }
            if (s.dim == 2) {
                EXPECT_EQ(d[2], 0.0);
            }
        }
        // Offsets are eps * h along the directions.
        const auto off = s.offsets(0.4, 0.01);
        const int k = s.size() - 1;
        EXPECT_NEAR(std::hypot(off[k][0], off[k][1], off[k][2]), 0.004, 1e-15) << name;
    }
    EXPECT_THROW(makeSplittingStencil(std::string("octahedron")), std::invalid_argument);
}

TEST(SplittingStencil, VerticesAreRegular) {
    // Every vertex of a regular polygon/polyhedron has the same set of distances to the others;
    // icosahedron: 5 nearest neighbours at edge length 1/sin(2 pi / 5) (unit circumradius).
    for (const auto& name : splittingStencilNames()) {
        const SplittingStencil s = makeSplittingStencil(name);
        const int first = s.hasCentre() ? 1 : 0;
        std::vector<double> ref;
        for (int k = first; k < s.size(); ++k) {
            std::vector<double> dist;
            for (int l = first; l < s.size(); ++l) {
                if (l == k) continue;
                const auto& a = s.dirs[k];
                const auto& b = s.dirs[l];
                dist.push_back(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
            }
            std::sort(dist.begin(), dist.end());
            if (ref.empty()) ref = dist;
            for (size_t i = 0; i < dist.size(); ++i) EXPECT_NEAR(dist[i], ref[i], 1e-12) << name;
        }
        if (name == "icosahedron") {
            const double edge = 1 / std::sin(2 * std::numbers::pi / 5);
            for (int i = 0; i < 5; ++i) EXPECT_NEAR(ref[i], edge, 1e-12);
            EXPECT_GT(ref[5], edge + 0.1);
        }
    }
}

TEST(SplittingWeights, OverlapIntegralAgainstRadialIntegral) {
    // c = int W^2 dx = 2 pi int W^2 r dr (2-D), 4 pi int W^2 r^2 dr (3-D), and the mixed
    // b at d = 0 for two smoothing lengths; Simpson on the 1-D polynomial integrand is exact to
    // round-off here. The pair integral vanishes beyond the sum of the supports and is symmetric.
    for (int dim : {2, 3}) {
        for (double hb : {1.0, 0.6}) {
            double exact;
            if (dim == 2) {
                const WendlandC2<2> ka(1), kb(hb);
                exact = simpson([&](double r) { return 2 * std::numbers::pi * r * ka.W(r) * kb.W(r); }, 2 * hb, 4000);
            } else {
                const WendlandC2<3> ka(1), kb(hb);
                exact = simpson([&](double r) { return 4 * std::numbers::pi * r * r * ka.W(r) * kb.W(r); }, 2 * hb,
                                4000);
            }
            const double quad = splittingOverlapIntegral(dim, 0, 1, hb, dim == 2 ? 96 : 32);
            EXPECT_NEAR(quad / exact, 1, dim == 2 ? 1e-8 : 1e-7) << dim << " " << hb;
        }
        EXPECT_EQ(splittingOverlapIntegral(dim, 3.21, 1, 0.6, 16), 0.0);
        EXPECT_DOUBLE_EQ(splittingOverlapIntegral(dim, 0.7, 1, 0.6, 16), splittingOverlapIntegral(dim, 0.7, 0.6, 1, 16));
    }
}

TEST(SplittingWeights, ConstraintAndSymmetricDaughtersEqual) {
    for (const auto& name : splittingStencilNames()) {
        const SplittingStencil s = makeSplittingStencil(name);
        for (double eps : {0.3, 0.5, 0.8})
            for (double alpha : {0.4, 0.7, 0.9}) {
                const SplittingWeights w = computeSplittingWeights(s, eps, alpha);
                ASSERT_EQ(static_cast<int>(w.lambda.size()), s.size());
                EXPECT_NEAR(sum(w.lambda), 1.0, 1e-12) << name << " " << eps << " " << alpha;
                const int first = s.hasCentre() ? 1 : 0;
                for (int k = first + 1; k < s.size(); ++k)
                    EXPECT_NEAR(w.lambda[k], w.lambda[first], 1e-10) << name << " " << k;
                EXPECT_GE(w.Estar, 0.0);
                EXPECT_NEAR(w.Estar, w.E / w.c, 1e-15);
                EXPECT_LE(w.massRatio, 1.0);
            }
        if (!s.hasCentre()) {   // square: all four equal, so exactly 1/4
            const SplittingWeights w = computeSplittingWeights(s, 0.5, 0.7);
            for (double l : w.lambda) EXPECT_NEAR(l, 0.25, 1e-14);
            EXPECT_NEAR(w.massRatio, 1.0, 1e-12);
        }
    }
}

TEST(SplittingWeights, MassAndMomentumConserved) {
    const double m = 2.5e-3, h = 0.013;
    for (const auto& p : kPoints) {
        const SplittingStencil s = makeSplittingStencil(std::string(p.stencil));
        const SplittingWeights w = computeSplittingWeights(s, p.eps, p.alpha);
        const double xm[3] = {0.31, -1.2, 0.77};
        const auto off = s.offsets(p.eps, h);
        double mass = 0, mom[3] = {0, 0, 0};
        for (int k = 0; k < s.size(); ++k) {
            const double mk = w.lambda[k] * m;
            mass += mk;
            for (int c = 0; c < 3; ++c) mom[c] += mk * ((xm[c] + off[k][c]) - xm[c]);
        }
        EXPECT_NEAR(mass, m, 1e-12 * m) << p.stencil;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(mom[c], 0.0, 1e-12 * m * p.eps * h) << p.stencil << " " << c;
        // Same with the templated Vec offsets.
        if (s.dim == 2) {
            const auto v = s.offsetsVec<2>(p.eps, h);
            Vec2 mv = Vec2::zero();
            for (int k = 0; k < s.size(); ++k) mv += (w.lambda[k] * m) * v[k];
            EXPECT_NEAR(norm(mv), 0.0, 1e-12 * m * p.eps * h);
        } else {
            const auto v = s.offsetsVec<3>(p.eps, h);
            Vec3 mv = Vec3::zero();
            for (int k = 0; k < s.size(); ++k) mv += (w.lambda[k] * m) * v[k];
            EXPECT_NEAR(norm(mv), 0.0, 1e-12 * m * p.eps * h);
        }
    }
}

TEST(SplittingWeights, QuadratureConverges) {
    // The error of E* against a much finer reference falls monotonically with the resolution
    // (cells per smoothing length), and the default resolution is within the documented error.
    struct Case {
        const char* stencil;
        std::vector<int> n;
        int ref;
    };
    const Case cases[] = {{"hexagonal", {6, 12, 24}, 192}, {"icosahedron", {4, 8, 16}, 48}};
    for (const auto& c : cases) {
        const SplittingStencil s = makeSplittingStencil(std::string(c.stencil));
        const double ref = computeSplittingWeights(s, 0.6, 0.6, c.ref).Estar;
        double prev = 1e300;
        for (int n : c.n) {
            const double err = std::abs(computeSplittingWeights(s, 0.6, 0.6, n).Estar - ref) / ref;
            EXPECT_LT(err, prev) << c.stencil << " n=" << n;
            prev = err;
        }
        EXPECT_LT(prev, 1e-4) << c.stencil;
        const double errDefault = std::abs(computeSplittingWeights(s, 0.6, 0.6).Estar - ref) / ref;
        EXPECT_LT(errDefault, s.dim == 2 ? 1e-5 : 1e-4) << c.stencil;
    }
}

TEST(SplittingWeights, DaughtersCloseToMotherGiveSmallError) {
    const SplittingStencil s = makeSplittingStencil(std::string("hexagonal"));
    const double e1 = computeSplittingWeights(s, 0.05, 0.95).Estar;
    EXPECT_LT(e1, 1e-3);
    EXPECT_GE(e1, 0.0);
    const double e2 = computeSplittingWeights(s, 0.02, 0.99).Estar;
    EXPECT_LT(e2, e1);
    EXPECT_LT(e2, 1e-4);
    // A coarse daughter smoothing length is far worse.
    EXPECT_GT(computeSplittingWeights(s, 0.5, 0.4).Estar, 10 * e1);
}

TEST(SplittingWeights, BruteForceQuadratureAgrees) {
    // e(x)^2 summed directly on one Cartesian grid over the whole support (different spacing,
    // shifted origin) with the optimal lambda reproduces E* within the documented error.
    for (const auto& p : kPoints) {
        const SplittingStencil s = makeSplittingStencil(std::string(p.stencil));
        const SplittingWeights w = computeSplittingWeights(s, p.eps, p.alpha);
        const double bf = splittingDensityErrorBruteForce(s, p.eps, p.alpha, w.lambda, s.dim == 2 ? 32 : 16, 0.123);
        EXPECT_NEAR(bf / w.Estar, 1.0, 1e-4) << p.stencil;
        // lambda is the minimiser: perturbing it (keeping the sum) raises the brute-force error.
        std::vector<double> l2 = w.lambda;
        l2[0] += 0.02;
        l2[1] -= 0.02;
        EXPECT_GT(splittingDensityErrorBruteForce(s, p.eps, p.alpha, l2, s.dim == 2 ? 32 : 16, 0.123), bf)
            << p.stencil;
    }
}

TEST(SplittingWeights, RejectsBadInput) {
    const SplittingStencil s = makeSplittingStencil(std::string("cube"));
    EXPECT_THROW(computeSplittingWeights(s, -0.1, 0.7), std::invalid_argument);
    EXPECT_THROW(computeSplittingWeights(s, 0.5, 0.0), std::invalid_argument);
    EXPECT_THROW(computeSplittingWeights(s, 0.5, 0.7, -1), std::invalid_argument);
    EXPECT_THROW(splittingOverlapIntegral(4, 0, 1, 1, 8), std::invalid_argument);
    EXPECT_THROW(splittingDensityErrorBruteForce(s, 0.5, 0.7, {1.0}, 8), std::invalid_argument);
}
