#include "functions/Forces.h"

#include "core/InputError.h"
#include "functions/Locations.h"
#include "kernels/CubicSpline.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"
#include "physics/ArtificialViscosity.h"
#include "physics/LaminarViscosity.h"

#include <cmath>

namespace sph {

namespace fs = std::filesystem;

namespace {

template <int D, class Kernel>
WallForces sumForces(SampleInput<D>& in, const std::vector<FunctionContext::WallPatch>& patches, const Vector3& cofr) {
    WallForces out;
    const auto& P = in.P;
    const auto& ctx = in.ctx;
    const double c0 = std::sqrt(ctx.B * ctx.gamma / ctx.rho0);
    auto pressure = [&](double rho) { return in.pressure(rho); };
    auto sound = [&](double rho) { return c0 * std::pow(rho / ctx.rho0, 0.5 * (ctx.gamma - 1)); };
    const auto& fluid = in.fluid();
    // ids -> index: the arrays are in cell order, so look patch members up by id.
    for (std::size_t j = 0; j < P.size(); ++j) {
        // wall particles (wall patches) and body particles (bodies): both DBC boundary particles
        if (P.type[j] == static_cast<std::uint8_t>(ParticleType::fluid)) continue;
        bool member = false;
        for (const auto& w : patches) member = member || inPatch(w, P.id[j], P.x[j]);
        if (!member) continue;
        const Vec<D> xj = P.x[j];
        const double pj = pressure(P.rho[j]), cj = sound(P.rho[j]);
        const Kernel k(P.h[j]);
        const double support2 = k.support() * k.support();
        const double eta2 = 0.01 * P.h[j] * P.h[j];
        std::array<double, 3> arm{0, 0, 0};
        for (int a = 0; a < D; ++a) arm[a] = xj[a] - cofr[a];
        fluid.forEachCandidate(xj, [&](std::uint32_t i) {
            const Vec<D> xij = P.x[i] - xj;   // fluid i minus wall j
            const double r2 = norm2(xij);
            if (r2 >= support2 || r2 <= 0) return;
            const double F = k.F(std::sqrt(r2));
            const Vec<D> vij = P.v[i] - P.v[j];
            const double mi = P.mass[i], mj = P.mass[j];
            // Acceleration of fluid i due to wall j, as in the solver's momentum equation.
            const Vec<D> aPressure = (-(mj * (pressure(P.rho[i]) + pj) / (P.rho[i] * P.rho[j]) * F)) * xij;
            Vec<D> aViscous = Vec<D>::zero();
            const PairContext<D> c{xij, vij, r2, 1 / (r2 + eta2), F, dot(vij, xij),
                                   P.rho[i], P.rho[j], sound(P.rho[i]), cj, mj};
            if (ctx.viscosity.type == ViscosityType::laminar)
                LaminarViscosity{ctx.viscosity.nu}.addAcceleration(c, aViscous);
            else
                ArtificialViscosity{ctx.viscosity.alpha, P.h[j]}.addAcceleration(c, aViscous);
            // Force on the wall = - force on the fluid (the pair force is antisymmetric).
            std::array<double, 3> fp{0, 0, 0}, fv{0, 0, 0};
            for (int a = 0; a < D; ++a) {
                fp[a] = -mi * aPressure[a];
                fv[a] = -mi * aViscous[a];
                out.pressure[a] += fp[a];
                out.viscous[a] += fv[a];
            }
            const auto mp = cross3(arm, fp), mv = cross3(arm, fv);
            for (int a = 0; a < 3; ++a) {
                out.pressureMoment[a] += mp[a];
                out.viscousMoment[a] += mv[a];
            }
        });
    }
    return out;
}

std::string vec3(const std::array<double, 3>& v) {
    return "(" + formatScientific(v[0]) + " " + formatScientific(v[1]) + " " + formatScientific(v[2]) + ")";
}

} // namespace

template <int D>
WallForces wallForces(SampleInput<D>& in, const std::vector<FunctionContext::WallPatch>& patches, const Vector3& cofr) {
    switch (in.ctx.kernel) {
        case KernelType::cubicSpline: return sumForces<D, CubicSpline<D>>(in, patches, cofr);
        case KernelType::quinticSpline: return sumForces<D, QuinticSpline<D>>(in, patches, cofr);
        case KernelType::wendlandC2: break;
    }
    return sumForces<D, WendlandC2<D>>(in, patches, cofr);
}

template <int D>
Forces<D>::Forces(const FunctionObjectSpec& spec, const FunctionContext& ctx) : FunctionObject<D>(spec) {
    // "tank" is a whole wall entry; "tank.left" one face of its box (face names as `open:`).
    static const char* faces2[] = {"left", "right", "bottom", "top"};
    static const char* faces3[] = {"left", "right", "front", "back", "bottom", "top"};
    for (const auto& name : spec.patches) {
        bool found = false;
        const auto dot = name.find('.');
        const std::string wall = name.substr(0, dot);
        int axis = -1;
        bool maxSide = false;
        if (dot != std::string::npos) {
            const std::string face = name.substr(dot + 1);
            for (int f = 0; f < 2 * D; ++f)
                if (face == (D == 2 ? faces2[f] : faces3[f])) {
                    axis = f / 2;
                    maxSide = f % 2 == 1;
                }
            if (axis < 0)
                throw InputError(ctx.dictFile.string(), spec.line, functionKey(ctx, spec, "patches"),
                                 "a face name after '" + wall + ".' (" +
                                     (D == 2 ? "left, right, bottom, top" : "left, right, front, back, bottom, top") +
                                     "), got '" + face + "'");
        }
        for (auto w : ctx.wallPatches)
            if (w.name == wall) {
                w.faceAxis = axis;
                w.faceMax = maxSide;
                patches_.push_back(w);
                found = true;
            }
        // A body (preProcessDict `bodies`): its body particles. Under DBC they are boundary
        // particles like a wall's (physics/ForceEvaluation.h: every non-fluid neighbour of a
        // fluid particle), so the same pair sum gives the force on them. LUST and INTEGRAL
        // build their boundary from the walls alone (the LUST field from wall particles, the
        // INTEGRAL boundary elements from wall surfaces) and the fluid there has no pair with a
        // body particle: the solver exerts no force between fluid and body, so there is no
        // force on the body to report, and a number would mislead.
        for (const auto& b : ctx.bodyPatches) {
            if (b.name != wall || found) continue;
            if (dot != std::string::npos)
                throw InputError(ctx.dictFile.string(), spec.line, functionKey(ctx, spec, "patches"),
                                 "a body name without a face ('" + wall + "'; faces are for box walls), got '" +
                                     name + "'");
            if (ctx.boundary != BoundaryType::dbc)
                throw InputError(ctx.dictFile.string(), spec.line, functionKey(ctx, spec, "patches"),
                                 "a wall of preProcessDict for boundary " + toString(ctx.boundary) + ", got body '" +
                                     name + "': forces on bodies are computed with boundary dbc only (under " +
                                     toString(ctx.boundary) + " the fluid does not interact with body particles)");
            patches_.push_back(b);
            found = true;
        }
        if (!found) {
            std::string known, bodies;
            for (const auto& w : ctx.wallPatches) known += (known.empty() ? "" : ", ") + w.name;
            for (const auto& b : ctx.bodyPatches) bodies += (bodies.empty() ? "" : ", ") + b.name;
            throw InputError(ctx.dictFile.string(), spec.line, functionKey(ctx, spec, "patches"),
                             "a wall or body of preProcessDict, got '" + name + "' (walls: " +
                                 (known.empty() ? std::string("none recorded; re-run sphPreProcess") : known) +
                                 "; bodies: " + (bodies.empty() ? std::string("none") : bodies) + ")");
        }
    }
    // LUST and INTEGRAL read the case's wall data (constant/) here, after the patches are known
    // good and before any file is written.
    if (ctx.boundary == BoundaryType::lust) lust_ = std::make_unique<LustWallForces<D>>(ctx);
    if (ctx.boundary == BoundaryType::integral) integral_ = std::make_unique<IntegralWallForces<D>>(ctx);
}

template <int D>
void Forces<D>::open(const fs::path& dir) {
    fs::create_directories(dir);
    const auto& c = this->spec().CofR;
    dat_.open(dir / "forces.dat");
    dat_.append("# Forces\n# CofR                : (" + formatNumber(c[0], 10) + " " + formatNumber(c[1], 10) + " " +
                formatNumber(c[2], 10) + ")\n# Time                forces(pressure viscous porous) "
                "moment(pressure viscous porous)\n");
    csv_.open(dir / "forces.csv");
    csv_.append("Time [s],Fp_x [N],Fp_y [N],Fp_z [N],Fv_x [N],Fv_y [N],Fv_z [N],"
                "Mp_x [N m],Mp_y [N m],Mp_z [N m],Mv_x [N m],Mv_y [N m],Mv_z [N m]\n");
}

template <int D>
void Forces<D>::sample(double time, SampleInput<D>& in) {
    const Vector3& cofr = this->spec().CofR;
    if (lust_) last_ = lust_->sum(in.P, patches_, cofr);
    else if (integral_) last_ = integral_->sum(in.P, patches_, cofr);
    else last_ = wallForces(in, patches_, cofr);
    const std::string t = formatSampleTime(time);
    const std::string zero = "(0 0 0)";
    dat_.append(alignLeft(t, 21) + "(" + vec3(last_.pressure) + " " + vec3(last_.viscous) + " " + zero + ") (" +
                vec3(last_.pressureMoment) + " " + vec3(last_.viscousMoment) + " " + zero + ")\n");
    std::string row = t;
    for (const auto* v : {&last_.pressure, &last_.viscous, &last_.pressureMoment, &last_.viscousMoment})
        for (double x : *v) row += "," + formatNumber(x, 10);
    csv_.append(row + "\n");
}

template <int D>
void Forces<D>::close() {
    dat_.close();
    csv_.close();
}

template <int D>
std::string Forces<D>::describe() const {
    std::string s = "forces on";
    for (const auto& w : patches_) s += " " + w.name;
    return s;
}

template <int D>
std::string Forces<D>::lastSummary() const {
    return "F = (" + formatNumber(last_.pressure[0] + last_.viscous[0], 6) + " " +
           formatNumber(last_.pressure[1] + last_.viscous[1], 6) + " " +
           formatNumber(last_.pressure[2] + last_.viscous[2], 6) + ") N";
}

template WallForces wallForces<2>(SampleInput<2>&, const std::vector<FunctionContext::WallPatch>&, const Vector3&);
template WallForces wallForces<3>(SampleInput<3>&, const std::vector<FunctionContext::WallPatch>&, const Vector3&);
template class Forces<2>;
template class Forces<3>;

} // namespace sph
