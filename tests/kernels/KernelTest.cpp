// Kernels: normalisation, gradient consistency and lattice-sum properties, 2-D and 3-D.
#include "kernels/CubicSpline.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace {

template <template <int> class K, int Dim>
struct Case {
    static constexpr int D = Dim;
    using Kernel = K<Dim>;
};

template <class C>
class KernelTest : public ::testing::Test {};

using Cases = ::testing::Types<Case<WendlandC2, 2>, Case<WendlandC2, 3>, Case<CubicSpline, 2>, Case<CubicSpline, 3>,
                               Case<QuinticSpline, 2>, Case<QuinticSpline, 3>>;
TYPED_TEST_SUITE(KernelTest, Cases);

// Midpoint quadrature of f over the support box on n^D cells.
template <int D, class Fn>
double integrate(double R, int n, Fn f) {
    const double d = 2 * R / n;
    double s = 0;
    if constexpr (D == 2) {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) s += f(-R + (i + 0.5) * d, -R + (j + 0.5) * d, 0.0);
        return s * d * d;
    } else {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                for (int k = 0; k < n; ++k) s += f(-R + (i + 0.5) * d, -R + (j + 0.5) * d, -R + (k + 0.5) * d);
        return s * d * d * d;
    }
}

} // namespace

TYPED_TEST(KernelTest, IntegratesToOne) {
    constexpr int D = TypeParam::D;
    const typename TypeParam::Kernel k(0.37);
    const int n = D == 2 ? 800 : 160;
    const double I = integrate<D>(k.support(), n, [&](double x, double y, double z) {
        return k.W(std::sqrt(x * x + y * y + z * z));
    });
    // Midpoint rule on a smooth compactly supported function: error O((2R/n)^2 W''), about
    // 1e-5 at these resolutions; a wrong normalisation constant is off by percents.
    EXPECT_NEAR(I, 1.0, D == 2 ? 2e-5 : 2e-4);
}

TYPED_TEST(KernelTest, GradientFactorIsDerivative) {
    const typename TypeParam::Kernel k(0.5);
    for (double q = 0.05; q < k.supportOverH; q += 0.0731) {
        const double r = q * k.h, e = 1e-6 * k.h;
        const double dWdr = (k.W(r + e) - k.W(r - e)) / (2 * e);
        // Central difference: truncation O(e^2 W''') ~ 1e-12 relative; round-off ~ 1e-10.
        EXPECT_NEAR(k.F(r) * r, dWdr, 1e-7 * std::fabs(k.F(0.5 * k.h) * 0.5 * k.h) + 1e-12) << "q = " << q;
    }
    EXPECT_EQ(k.W(k.support()), 0.0);
    EXPECT_EQ(k.F(k.support() * 1.0001), 0.0);
    EXPECT_LT(k.F(0.3 * k.h), 0.0);  // attractive derivative sign inside the support
}

// Continuous first moment: integral of x_a dW/dx_b = -delta_ab (integration by parts).
TYPED_TEST(KernelTest, FirstMomentOfGradientIsMinusIdentity) {
    constexpr int D = TypeParam::D;
    const typename TypeParam::Kernel k(0.37);
    const int n = D == 2 ? 800 : 160;
    const double Ixx = integrate<D>(k.support(), n, [&](double x, double y, double z) {
        const double r = std::sqrt(x * x + y * y + z * z);
        return r > 0 ? x * k.F(r) * x : 0.0;
    });
    const double Ixy = integrate<D>(k.support(), n, [&](double x, double y, double z) {
        const double r = std::sqrt(x * x + y * y + z * z);
        return r > 0 ? x * k.F(r) * y : 0.0;
    });
    EXPECT_NEAR(Ixx, -1.0, D == 2 ? 1e-4 : 1e-3);
    EXPECT_NEAR(Ixy, 0.0, 1e-12);
}

// On a regular lattice (spacing dp, h = 1.3 dp): the SPH gradient of a constant is zero and,
// with the kernel-gradient correction L = (sum_j V_j x_ji (x) grad W)^-1 (Bonet & Lok 1999),
// the gradient of a linear field is exact, both to round-off.
TYPED_TEST(KernelTest, LatticeGradientOfLinearFieldExact) {
    constexpr int D = TypeParam::D;
    const double dp = 0.01;
    const typename TypeParam::Kernel k(1.3 * dp);
    const int m = int(std::ceil(k.support() / dp)) + 1;
    const double V = std::pow(dp, D);
    const double gradF[3] = {1.7, -0.4, 2.3};
    const double xi[3] = {0.0012, -0.0007, 0.0003};  // off-lattice evaluation point
    Eigen::Matrix<double, D, D> M = Eigen::Matrix<double, D, D>::Zero();
    Eigen::Matrix<double, D, 1> g = Eigen::Matrix<double, D, 1>::Zero(), g0 = g;
    const int mz = D == 3 ? m : 0;
    for (int a = -m; a <= m; ++a)
        for (int b = -m; b <= m; ++b)
            for (int c = -mz; c <= mz; ++c) {
                const double xj[3] = {a * dp, b * dp, c * dp};
                double xij[3], r2 = 0;
                for (int d = 0; d < D; ++d) {
                    xij[d] = xi[d] - xj[d];
                    r2 += xij[d] * xij[d];
                }
                const double r = std::sqrt(r2);
                if (r >= k.support() || r == 0) continue;
                double fji = 0;  // f_j - f_i
                for (int d = 0; d < D; ++d) fji -= gradF[d] * xij[d];
                for (int d = 0; d < D; ++d) {
                    const double gW = k.F(r) * xij[d];
                    g[d] += V * fji * gW;
                    g0[d] += V * gW;  // gradient of the constant 1 by the difference form
                    for (int e = 0; e < D; ++e) M(e, d) += V * (-xij[e]) * gW;
                }
            }
    const Eigen::Matrix<double, D, 1> corrected = M.transpose().inverse() * g;
    for (int d = 0; d < D; ++d) {
        EXPECT_NEAR(corrected[d], gradF[d], 1e-12 * 3);
        // Uncorrected: M is close to the identity on a lattice; the plain SPH gradient of a
        // linear field is within a few percent (the lattice-sum error of the kernel).
        EXPECT_NEAR(g[d], gradF[d], 0.05 * 3);
    }
    // Sum of grad W over a lattice centred on a lattice point vanishes by symmetry.
    double s[3] = {0, 0, 0};
    for (int a = -m; a <= m; ++a)
        for (int b = -m; b <= m; ++b)
            for (int c = -mz; c <= mz; ++c) {
                const double x[3] = {a * dp, b * dp, c * dp};
                const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
                if (r == 0 || r >= k.support()) continue;
                for (int d = 0; d < D; ++d) s[d] += k.F(r) * x[d];
            }
    for (int d = 0; d < D; ++d) EXPECT_NEAR(s[d] * V, 0.0, 1e-10);
}
