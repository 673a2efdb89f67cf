#include "geometry/InitialParticles.h"

#include "geometry/Lattice.h"
#include "geometry/Region.h"
#include "geometry/WallGeometry.h"
#include "kernels/KernelSupport.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace sph::geometry {

namespace {

const char* axisName(int k) { return k == 0 ? "x" : (k == 1 ? "y" : "z"); }

std::string num(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

template <int D>
Vec<D> toVec(const Vector3& a) {
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = a[k];
    return v;
}

template <int D>
std::string str(const Vec<D>& v) {
    std::string s = "(";
    for (int k = 0; k < D; ++k) s += (k ? " " : "") + num(v[k]);
    return s + ")";
}

template <int D>
void checkBox(const Box& b, const std::string& file, int line, const std::string& key) {
    for (int k = 0; k < D; ++k) {
        if (!(std::isfinite(b.min[k]) && std::isfinite(b.max[k]) && b.min[k] < b.max[k]))
            throw InputError(file, line, key,
                             std::string("min < max on every axis (") + axisName(k) + ": min " +
                                 num(b.min[k]) + ", max " + num(b.max[k]) + ")");
    }
}

bool isMultiple(Real length, Real dp) {
    const Real n = length / dp;
    return std::abs(n - std::round(n)) < 1e-6;
}

} // namespace

int wallLayers(const Schemes& schemes) {
    const double t = supportRadiusOverH(schemes.kernel) * schemes.hOverDp;
    return std::max(1, int(std::ceil(t - 1e-9)));
}

Real hydrostaticDensity(Real rho0, Real B, Real gamma, Real g, Real depth) {
    return rho0 * std::pow(Real(1) + rho0 * g * depth / B, Real(1) / gamma);
}

Real taitPressure(Real rho, Real rho0, Real B, Real gamma) {
    return B * (std::pow(rho / rho0, gamma) - Real(1));
}

template <int D>
InitialParticles<D> buildInitialParticles(const PreProcessSettings& pre,
                                          const PhysicalProperties& physics,
                                          const Schemes& schemes, const BuildOptions& options) {
    const std::string& pf = options.preProcessFile;
    if (physics.dimension != D)
        throw std::logic_error("buildInitialParticles: dimension " +
                               std::to_string(physics.dimension) + " built as " +
                               std::to_string(D) + "-D");
    if (!(pre.dp > 0) || !std::isfinite(pre.dp)) throw InputError(pf, 0, "dp", "a positive number");
    if (pre.walls.empty() && !pre.domainGiven)
        throw InputError(pf, 0, "walls", "at least one wall entry (or a domain)");
    if (pre.domainGiven) checkBox<D>(pre.domain, pf, 0, "domain");
    if (pre.fluids.empty()) throw InputError(pf, 0, "fluid", "at least one fluid entry");

    InitialParticles<D> r;
    const Real dp = pre.dp;
    r.dp = dp;
    r.h = schemes.hOverDp * dp;
    r.supportRadius = supportRadiusOverH(schemes.kernel) * r.h;
    r.nLayers = wallLayers(schemes);
    r.rho0 = physics.rho0;
    r.gamma = physics.equationOfState.gamma;
    const Real tol = latticeTolerance * dp;

    // ---------------------------------------------------------------- walls
    std::vector<std::unique_ptr<WallGeometry<D>>> walls;
    for (const WallSpec& w : pre.walls) {
        const std::string key = "walls." + w.name;
        if (w.kind != "box")
            throw InputError(pf, w.line, key,
                             "a box wall: '" + w.kind +
                                 "' walls (surfaces from constant/triSurface) are not available "
                                 "yet in this version");
        checkBox<D>(w.box, pf, w.line, key + ".box");
        walls.push_back(std::make_unique<BoxWall<D>>(toVec<D>(w.box.min), toVec<D>(w.box.max),
                                                     w.openFaces, tol));
    }
    // The lattice is anchored to the first wall (to the domain in a case without walls).
    Lattice<D> lattice{walls.empty() ? toVec<D>(pre.domain.min) : walls.front()->anchor(), dp};
    r.latticeOrigin = lattice.origin;

    for (const WallSpec& w : pre.walls) {
        const std::string key = "walls." + w.name + ".box";
        bool aligned = true;
        for (int k = 0; k < D; ++k) {
            const IndexRange in = lattice.inside(k, w.box.min[k], w.box.max[k]);
            if (in.empty())
                throw InputError(pf, w.line, key,
                                 std::string("a box wider than dp along ") + axisName(k) +
                                     " (it holds no lattice point)");
            if (!keyFits<1>({in.lo - r.nLayers}) || !keyFits<1>({in.hi + r.nLayers}))
                throw InputError(pf, 0, "dp",
                                 "a larger dp: the lattice would need more than 2^20 points "
                                 "along " + std::string(axisName(k)));
            aligned = aligned && isMultiple(w.box.max[k] - w.box.min[k], dp) &&
                      isMultiple(w.box.min[k] - lattice.origin[k], dp);
        }
        if (!aligned)
            r.warnings.push_back("wall '" + w.name +
                                 "': its faces are not on the lattice (box sizes and offsets "
                                 "from the first wall are not multiples of dp = " + num(dp) +
                                 "); particles are placed on the nearest lattice points");
    }

    std::vector<Index<D>> idx;                   // lattice index of every particle
    std::unordered_map<std::uint64_t, bool> filled;  // key -> is a wall particle
    for (std::size_t w = 0; w < walls.size(); ++w) {
        std::vector<Index<D>> local;
        walls[w]->generate(lattice, r.nLayers, local);
        EntryCount e{pre.walls[w].name, true, pre.walls[w].kind, 0, 0, 0};
        for (const Index<D>& i : local) {
            if (filled.emplace(latticeKey<D>(i), true).second) {
                idx.push_back(i);
                ++e.count;
            }
        }
        r.entries.push_back(e);
    }
    r.nWall = idx.size();

    // ---------------------------------------------------------------- fluid
    std::vector<const Region<D>*> sides;
    for (const auto& w : walls) sides.push_back(&w->fluidSide());
    const BoxRegion<D> domainRegion(toVec<D>(pre.domain.min), toVec<D>(pre.domain.max), tol);
    if (walls.empty()) sides.push_back(&domainRegion);   // fluid fills the domain
    const IntersectionRegion<D> container(sides);
    const Bounds<D> containerBounds = container.bounds();

    for (const FluidSpec& f : pre.fluids) {
        const std::string key = "fluid." + f.name;
        std::unique_ptr<Region<D>> region;
        if (f.kind == "box") {
            checkBox<D>(f.box, pf, f.line, key + ".box");
            region = std::make_unique<BoxRegion<D>>(toVec<D>(f.box.min), toVec<D>(f.box.max), tol);
        } else if (f.kind == "fillBelow") {
            if (!std::isfinite(f.level)) throw InputError(pf, f.line, key + ".fillBelow", "a number");
            region = std::make_unique<BelowLevelRegion<D>>(D - 1, f.level, tol);
        } else {
            throw InputError(pf, f.line, key,
                             "box or fillBelow: '" + f.kind +
                                 "' fluid regions are not available yet in this version");
        }
        EntryCount e{f.name, false, f.kind, 0, 0, 0};
        // Loop over the region's lattice points that can lie in the container; a fluid box
        // reaching beyond it is reported as clipped.
        const Bounds<D> rb = region->bounds();
        const Bounds<D> loopBounds = rb.intersect(containerBounds);
        bool beyond = false;
        for (int k = 0; k < D; ++k)
            beyond = beyond || rb.min[k] < containerBounds.min[k] - tol ||
                     rb.max[k] > containerBounds.max[k] + tol;
        if (!loopBounds.empty()) {
            if (!loopBounds.bounded())
                throw InputError(pf, f.line, key, "a fluid region inside a closed box wall or the domain");
            Index<D> lo, hi;
            for (int k = 0; k < D; ++k) {
                const IndexRange in = lattice.inside(k, loopBounds.min[k], loopBounds.max[k]);
                lo[k] = in.lo;
                hi[k] = in.hi;
            }
            forEachIndex<D>(lo, hi, [&](const Index<D>& i) {
                const Vec<D> x = lattice.point(i);
                if (!region->contains(x)) return;
                if (!container.contains(x)) {
                    ++e.clipped;
                    return;
                }
                auto [it, inserted] = filled.emplace(latticeKey<D>(i), false);
                if (!inserted) {
                    if (it->second) ++e.clipped;
                    else ++e.alreadyFilled;
                    return;
                }
                idx.push_back(i);
                ++e.count;
            });
        }
        if (e.count == 0)
            r.warnings.push_back("fluid '" + f.name +
                                 "' produced no particles (its region lies outside the walls' "
                                 "inner region" +
                                 std::string(e.alreadyFilled ? " or was filled by earlier entries)"
                                                             : ")"));
        else if (e.clipped > 0 || (f.kind == "box" && beyond))
            r.warnings.push_back("fluid '" + f.name +
                                 "': part of its box lies in a wall or outside the walls' inner "
                                 "region and was not filled");
        r.entries.push_back(e);
    }
    r.nFluid = idx.size() - r.nWall;
    if (r.nFluid == 0)
        throw InputError(pf, 0, "fluid",
                         "fluid entries that produce particles: every fluid region lies outside "
                         "the walls' inner region");

    // ---------------------------------------------------------------- hydrostatics
    Vec<D> g = toVec<D>(physics.gravity);
    const Real gmag = norm(g);
    r.gravity = gmag;
    Vec<D> up = Vec<D>::zero();
    up[D - 1] = 1;
    if (gmag > 0) up = g * (Real(-1) / gmag);
    int vert = D - 1;
    for (int k = 0; k < D; ++k)
        if (std::abs(up[k]) > std::abs(up[vert]) + 1e-12) vert = k;
    r.verticalAxis = vert;

    const std::size_t n = idx.size();
    std::vector<Vec<D>> x(n);
    std::vector<Real> height(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = lattice.point(idx[i]);
        height[i] = dot(x[i], up);
    }
    auto columnKey = [&](Index<D> i) {
        i[vert] = 0;
        return latticeKey<D>(i);
    };
    std::unordered_map<std::uint64_t, Real> surface;   // column -> free-surface height
    Real minFluid = std::numeric_limits<Real>::infinity();
    Real maxSurface = -std::numeric_limits<Real>::infinity();
    for (std::size_t i = r.nWall; i < n; ++i) {
        const Real s = height[i] + Real(0.5) * dp;
        auto [it, inserted] = surface.emplace(columnKey(idx[i]), s);
        if (!inserted) it->second = std::max(it->second, s);
        minFluid = std::min(minFluid, height[i]);
        maxSurface = std::max(maxSurface, s);
    }
    r.Hfluid = maxSurface - (minFluid - Real(0.5) * dp);

    const EquationOfStateSettings& eos = physics.equationOfState;
    r.c0Auto = eos.c0Auto;
    if (eos.c0Auto) {
        if (!(gmag > 0))
            throw InputError(options.physicalPropertiesFile, 0, "equationOfState.c0",
                             "a number: c0: auto (coefSound*sqrt(g*Hfluid)) needs a non-zero "
                             "gravity");
        r.c0 = eos.coefSound * std::sqrt(gmag * r.Hfluid);
    } else {
        r.c0 = eos.c0;
    }
    if (!(r.c0 > 0) || !std::isfinite(r.c0))
        throw InputError(options.physicalPropertiesFile, 0, "equationOfState.c0", "a positive number");
    r.B = r.c0 * r.c0 * r.rho0 / r.gamma;

    // Depth of every particle below the surface of its column; wall particles outside every
    // fluid column take the nearest column within nLayers columns (dry: depth 0).
    std::vector<Real> depth(n, 0);
    for (std::size_t i = r.nWall; i < n; ++i) depth[i] = surface.at(columnKey(idx[i])) - height[i];
    Index<D> offLo, offHi;
    for (int k = 0; k < D; ++k) {
        offLo[k] = k == vert ? 0 : -r.nLayers;
        offHi[k] = k == vert ? 0 : r.nLayers;
    }
    for (std::size_t i = 0; i < r.nWall; ++i) {
        Real s = -std::numeric_limits<Real>::infinity();
        if (auto it = surface.find(columnKey(idx[i])); it != surface.end()) {
            s = it->second;
        } else {
            std::int64_t best = std::numeric_limits<std::int64_t>::max();
            forEachIndex<D>(offLo, offHi, [&](const Index<D>& o) {
                Index<D> c = idx[i];
                std::int64_t d2 = 0;
                for (int k = 0; k < D; ++k) {
                    c[k] += o[k];
                    d2 += o[k] * o[k];
                }
                if (!keyFits<D>(c)) return;
                auto it = surface.find(columnKey(c));
                if (it == surface.end()) return;
                if (d2 < best || (d2 == best && it->second > s)) {
                    best = d2;
                    s = it->second;
                }
            });
        }
        if (std::isfinite(s)) depth[i] = std::max(Real(0), s - height[i]);
    }

    // ---------------------------------------------------------------- particles
    // Mass = initial density x lattice volume, so that m/rho is the volume each particle
    // occupies and the discrete pressure gradient balances gravity from the first step.
    // (DualSPHysics gives every particle rho0 dp^D; in the 5 s still-water test that start
    // leaves 1.8 times the spurious speed and a 7 % pressure deficit: docs/validation.md.)
    const Real latticeVolume = std::pow(dp, D);
    r.particles.reserve(n);
    r.p.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Real rho = gmag > 0 ? hydrostaticDensity(r.rho0, r.B, r.gamma, gmag, depth[i]) : r.rho0;
        r.particles.push_back(x[i], Vec<D>::zero(), rho, rho * latticeVolume, r.h,
                              i < r.nWall ? ParticleType::wall : ParticleType::fluid,
                              std::int64_t(i), 0);
        r.p.push_back(taitPressure(rho, r.rho0, r.B, r.gamma));
    }

    // ---------------------------------------------------------------- domain
    if (pre.domainGiven) {
        r.domain = pre.domain;
        r.domainGiven = true;
        std::size_t outside = 0, first = 0;
        for (std::size_t i = 0; i < n; ++i) {
            bool in = true;
            for (int k = 0; k < D; ++k)
                in = in && x[i][k] >= pre.domain.min[k] - tol && x[i][k] <= pre.domain.max[k] + tol;
            if (!in && outside++ == 0) first = i;
        }
        if (outside > 0)
            throw InputError(pf, 0, "domain",
                             "a domain holding every particle: " + std::to_string(outside) +
                                 " particles lie outside it, the first a " +
                                 (first < r.nWall ? "wall" : "fluid") + " particle at " +
                                 str<D>(x[first]) + " (domain min " +
                                 str<D>(toVec<D>(pre.domain.min)) + ", max " +
                                 str<D>(toVec<D>(pre.domain.max)) + ")");
    } else {
        const std::size_t end = r.nWall > 0 ? r.nWall : n;
        Box b;
        for (int k = 0; k < D; ++k) {
            b.min[k] = std::numeric_limits<Real>::infinity();
            b.max[k] = -std::numeric_limits<Real>::infinity();
        }
        for (std::size_t i = 0; i < end; ++i)
            for (int k = 0; k < D; ++k) {
                b.min[k] = std::min(b.min[k], x[i][k]);
                b.max[k] = std::max(b.max[k], x[i][k]);
            }
        for (int k = 0; k < D; ++k) {
            b.min[k] -= r.supportRadius;
            b.max[k] += r.supportRadius;
        }
        r.domain = b;
    }
    return r;
}

template InitialParticles<2> buildInitialParticles<2>(const PreProcessSettings&,
                                                      const PhysicalProperties&, const Schemes&,
                                                      const BuildOptions&);
template InitialParticles<3> buildInitialParticles<3>(const PreProcessSettings&,
                                                      const PhysicalProperties&, const Schemes&,
                                                      const BuildOptions&);

} // namespace sph::geometry
