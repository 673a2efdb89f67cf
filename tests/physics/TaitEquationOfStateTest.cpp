// Tait equation of state: the integer-power path agrees with pow(), and density() inverts it.
#include "physics/TaitEquationOfState.h"

#include <gtest/gtest.h>

using namespace sph;

TEST(TaitEquationOfState, IntegerPowersMatchPow) {
    for (double gamma : {7.0, 7.5, 1.4}) {
        const double c0 = 30, rho0 = 1000, B = c0 * c0 * rho0 / gamma;
        const TaitEquationOfState eos{rho0, gamma, B, c0};
        for (double rho = 700; rho <= 1300; rho += 7.3) {
            const double p = B * (std::pow(rho / rho0, gamma) - 1);
            const double c = c0 * std::pow(rho / rho0, 0.5 * (gamma - 1));
            // products and pow() differ by a few ulp of (rho/rho0)^gamma, i.e. of B
            EXPECT_NEAR(eos.pressure(rho), p, 1e-13 * B) << "gamma " << gamma << " rho " << rho;
            EXPECT_NEAR(eos.soundSpeed(rho), c, 1e-13 * c0);
            EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-10 * rho);
        }
    }
    EXPECT_EQ(integerPower(1.1, 0), 1.0);
    EXPECT_DOUBLE_EQ(integerPower(1.1, 7), std::pow(1.1, 7));
}
