#include "geometry/InitialParticles.h"

#include "geometry/Lattice.h"
#include "geometry/Region.h"
#include "geometry/ShapeGeometry.h"
#include "geometry/SolidWall.h"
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
        if (w.kind == "box") {
            checkBox<D>(w.box, pf, w.line, key + ".box");
            walls.push_back(std::make_unique<BoxWall<D>>(toVec<D>(w.box.min), toVec<D>(w.box.max),
                                                         w.openFaces, tol));
            continue;
        }
        if (w.kind == "solidBox") checkBox<D>(w.box, pf, w.line, key + ".solidBox");
        ShapeGeometry<D> g = buildShape<D>(w, dp, options.caseDir, {pf, w.line, key + "." + w.kind}, true);
        r.notes.insert(r.notes.end(), g.notes.begin(), g.notes.end());
        if constexpr (D == 2) {
            if (g.openLine) {
                walls.push_back(std::make_unique<OpenLineWall>(g.solid, dp, r.nLayers, tol));
                continue;
            }
        }
        walls.push_back(std::make_unique<SolidWall<D>>(g.solid, dp, tol));
    }
    // The lattice is anchored to the first wall (to the domain in a case without walls).
    Lattice<D> lattice{walls.empty() ? toVec<D>(pre.domain.min) : walls.front()->anchor(), dp};
    r.latticeOrigin = lattice.origin;

    for (const WallSpec& w : pre.walls) {
        if (w.kind != "box") continue;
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
        if (!aligned) {
            auto& box = static_cast<BoxWall<D>&>(*walls[std::size_t(&w - pre.walls.data())]);
            box.snapToLattice(lattice);
            std::string moved;
            for (int k = 0; k < D; ++k)
                for (int side = 0; side < 2; ++side) {
                    const Real given = side ? w.box.max[k] : w.box.min[k];
                    const Real now = side ? box.innerMax()[k] : box.innerMin()[k];
                    if (std::abs(now - given) > tol)
                        moved += std::string(moved.empty() ? "" : ", ") + (side ? "max " : "min ") +
                                 axisName(k) + " " + num(given) + " -> " + num(now);
                }
            r.warnings.push_back("wall '" + w.name +
                                 "': its faces are not on the lattice (box sizes and offsets "
                                 "from the first wall are not multiples of dp = " + num(dp) +
                                 "); the faces move to the lattice planes the particles represent (" +
                                 moved + ") for every wall method");
        }
    }
    r.wallBoxes.assign(pre.walls.size(), Box{});
    for (std::size_t w = 0; w < pre.walls.size(); ++w) {
        if (pre.walls[w].kind != "box") continue;
        const auto& box = static_cast<const BoxWall<D>&>(*walls[w]);
        for (int k = 0; k < D; ++k) {
            r.wallBoxes[w].min[k] = box.innerMin()[k];
            r.wallBoxes[w].max[k] = box.innerMax()[k];
        }
    }

    std::vector<Index<D>> idx;                   // lattice index of every particle
    std::unordered_map<std::uint64_t, bool> filled;  // key -> is a wall particle
    for (std::size_t w = 0; w < walls.size(); ++w) {
        std::vector<Index<D>> local;
        walls[w]->generate(lattice, r.nLayers, local);
        EntryCount e{pre.walls[w].name, true, false, pre.walls[w].kind, 0, 0, 0};
        for (const Index<D>& i : local) {
            if (!keyFits<D>(i))
                throw InputError(pf, 0, "dp", "a larger dp: the lattice would need more than 2^20 points along an axis");
            if (filled.emplace(latticeKey<D>(i), true).second) {
                idx.push_back(i);
                ++e.count;
            }
        }
        r.entries.push_back(e);
    }
    r.nWall = idx.size();

    // ---------------------------------------------------------------- bodies
    // Filled before the fluid (so fluid never enters a body), stored after it.
    std::vector<std::shared_ptr<const Solid<D>>> bodySolids;
    std::vector<Index<D>> bodyIdx;
    std::vector<std::size_t> bodyOf;   // entry index into pre.bodies of each body particle
    std::vector<EntryCount> bodyEntries;
    for (std::size_t b = 0; b < pre.bodies.size(); ++b) {
        const BodySpec& bs = pre.bodies[b];
        const std::string key = "bodies." + bs.name;
        if (bs.kind == "box") checkBox<D>(bs.box, pf, bs.line, key + ".box");
        ShapeGeometry<D> g = buildShape<D>(bs, dp, options.caseDir, {pf, bs.line, key + "." + bs.kind}, true);
        r.notes.insert(r.notes.end(), g.notes.begin(), g.notes.end());
        EntryCount e{bs.name, false, true, bs.kind, 0, 0, 0};
        std::vector<Index<D>> local;
        latticePointsIn<D>(lattice, g.solid->bounds(), 0, [&](const Vec<D>& x) { return g.solid->inside(x); }, local);
        for (const Index<D>& i : local) {
            if (!keyFits<D>(i))
                throw InputError(pf, bs.line, key, "a body inside the lattice's range (2^20 points per axis)");
            auto [it, inserted] = filled.emplace(latticeKey<D>(i), true);
            if (!inserted) {
                ++e.clipped;
                continue;
            }
            bodyIdx.push_back(i);
            bodyOf.push_back(b);
            ++e.count;
        }
        if (e.count == 0)
            r.warnings.push_back("body '" + bs.name + "' produced no particles (smaller than dp, or inside a wall)");
        if (bs.motion == BodyMotion::moving)
            r.warnings.push_back("body '" + bs.name + "' is of type moving, but prescribed motions are not "
                                 "implemented in this version: it is built like a fixed body");
        bodySolids.push_back(g.solid);
        bodyEntries.push_back(e);
    }

    // ---------------------------------------------------------------- fluid
    std::vector<const Region<D>*> sides;
    for (const auto& w : walls) sides.push_back(&w->fluidSide());
    const BoxRegion<D> domainRegion(toVec<D>(pre.domain.min), toVec<D>(pre.domain.max), tol);
    if (walls.empty()) sides.push_back(&domainRegion);   // fluid fills the domain
    std::vector<std::unique_ptr<Region<D>>> bodyClear;
    for (const auto& b : bodySolids) {
        bodyClear.push_back(std::make_unique<ClearOfRegion<D>>(*b, dp / 2 - tol));
        sides.push_back(bodyClear.back().get());
    }
    const IntersectionRegion<D> container(sides);
    // Without a box tank (only solid walls, e.g. a shell tank from an STL) the walls' sides
    // do not bound the fluid: it is then limited to the walls' particles' bounding box.
    Bounds<D> containerBounds = container.bounds();
    if (!containerBounds.bounded() && r.nWall > 0) {
        Bounds<D> wb;
        for (int k = 0; k < D; ++k) wb.min[k] = wb.max[k] = lattice.point(idx[0])[k];
        for (std::size_t i = 0; i < r.nWall; ++i) {
            const Vec<D> x = lattice.point(idx[i]);
            for (int k = 0; k < D; ++k) wb.min[k] = std::min(wb.min[k], x[k]), wb.max[k] = std::max(wb.max[k], x[k]);
        }
        containerBounds = containerBounds.intersect(wb);
    }

    for (const FluidSpec& f : pre.fluids) {
        const std::string key = "fluid." + f.name;
        std::unique_ptr<Region<D>> region;
        std::shared_ptr<const Solid<D>> fluidSolid;   // kept alive for the region
        if (f.kind == "box") {
            checkBox<D>(f.box, pf, f.line, key + ".box");
            region = std::make_unique<BoxRegion<D>>(toVec<D>(f.box.min), toVec<D>(f.box.max), tol);
        } else if (f.kind == "fillBelow") {
            if (!std::isfinite(f.level)) throw InputError(pf, f.line, key + ".fillBelow", "a number");
            region = std::make_unique<BelowLevelRegion<D>>(D - 1, f.level, tol);
        } else {
            ShapeGeometry<D> g = buildShape<D>(f, dp, options.caseDir, {pf, f.line, key + "." + f.kind}, true);
            r.notes.insert(r.notes.end(), g.notes.begin(), g.notes.end());
            if (g.openLine) throw InputError(pf, f.line, key, "a closed fluid region (a polyline is a wall line)");
            fluidSolid = g.solid;
            region = std::make_unique<InsideRegion<D>>(*fluidSolid);
        }
        EntryCount e{f.name, false, false, f.kind, 0, 0, 0};
        // Loop over the region's lattice points that can lie in the container; a fluid box
        // reaching beyond it is reported as clipped.
        const Bounds<D> rb = region->bounds();
        const Bounds<D> loopBounds = rb.intersect(containerBounds);
        // Reaching up to dp/2 past a face takes in no lattice point beyond it (a face lies
        // half-way between lattice points; an off-lattice tank face was moved by up to dp/2).
        bool beyond = false;
        const Real reach = Real(0.5) * dp + tol;
        for (int k = 0; k < D; ++k)
            beyond = beyond || rb.min[k] < containerBounds.min[k] - reach ||
                     rb.max[k] > containerBounds.max[k] + reach;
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
        else if ((e.clipped > 0 && f.kind != "fillBelow") || (f.kind == "box" && beyond))
            r.warnings.push_back("fluid '" + f.name +
                                 "': part of its box lies in a wall or outside the walls' inner "
                                 "region and was not filled");
        r.entries.push_back(e);
    }
    r.nFluid = idx.size() - r.nWall;
    if (r.nFluid == 0)
        throw InputError(pf, 0, "fluid",
                         "fluid entries that produce particles: every fluid region lies outside "
                         "the walls' inner region (or entirely inside a wall or body)");
    // Gaps narrower than the kernel support: along an axis, wall (or body) points on both
    // sides of a fluid particle with fewer than supportRadius / dp fluid points between them.
    // Such a gap cannot hold a full kernel support of fluid (docs/preprocessing.md).
    {
        const int m = int(std::ceil(r.supportRadius / dp - 1e-9));
        std::size_t narrow = 0, example = 0;
        auto solidAt = [&](Index<D> i) {
            if (!keyFits<D>(i)) return false;
            auto it = filled.find(latticeKey<D>(i));
            return it != filled.end() && it->second;
        };
        for (std::size_t f = r.nWall; f < idx.size(); ++f) {
            bool found = false;
            for (int k = 0; k < D && !found; ++k) {
                int lo = 0, hi = 0;
                for (int j = 1; j <= m && !lo; ++j) {
                    Index<D> q = idx[f];
                    q[k] -= j;
                    if (solidAt(q)) lo = j;
                }
                if (!lo) continue;
                for (int j = 1; j <= m && !hi; ++j) {
                    Index<D> q = idx[f];
                    q[k] += j;
                    if (solidAt(q)) hi = j;
                }
                found = hi && Real(lo + hi - 1) * dp < r.supportRadius - tol;
            }
            if (found && narrow++ == 0) example = f;
        }
        if (narrow > 0)
            r.warnings.push_back(std::to_string(narrow) + " fluid particles lie in gaps narrower than the kernel "
                                 "support (" + num(r.supportRadius) + ") between walls or bodies, the first at " +
                                 str<D>(lattice.point(idx[example])) + ": refine dp or widen the gap");
    }
    r.entries.insert(r.entries.end(), bodyEntries.begin(), bodyEntries.end());
    idx.insert(idx.end(), bodyIdx.begin(), bodyIdx.end());
    r.nBody = bodyIdx.size();
    const std::size_t fluidEnd = r.nWall + r.nFluid;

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
    for (std::size_t i = r.nWall; i < fluidEnd; ++i) {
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
    for (std::size_t i = r.nWall; i < fluidEnd; ++i) depth[i] = surface.at(columnKey(idx[i])) - height[i];
    Index<D> offLo, offHi;
    for (int k = 0; k < D; ++k) {
        offLo[k] = k == vert ? 0 : -r.nLayers;
        offHi[k] = k == vert ? 0 : r.nLayers;
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (i == r.nWall) i = fluidEnd;   // walls and bodies
        if (i >= n) break;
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
        const bool body = i >= fluidEnd;
        const Real mass = body ? pre.bodies[bodyOf[i - fluidEnd]].density * latticeVolume : rho * latticeVolume;
        r.particles.push_back(x[i], Vec<D>::zero(), rho, mass, r.h,
                              i < r.nWall ? ParticleType::wall : (body ? ParticleType::body : ParticleType::fluid),
                              std::int64_t(i), 0);
        r.p.push_back(taitPressure(rho, r.rho0, r.B, r.gamma));
    }

    // ---------------------------------------------------------------- wall normals
    // The nearest surface among the walls whose solid holds the particle (a tank's floor
    // particle under an obstacle belongs to the tank's solid only).
    r.boundary.id.resize(r.nWall);
    r.boundary.normal.assign(r.nWall, Vec<D>::zero());
    r.boundary.distance.assign(r.nWall, 0);
    std::size_t orphans = 0;
    for (std::size_t i = 0; i < r.nWall; ++i) {
        r.boundary.id[i] = std::int64_t(i);
        Real best = std::numeric_limits<Real>::infinity();
        for (const auto& w : walls) {
            Vec<D> nrm;
            Real d = 0;
            if (w->nearestSurface(x[i], nrm, d) && d < best) {
                best = d;
                r.boundary.normal[i] = nrm;
                r.boundary.distance[i] = d;
            }
        }
        if (!std::isfinite(best)) ++orphans;
    }
    if (orphans > 0)
        r.warnings.push_back(std::to_string(orphans) +
                             " wall particles lie in no wall's solid: their normal is 0");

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
