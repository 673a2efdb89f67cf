#pragma once
// Structure-of-arrays particle storage (DualSPHysics style): one contiguous array per
// field, all in the same order, reordered together by cell. Every particle carries its own
// mass and smoothing length so that variable resolution needs no new layout.

#include "core/Config.h"
#include "core/Vec.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sph {

enum class ParticleType : std::uint8_t { fluid = 0, wall = 1, body = 2 };

template <int D>
struct ParticleSet {
    std::vector<Vec<D>> x;              // position [m]
    std::vector<Vec<D>> v;              // velocity [m/s]
    std::vector<Real> rho;              // density [kg/m^D]
    std::vector<Real> mass;             // mass [kg]
    std::vector<Real> h;                // smoothing length [m]
    std::vector<std::uint8_t> type;     // ParticleType
    std::vector<std::int64_t> id;       // stable identity, survives reordering
    std::vector<std::int8_t> level;     // refinement level (0 = base resolution)

    std::size_t size() const { return x.size(); }

    void resize(std::size_t n) {
        x.resize(n);
        v.resize(n);
        rho.resize(n);
        mass.resize(n);
        h.resize(n);
        type.resize(n);
        id.resize(n);
        level.resize(n);
    }

    void reserve(std::size_t n) {
        x.reserve(n);
        v.reserve(n);
        rho.reserve(n);
        mass.reserve(n);
        h.reserve(n);
        type.reserve(n);
        id.reserve(n);
        level.reserve(n);
    }

    void push_back(const Vec<D>& xi, const Vec<D>& vi, Real rhoi, Real mi, Real hi,
                   ParticleType t, std::int64_t idi, std::int8_t lvl = 0) {
        x.push_back(xi);
        v.push_back(vi);
        rho.push_back(rhoi);
        mass.push_back(mi);
        h.push_back(hi);
        type.push_back(static_cast<std::uint8_t>(t));
        id.push_back(idi);
        level.push_back(lvl);
    }

    // The first field whose length differs from x's, or nullptr when all agree.
    const char* mismatchedField() const {
        const std::size_t n = x.size();
        if (v.size() != n) return "v";
        if (rho.size() != n) return "rho";
        if (mass.size() != n) return "mass";
        if (h.size() != n) return "h";
        if (type.size() != n) return "type";
        if (id.size() != n) return "id";
        if (level.size() != n) return "level";
        return nullptr;
    }

    std::size_t count(ParticleType t) const {
        std::size_t n = 0;
        for (auto ti : type) n += (ti == static_cast<std::uint8_t>(t));
        return n;
    }
};

} // namespace sph
