#pragma once
// Inline atan2 for y >= 0 for the closed-form boundary integrals: the 3-D wedge moments take
// two angle differences per edge interval within the support (IntegralTriangleClosedForm.h).
// The library call was the largest single item of a 3-D INTEGRAL step (28 % of the run before
// the fifth session, docs/performance.md "Fifth session: INTEGRAL cost"); this one is two
// divisions and a dozen multiply-adds, within 2 ulp of the correctly rounded value
// (IntegralMathTest.MatchesLibraryAtan2: the differences are round-off). (An inline asinh
// through a series for log1p, within 2 ulp too, was only 15 % faster than the library's: not
// used.)
//
// atan2Upper:
// Reduction: z = min(y, |x|) / max(y, |x|) = num / den in [0, 1], nearest node c = j/8, and
//   atan(z) = atan(c) + atan(w),  w = (z - c) / (1 + z c) = (num - c den) / (den + c num),  |w| <= 1/16
// (the last form with fused multiply-adds, so that z's rounding does not enter w), with atan(w)
// from its Taylor series to w^13 (the first term left out, w^15/15, is below 1e-18 |w|); then
// pi/2 - r where y > |x| and pi - r where x < 0.

#include "core/Config.h"

#include <cmath>

namespace sph {

namespace integral {

SPH_HOST_DEVICE inline Real atan2Upper(Real y, Real x) {
    // atan(j/8) = hi + lo, j = 0..8 (computed to 200 bits; lo keeps the sum accurate where
    // atan(w) cancels part of the node's value)
    static constexpr Real nodeHi[9] = {0.0,
                                       0x1.fd5ba9aac2f6ep-4,
                                       0x1.f5b75f92c80ddp-3,
                                       0x1.6f61941e4def1p-2,
                                       0x1.dac670561bb4fp-2,
                                       0x1.1e00babdefeb4p-1,
                                       0x1.4978fa3269ee1p-1,
                                       0x1.700a7c5784634p-1,
                                       0x1.921fb54442d18p-1};
    static constexpr Real nodeLo[9] = {0.0,
                                       -0x1.cd37686760c17p-59,
                                       0x1.8ab6e3cf7afbdp-57,
                                       -0x1.c63aae6f6e918p-56,
                                       0x1.a2b7f222f65e2p-56,
                                       -0x1.928df287a668fp-58,
                                       0x1.2419a87f2a458p-56,
                                       -0x1.8c34d25aadef6p-56,
                                       0x1.1a62633145c07p-55};
    constexpr Real halfPiHi = 0x1.921fb54442d18p+0, halfPiLo = 0x1.1a62633145c07p-54;   // pi/2 = hi + lo
    constexpr Real piHi = 0x1.921fb54442d18p+1, piLo = 0x1.1a62633145c07p-53;
    const Real ax = std::fabs(x);
    const bool swap = y > ax;
    const Real num = swap ? ax : y, den = swap ? y : ax;
    if (!(den > 0)) return std::signbit(x) ? piHi : Real(0);   // y = x = 0 (as std::atan2)
    const Real z = num / den;
    const int j = static_cast<int>(z * 8 + Real(0.5));
    const Real c = Real(j) * Real(0.125);
#ifdef FP_FAST_FMA
    const Real w = std::fma(-c, den, num) / std::fma(c, num, den);   // (z - c) / (1 + z c), without z's rounding
#else
    const Real w = (num - c * den) / (den + c * num);   // no hardware fma (a library one is slow): c = j/8 has 4 bits, the same 1.6 ulp measured
#endif
    const Real w2 = w * w;
    Real s = Real(1.0 / 13);
    s = s * w2 - Real(1.0 / 11);
    s = s * w2 + Real(1.0 / 9);
    s = s * w2 - Real(1.0 / 7);
    s = s * w2 + Real(1.0 / 5);
    s = s * w2 - Real(1.0 / 3);
    Real r = nodeHi[j] + (w + (w * (w2 * s) + nodeLo[j]));
    if (swap) r = (halfPiHi - r) + halfPiLo;
    if (std::signbit(x)) r = (piHi - r) + piLo;
    return r;
}


} // namespace integral

} // namespace sph
