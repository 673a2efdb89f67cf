#pragma once
// Fixed-size vector for particle positions and velocities, usable in pair loops
// on host and device (no std:: containers, no virtual calls).

#include "core/Config.h"

#include <cmath>

namespace sph {

template <int D>
struct Vec {
    Real c[D];

    SPH_HOST_DEVICE static constexpr Vec zero() {
        Vec v{};
        for (int k = 0; k < D; ++k) v.c[k] = Real(0);
        return v;
    }
    SPH_HOST_DEVICE constexpr Real& operator[](int k) { return c[k]; }
    SPH_HOST_DEVICE constexpr const Real& operator[](int k) const { return c[k]; }

    SPH_HOST_DEVICE Vec& operator+=(const Vec& o) {
        for (int k = 0; k < D; ++k) c[k] += o.c[k];
        return *this;
    }
    SPH_HOST_DEVICE Vec& operator-=(const Vec& o) {
        for (int k = 0; k < D; ++k) c[k] -= o.c[k];
        return *this;
    }
    SPH_HOST_DEVICE Vec& operator*=(Real s) {
        for (int k = 0; k < D; ++k) c[k] *= s;
        return *this;
    }
};

template <int D>
SPH_HOST_DEVICE inline Vec<D> operator+(Vec<D> a, const Vec<D>& b) { return a += b; }
template <int D>
SPH_HOST_DEVICE inline Vec<D> operator-(Vec<D> a, const Vec<D>& b) { return a -= b; }
template <int D>
SPH_HOST_DEVICE inline Vec<D> operator*(Vec<D> a, Real s) { return a *= s; }
template <int D>
SPH_HOST_DEVICE inline Vec<D> operator*(Real s, Vec<D> a) { return a *= s; }
template <int D>
SPH_HOST_DEVICE inline Vec<D> operator-(Vec<D> a) { return a *= Real(-1); }

template <int D>
SPH_HOST_DEVICE inline Real dot(const Vec<D>& a, const Vec<D>& b) {
    Real s = 0;
    for (int k = 0; k < D; ++k) s += a.c[k] * b.c[k];
    return s;
}
template <int D>
SPH_HOST_DEVICE inline Real norm2(const Vec<D>& a) { return dot(a, a); }
template <int D>
SPH_HOST_DEVICE inline Real norm(const Vec<D>& a) { return std::sqrt(dot(a, a)); }

template <int D>
inline bool isFinite(const Vec<D>& a) {
    for (int k = 0; k < D; ++k)
        if (!std::isfinite(a.c[k])) return false;
    return true;
}

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

} // namespace sph
