// Rigid-body mass properties from a closed surface (bodies/BodyMassProperties.h).
#include "bodies/BodyMassProperties.h"

#include "core/InputError.h"

#include <cmath>

namespace sph {

namespace {

using M3 = std::array<std::array<double, 3>, 3>;

// Centre and inertia from the volume V, first moment m1 and second moment S (both about o).
void finish(BodyMassProperties& b, const std::array<double, 3>& o, double V,
            const std::array<double, 3>& m1, M3 S, const std::string& name) {
    if (!(V > 0) || !std::isfinite(V))
        throw RunError("body '" + name + "': its surface encloses no positive " +
                       (b.dimension == 2 ? std::string("area") : std::string("volume")) + " (" +
                       std::to_string(V) +
                       "): not closed, empty, or oriented inwards (triangles must be "
                       "counter-clockwise seen from outside)");
    b.volume = V;
    b.mass = b.density * V;
    std::array<double, 3> c{m1[0] / V, m1[1] / V, m1[2] / V};
    // Parallel-axis shift of the second moment to the centre: S_c = S - V c c^T (c about o).
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) S[i][j] -= V * c[i] * c[j];
    const double tr = S[0][0] + S[1][1] + S[2][2];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) b.inertia[i][j] = b.density * ((i == j ? tr : 0.0) - S[i][j]);
    for (int k = 0; k < 3; ++k) b.centre[k] = o[k] + c[k];
}

void checkDensity(const std::string& name, double density) {
    if (!(density > 0) || !std::isfinite(density))
        throw RunError("body '" + name + "': density must be positive (got " +
                       std::to_string(density) + ")");
}

} // namespace

BodyMassProperties bodyMassProperties3(const std::string& name,
                                       const std::vector<std::array<double, 3>>& points,
                                       const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                       double density) {
    checkDensity(name, density);
    BodyMassProperties b;
    b.dimension = 3;
    b.density = density;
    // Reference point: the mean of the points (keeps the determinants well conditioned far
    // from the origin).
    std::array<double, 3> o{0, 0, 0};
    for (const auto& p : points)
        for (int k = 0; k < 3; ++k) o[k] += p[k] / double(points.size());
    double V = 0;
    std::array<double, 3> m1{0, 0, 0};
    M3 S{};
    for (const auto& t : triangles) {
        std::array<std::array<double, 3>, 3> v;
        for (int i = 0; i < 3; ++i) {
            if (t[i] >= points.size())
                throw RunError("body '" + name + "': triangle index " + std::to_string(t[i]) +
                               " beyond the " + std::to_string(points.size()) + " points");
            for (int k = 0; k < 3; ++k) v[i][k] = points[t[i]][k] - o[k];
        }
        const double det = v[0][0] * (v[1][1] * v[2][2] - v[1][2] * v[2][1]) -
                           v[0][1] * (v[1][0] * v[2][2] - v[1][2] * v[2][0]) +
                           v[0][2] * (v[1][0] * v[2][1] - v[1][1] * v[2][0]);
        const double Vt = det / 6;
        std::array<double, 3> s{v[0][0] + v[1][0] + v[2][0], v[0][1] + v[1][1] + v[2][1],
                                v[0][2] + v[1][2] + v[2][2]};
        V += Vt;
        for (int k = 0; k < 3; ++k) m1[k] += Vt * s[k] / 4;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                S[i][j] += Vt / 20 *
                           (v[0][i] * v[0][j] + v[1][i] * v[1][j] + v[2][i] * v[2][j] + s[i] * s[j]);
    }
    finish(b, o, V, m1, S, name);
    return b;
}

BodyMassProperties bodyMassProperties2(const std::string& name,
                                       const std::vector<std::array<double, 2>>& points,
                                       double density) {
    checkDensity(name, density);
    BodyMassProperties b;
    b.dimension = 2;
    b.density = density;
    std::array<double, 3> o{0, 0, 0};
    for (const auto& p : points)
        for (int k = 0; k < 2; ++k) o[k] += p[k] / double(points.size());
    double A = 0;
    std::array<double, 3> m1{0, 0, 0};
    M3 S{};
    const std::size_t n = points.size();
    for (std::size_t e = 0; e < n; ++e) {
        const double ax = points[e][0] - o[0], ay = points[e][1] - o[1];
        const double bx = points[(e + 1) % n][0] - o[0], by = points[(e + 1) % n][1] - o[1];
        const double At = (ax * by - ay * bx) / 2;
        const double sx = ax + bx, sy = ay + by;
        A += At;
        m1[0] += At * sx / 3;
        m1[1] += At * sy / 3;
        S[0][0] += At / 12 * (ax * ax + bx * bx + sx * sx);
        S[1][1] += At / 12 * (ay * ay + by * by + sy * sy);
        S[0][1] += At / 12 * (ax * ay + bx * by + sx * sy);
    }
    S[1][0] = S[0][1];
    finish(b, o, A, m1, S, name);
    // finish() formed the 3-D tensor of a body with no z extent: Ixx = rho int y^2,
    // Iyy = rho int x^2, Izz = rho int (x^2 + y^2), Ixy = -rho int xy: the lamina's tensor.
    return b;
}

BodyMassProperties combineBodyMassProperties(const std::vector<BodyMassProperties>& parts) {
    if (parts.empty()) throw RunError("combineBodyMassProperties: no parts");
    if (parts.size() == 1) return parts.front();
    BodyMassProperties b;
    b.dimension = parts.front().dimension;
    for (const auto& p : parts) {
        b.volume += p.volume;
        b.mass += p.mass;
        for (int k = 0; k < 3; ++k) b.centre[k] += p.mass * p.centre[k];
    }
    for (int k = 0; k < 3; ++k) b.centre[k] /= b.mass;
    b.density = b.mass / b.volume;
    // Parallel axis (Steiner): I_c = I_p + m (|r|^2 1 - r r^T), r = c_p - c.
    for (const auto& p : parts) {
        const std::array<double, 3> r{p.centre[0] - b.centre[0], p.centre[1] - b.centre[1],
                                      p.centre[2] - b.centre[2]};
        const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                b.inertia[i][j] += p.inertia[i][j] + p.mass * ((i == j ? r2 : 0.0) - r[i] * r[j]);
    }
    return b;
}

} // namespace sph
