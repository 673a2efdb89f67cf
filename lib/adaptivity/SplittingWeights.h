#pragma once
// Optimal daughter masses for particle splitting (Feldman & Bonet 2007; Vacondio et al. 2013).
//
// A mother (x_m, h, m) is replaced by M daughters (x_k = x_m + eps h dir_k, alpha h, lambda_k m).
// The global density error
//   E(lambda) = int (W(x - x_m, h) - sum_k lambda_k W(x - x_k, alpha h))^2 dx
//             = c - 2 b^T lambda + lambda^T A lambda,
//   A_kl = int W_k W_l dx,  b_k = int W_m W_k dx,  c = int W_m^2 dx
// (in units of m^2) is minimised subject to sum_k lambda_k = 1 by solving the KKT system
//   [ A  1 ] [lambda]   [b]
//   [ 1' 0 ] [ mu   ] = [1]
// with Eigen. E* = E / c is non-dimensional and independent of h, so everything is done at h = 1.
//
// Quadrature. Every entry of A, b and c is an overlap integral I(d; h_a, h_b) of two radial
// kernels whose centres are a distance d apart. It is evaluated with the two centres on the x
// axis at -d/2 and +d/2, over the box that bounds the intersection of the two supports, by the
// midpoint rule on cells of size about min(h_a, h_b) / n (n = cellsPerH); the reflection
// symmetry in y (and z) halves (quarters) the grid without any boundary error. The integrand is
// C^2 with a 4th-order zero at the support edges, so the error falls fast with n (see
// docs/variable-resolution.md for the measured convergence: with the defaults below, E* has a
// relative error below about 1e-5 in 2-D and 1e-4 in 3-D over eps, alpha in [0.3, 0.9]).
// Equal distances share one cached integral, so symmetric stencil entries are identical.
//
// Only the Wendland C2 kernel is implemented.

#include "adaptivity/SplittingStencil.h"
#include "core/Config.h"

#include <vector>

namespace sph {

struct SplittingWeights {
    std::vector<Real> lambda;   // mass fractions, one per stencil entry, sum = 1
    Real E = 0;                 // global density error at h = 1, in units of m^2
    Real c = 0;                 // int W_m^2 at h = 1
    Real Estar = 0;             // E / c
    Real massRatio = 0;         // min lambda / max lambda
};

// Default quadrature resolution (cells per smaller smoothing length).
constexpr int kSplittingCellsPerH2D = 48;
constexpr int kSplittingCellsPerH3D = 24;

// Overlap integral int W(|x|, ha) W(|x - d e_x|, hb) dx of two Wendland C2 kernels in dim 2 or 3,
// midpoint rule with about cellsPerH cells per min(ha, hb).
Real splittingOverlapIntegral(int dim, Real d, Real ha, Real hb, int cellsPerH);

// Optimal lambda for the stencil at (eps, alpha); cellsPerH = 0 picks the default for the
// stencil's dimension. Throws std::invalid_argument for eps < 0, alpha <= 0 or cellsPerH < 0.
SplittingWeights computeSplittingWeights(const SplittingStencil& stencil, Real eps, Real alpha, int cellsPerH = 0);

// Independent check: E* for given lambda by brute-force midpoint quadrature of e(x)^2 on one
// Cartesian grid over the whole support (spacing h / cellsPerH, grid offset by 'shift' cells).
Real splittingDensityErrorBruteForce(const SplittingStencil& stencil, Real eps, Real alpha,
                                     const std::vector<Real>& lambda, int cellsPerH, Real shift = 0.5);

} // namespace sph
