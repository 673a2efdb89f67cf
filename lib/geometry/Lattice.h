#pragma once
// The global particle lattice of a case: spacing dp, points at origin + (i + 1/2) dp on each
// axis for integer i (negative i lie below the origin). The origin is the first wall's min
// corner, so lattice-aligned boxes have their faces half-way between lattice points: fluid
// particles sit dp/2 inside a face, wall particles (k + 1/2) dp outside it.

#include "core/Config.h"
#include "core/Vec.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace sph::geometry {

template <int D>
using Index = std::array<std::int64_t, D>;

struct IndexRange {
    std::int64_t lo = 0;
    std::int64_t hi = -1;   // inclusive; hi < lo = empty
    bool empty() const { return hi < lo; }
    std::int64_t size() const { return empty() ? 0 : hi - lo + 1; }
};

// Relative tolerance (in units of dp) under which a coordinate counts as lying exactly on a
// lattice point or on a face; shared by the lattice ranges and the regions' tolerance.
constexpr Real latticeTolerance = 1e-6;

template <int D>
struct Lattice {
    Vec<D> origin;
    Real dp = 0;

    Vec<D> point(const Index<D>& i) const {
        Vec<D> x;
        for (int k = 0; k < D; ++k) x[k] = origin[k] + (Real(i[k]) + Real(0.5)) * dp;
        return x;
    }

    // Lattice coordinate t of x along axis k, so that x = point at index t (fractional).
    Real coordinate(int k, Real x) const { return (x - origin[k]) / dp - Real(0.5); }

    // Indices i whose lattice point lies strictly inside (a, b) along axis k. A bound that is
    // infinite is clipped to +-limit indices (the caller intersects with finite bounds).
    IndexRange inside(int k, Real a, Real b, std::int64_t limit = std::int64_t(1) << 40) const {
        IndexRange r;
        r.lo = std::isfinite(a) ? std::int64_t(std::floor(snap(coordinate(k, a)))) + 1 : -limit;
        r.hi = std::isfinite(b) ? std::int64_t(std::ceil(snap(coordinate(k, b)))) - 1 : limit;
        return r;
    }

    // The index of the lattice point nearest to x along axis k.
    std::int64_t nearest(int k, Real x) const {
        return std::int64_t(std::llround(coordinate(k, x)));
    }

private:
    static Real snap(Real t) {
        const Real r = std::round(t);
        return std::abs(t - r) < latticeTolerance ? r : t;
    }
};

// Packs a lattice index into one 64-bit key (21 bits per axis, offset so negative indices
// fit). Valid for |i| < 2^20 on every axis; keyFits() checks.
constexpr std::int64_t keyHalfRange = std::int64_t(1) << 20;

template <int D>
inline bool keyFits(const Index<D>& i) {
    for (int k = 0; k < D; ++k)
        if (i[k] < -keyHalfRange || i[k] >= keyHalfRange) return false;
    return true;
}

template <int D>
inline std::uint64_t latticeKey(const Index<D>& i) {
    std::uint64_t key = 0;
    for (int k = 0; k < D; ++k) key = (key << 21) | std::uint64_t(i[k] + keyHalfRange);
    return key;
}

// Visits every index of the box lo..hi (inclusive), axis 0 fastest.
template <int D, class F>
inline void forEachIndex(const Index<D>& lo, const Index<D>& hi, F&& f) {
    for (int k = 0; k < D; ++k)
        if (hi[k] < lo[k]) return;
    Index<D> i = lo;
    for (;;) {
        f(i);
        int k = 0;
        while (k < D) {
            if (++i[k] <= hi[k]) break;
            i[k] = lo[k];
            ++k;
        }
        if (k == D) return;
    }
}

} // namespace sph::geometry
