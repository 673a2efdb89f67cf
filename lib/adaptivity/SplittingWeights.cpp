#include "adaptivity/SplittingWeights.h"

#include "kernels/WendlandC2.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph {

namespace {

template <int D>
Real overlap(Real d, Real ha, Real hb, int n) {
    const WendlandC2<D> ka(ha), kb(hb);
    const Real Ra = ka.support(), Rb = kb.support();
    const Real xa = -d / 2, xb = d / 2;
    const Real x0 = std::max(xa - Ra, xb - Rb), x1 = std::min(xa + Ra, xb + Rb);
    if (x1 <= x0) return 0;
    const Real Ly = std::min(Ra, Rb);
    const Real h0 = std::min(ha, hb);
    const int nx = std::max(1, static_cast<int>(std::ceil((x1 - x0) * n / h0)));
    const int ny = std::max(1, static_cast<int>(std::ceil(Ly * n / h0)));
    const Real dx = (x1 - x0) / nx, dy = Ly / ny;
    Real sum = 0;
    for (int i = 0; i < nx; ++i) {
        const Real x = x0 + (i + Real(0.5)) * dx;
        const Real ax2 = (x - xa) * (x - xa), bx2 = (x - xb) * (x - xb);
        Real sx = 0;
        for (int j = 0; j < ny; ++j) {
            const Real y = (j + Real(0.5)) * dy;
            if constexpr (D == 2) {
                const Real y2 = y * y;
                sx += ka.W(std::sqrt(ax2 + y2)) * kb.W(std::sqrt(bx2 + y2));
            } else {
                for (int k = 0; k < ny; ++k) {
                    const Real z = (k + Real(0.5)) * dy;
                    const Real t2 = y * y + z * z;
                    sx += ka.W(std::sqrt(ax2 + t2)) * kb.W(std::sqrt(bx2 + t2));
                }
            }
        }
        sum += sx;
    }
    // Reflection symmetry: y >= 0 (2-D), y, z >= 0 (3-D).
    return D == 2 ? 2 * sum * dx * dy : 4 * sum * dx * dy * dy;
}

// Caches overlap integrals by (d, ha, hb) so that equal distances give identical entries.
struct OverlapCache {
    int dim, n;
    struct Entry { Real d, ha, hb, value; };
    std::vector<Entry> entries;

    Real get(Real d, Real ha, Real hb) {
        if (ha > hb) std::swap(ha, hb);
        for (const auto& e : entries)
            if (std::abs(e.d - d) < 1e-9 && e.ha == ha && e.hb == hb) return e.value;
        const Real v = splittingOverlapIntegral(dim, d, ha, hb, n);
        entries.push_back({d, ha, hb, v});
        return v;
    }
};

Real distance(const std::array<Real, 3>& a, const std::array<Real, 3>& b) {
    const Real dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

} // namespace

Real splittingOverlapIntegral(int dim, Real d, Real ha, Real hb, int cellsPerH) {
    if (cellsPerH < 1) throw std::invalid_argument("splittingOverlapIntegral: cellsPerH must be >= 1");
    if (dim == 2) return overlap<2>(d, ha, hb, cellsPerH);
    if (dim == 3) return overlap<3>(d, ha, hb, cellsPerH);
    throw std::invalid_argument("splittingOverlapIntegral: dim must be 2 or 3");
}

SplittingWeights computeSplittingWeights(const SplittingStencil& stencil, Real eps, Real alpha, int cellsPerH) {
    if (!(eps >= 0) || !(alpha > 0) || cellsPerH < 0)
        throw std::invalid_argument("computeSplittingWeights: need eps >= 0, alpha > 0, cellsPerH >= 0");
    const int n = cellsPerH > 0 ? cellsPerH : (stencil.dim == 2 ? kSplittingCellsPerH2D : kSplittingCellsPerH3D);
    const int M = stencil.size();
    const Real h = 1, hd = alpha * h;
    const auto x = stencil.offsets(eps, h);
    const std::array<Real, 3> xm{0, 0, 0};
    OverlapCache cache{stencil.dim, n, {}};

    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(M + 1, M + 1);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(M + 1);
    Eigen::VectorXd b(M);
    for (int k = 0; k < M; ++k) {
        for (int l = k; l < M; ++l) K(k, l) = K(l, k) = cache.get(distance(x[k], x[l]), hd, hd);
        b[k] = cache.get(distance(x[k], xm), h, hd);
        K(k, M) = K(M, k) = 1;
        rhs[k] = b[k];
    }
    rhs[M] = 1;
    const Real c = cache.get(0, h, h);

    // Scale A and b by 1/c (the constraint row is O(1)) before the solve.
    Eigen::MatrixXd Ks = K;
    Eigen::VectorXd rs = rhs;
    Ks.topLeftCorner(M, M) /= c;
    rs.head(M) /= c;
    const Eigen::VectorXd sol = Ks.fullPivLu().solve(rs);
    Eigen::VectorXd lam = sol.head(M);
    // Restore sum = 1 exactly up to round-off (one correction step on the constraint).
    lam.array() += (1 - lam.sum()) / M;

    const Eigen::MatrixXd A = K.topLeftCorner(M, M);
    SplittingWeights out;
    out.lambda.assign(lam.data(), lam.data() + M);
    out.c = c;
    out.E = c - 2 * b.dot(lam) + lam.dot(A * lam);
    out.Estar = out.E / c;
    out.massRatio = lam.minCoeff() / lam.maxCoeff();
    return out;
}

Real splittingDensityErrorBruteForce(const SplittingStencil& stencil, Real eps, Real alpha,
                                     const std::vector<Real>& lambda, int cellsPerH, Real shift) {
    if (static_cast<int>(lambda.size()) != stencil.size() || cellsPerH < 1)
        throw std::invalid_argument("splittingDensityErrorBruteForce: bad lambda size or cellsPerH");
    const Real h = 1;
    const auto x = stencil.offsets(eps, h);
    const int M = stencil.size();
    const Real R = std::max(2 * h, eps * h + 2 * alpha * h);
    const Real dx = h / cellsPerH;
    const int n0 = static_cast<int>(std::floor(-R / dx - shift)), n1 = static_cast<int>(std::ceil(R / dx - shift));
    auto eval = [&](auto kernelTag) {
        using K = decltype(kernelTag);
        const K km(h), kd(alpha * h);
        Real E = 0, c = 0;
        const int nz0 = stencil.dim == 3 ? n0 : 0, nz1 = stencil.dim == 3 ? n1 : 0;
        for (int i = n0; i <= n1; ++i)
            for (int j = n0; j <= n1; ++j)
                for (int k = nz0; k <= nz1; ++k) {
                    const Real p[3] = {(i + shift) * dx, (j + shift) * dx, stencil.dim == 3 ? (k + shift) * dx : 0};
                    const Real wm = km.W(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
                    Real e = wm;
                    for (int q = 0; q < M; ++q) {
                        const Real rx = p[0] - x[q][0], ry = p[1] - x[q][1], rz = p[2] - x[q][2];
                        e -= lambda[q] * kd.W(std::sqrt(rx * rx + ry * ry + rz * rz));
                    }
                    E += e * e;
                    c += wm * wm;
                }
        return E / c;   // the cell volume cancels
    };
    if (stencil.dim == 2) return eval(WendlandC2<2>(1));
    return eval(WendlandC2<3>(1));
}

} // namespace sph
