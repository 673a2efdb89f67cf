// The inline atan2 of the closed-form boundary integrals (boundary/IntegralMath.h) against the
// long double atan2l (64-bit mantissa: its error, below 1e-19 relative, is far under one double
// ulp), so that replacing std::atan2 by it changes the INTEGRAL results by round-off only.
#include "boundary/IntegralMath.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace sph;

namespace {

// |r - ref| in units of the double ulp at |ref|.
double ulpError(double r, long double ref) {
    const double a = std::fabs(double(ref));
    const double ulp = std::nextafter(a, 1e300) - a;
    return double(std::fabs((long double)r - ref) / ulp);
}

} // namespace

// Random y >= 0 and x of both signs, of comparable size and 20 decades apart (ratios near 0, 1
// and infinity, every node interval of the reduction), and the node boundaries z = (2j +- 1)/16:
// within 2 ulp (1.4 measured here, 1.6 over 2e7 random points; libm's own atan2 is within 0.52 ulp on the same points, so the
// two differ by about 2 ulp at most).
TEST(IntegralMath, MatchesLibraryAtan2) {
    std::mt19937_64 gen(12345);
    std::uniform_real_distribution<double> u(-1, 1), decade(-20, 20);
    double worst = 0;
    int n = 0;
    for (int i = 0; i < 2000000; ++i, ++n) {
        const double y = std::fabs(u(gen)) * std::pow(10.0, i % 3 == 0 ? decade(gen) : 0.0);
        const double x = u(gen) * std::pow(10.0, i % 5 == 0 ? decade(gen) : 0.0);
        worst = std::max(worst, ulpError(integral::atan2Upper(y, x), atan2l((long double)y, (long double)x)));
    }
    for (int j = 0; j <= 16; ++j)
        for (int s = -50; s <= 50; ++s, ++n) {
            const double y = std::nextafter(j / 16.0, 2.0) + s * 1e-17, x = 1;   // z near a node boundary
            if (y < 0) continue;
            worst = std::max(worst, ulpError(integral::atan2Upper(y, x), atan2l((long double)y, (long double)x)));
            worst = std::max(worst, ulpError(integral::atan2Upper(x, y), atan2l((long double)x, (long double)y)));
            worst = std::max(worst, ulpError(integral::atan2Upper(y, -x), atan2l((long double)y, -(long double)x)));
        }
    std::printf("atan2Upper: worst %.3f ulp over %d points\n", worst, n);
    EXPECT_LT(worst, 2.0);
    // the edge cases std::atan2 defines: on the axes
    EXPECT_EQ(integral::atan2Upper(0, 1), 0.0);
    EXPECT_EQ(integral::atan2Upper(0, 0), 0.0);
    EXPECT_DOUBLE_EQ(integral::atan2Upper(1, 0), std::atan2(1.0, 0.0));
    EXPECT_DOUBLE_EQ(integral::atan2Upper(0, -1), std::atan2(0.0, -1.0));
    EXPECT_DOUBLE_EQ(integral::atan2Upper(1, -1), std::atan2(1.0, -1.0));
}
