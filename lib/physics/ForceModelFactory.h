#pragma once
// Builds every combination of the policy types; included by ForceModel2D.cpp and
// ForceModel3D.cpp so that the two dimensions compile in parallel.

#include "kernels/CubicSpline.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"
#include "physics/ArtificialViscosity.h"
#include "physics/DensityDiffusion.h"
#include "physics/ForceModel.h"
#include "physics/ForceModelIntegral.h"
#include "physics/LaminarViscosity.h"

#include <stdexcept>

namespace sph {

template <class T> constexpr const char* policyName();
template <> constexpr const char* policyName<ArtificialViscosity>() { return "ArtificialViscosity"; }
template <> constexpr const char* policyName<LaminarViscosity>() { return "LaminarViscosity"; }
template <> constexpr const char* policyName<NoDensityDiffusion>() { return "NoDensityDiffusion"; }
template <> constexpr const char* policyName<DensityDiffusionMolteni>() { return "DensityDiffusionMolteni"; }
template <> constexpr const char* policyName<DensityDiffusionFourtakas>() { return "DensityDiffusionFourtakas"; }

template <int D, template <int> class Kernel, class Viscosity, class Diffusion, class Walls>
class ComposedForceModel final : public ForceModel<D> {
public:
    ComposedForceModel(Kernel<D> k, Viscosity v, Diffusion d, const char* kernelName)
        : kernel_(k), visc_(v), diff_(d), kernelName_(kernelName) {}
    void evaluate(const ForceInput<D>& in, ForceResult<D>& out) const override {
        evaluateForces<D, Kernel<D>, Viscosity, Diffusion, Walls>(in, kernel_, visc_, diff_, out);
    }
    Real support() const override { return kernel_.support(); }
    std::string name() const override {
        std::string n = std::string(kernelName_) + " + " + policyName<Viscosity>() + " + " + policyName<Diffusion>();
        if constexpr (Walls::inertWalls) n += std::string(" + ") + Walls::name + " walls";
        return n;
    }

private:
    Kernel<D> kernel_;
    Viscosity visc_;
    Diffusion diff_;
    const char* kernelName_;
};

template <int D, class Walls, template <int> class Kernel, class Viscosity>
std::unique_ptr<ForceModel<D>> withDiffusion(const Schemes& s, const PhysicsParameters<D>& prm, Viscosity visc,
                                             const char* kernelName) {
    const Kernel<D> k(prm.h);
    const Real twoDeltaHC0 = 2 * prm.delta * prm.h * prm.c0;
    switch (s.densityDiffusion) {
        case DensityDiffusionType::none:
            return std::make_unique<ComposedForceModel<D, Kernel, Viscosity, NoDensityDiffusion, Walls>>(
                k, visc, NoDensityDiffusion{}, kernelName);
        case DensityDiffusionType::molteni:
            return std::make_unique<ComposedForceModel<D, Kernel, Viscosity, DensityDiffusionMolteni, Walls>>(
                k, visc, DensityDiffusionMolteni{twoDeltaHC0}, kernelName);
        case DensityDiffusionType::fourtakas:
            return std::make_unique<ComposedForceModel<D, Kernel, Viscosity, DensityDiffusionFourtakas, Walls>>(
                k, visc, DensityDiffusionFourtakas{twoDeltaHC0, prm.rho0, prm.rho0 / prm.B, 1 / prm.gamma},
                kernelName);
    }
    return nullptr;
}

template <int D, class Walls, template <int> class Kernel>
std::unique_ptr<ForceModel<D>> withViscosity(const Schemes& s, const ViscositySettings& v,
                                             const PhysicsParameters<D>& prm, const char* kernelName) {
    if (v.type == ViscosityType::laminar)
        return withDiffusion<D, Walls, Kernel>(s, prm, LaminarViscosity{prm.nu}, kernelName);
    return withDiffusion<D, Walls, Kernel>(s, prm, ArtificialViscosity{prm.alpha, prm.h}, kernelName);
}

template <int D, class Walls = DbcWalls>
std::unique_ptr<ForceModel<D>> buildForceModel(const Schemes& s, const ViscositySettings& v,
                                               const PhysicsParameters<D>& prm) {
    switch (s.kernel) {
        case KernelType::wendlandC2: return withViscosity<D, Walls, WendlandC2>(s, v, prm, "WendlandC2");
        case KernelType::cubicSpline: return withViscosity<D, Walls, CubicSpline>(s, v, prm, "CubicSpline");
        case KernelType::quinticSpline: return withViscosity<D, Walls, QuinticSpline>(s, v, prm, "QuinticSpline");
    }
    return nullptr;
}

// The LUST wall mode's instantiations (ForceModelLust2D.cpp, ForceModelLust3D.cpp: compiled
// apart so the doubled set of loops builds in parallel).
template <int D>
std::unique_ptr<ForceModel<D>> makeLustForceModel(const Schemes& s, const ViscositySettings& v,
                                                  const PhysicsParameters<D>& prm);

// Dispatch on the wall mode (sphSchemes boundary).
template <int D>
std::unique_ptr<ForceModel<D>> buildForWalls(const Schemes& s, const ViscositySettings& v,
                                             const PhysicsParameters<D>& prm) {
    switch (s.boundary) {
        case BoundaryType::dbc: return buildForceModel<D, DbcWalls>(s, v, prm);
        case BoundaryType::lust: return makeLustForceModel<D>(s, v, prm);
        // INTEGRAL: FluidSolver::setIntegralWalls swaps in the model bound to the boundary
        // elements (physics/ForceModelIntegral.h); until then only the kernel support is known.
        case BoundaryType::integral: return makeIntegralPlaceholderModel<D>(s, v, prm);
    }
    return nullptr;
}

} // namespace sph
