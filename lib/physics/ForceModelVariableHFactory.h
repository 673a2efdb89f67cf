#pragma once
// Builds every policy combination of the variable-h pair loop; included by
// ForceModelVariableH2D.cpp and ForceModelVariableH3D.cpp (DBC walls) and
// ForceModelVariableHLust2D.cpp and ForceModelVariableHLust3D.cpp (LUST walls) so the two
// dimensions and the two wall modes compile apart.

#include "physics/ForceEvaluationVariableH.h"
#include "physics/ForceModelFactory.h"
#include "physics/ForceModelVariableH.h"

namespace sph {

template <int D, template <int> class Kernel, class Viscosity, class Diffusion, class Walls>
class VariableHForceModel final : public ForceModel<D> {
public:
    VariableHForceModel(Kernel<D> k, Viscosity v, Diffusion d, const char* kernelName)
        : kernel_(k), visc_(v), diff_(d), kernelName_(kernelName) {}
    void evaluate(const ForceInput<D>& in, ForceResult<D>& out) const override {
        prepareVariableHScales<D>(in.particles, in.grid, in.prm.h, kernel_.support(), scales_);
        evaluateForcesVariableH<D, Kernel<D>, Viscosity, Diffusion, Walls>(in, kernel_, visc_, diff_, scales_, out);
    }
    Real support() const override { return kernel_.support(); }
    std::string name() const override {
        std::string n = std::string(kernelName_) + " + " + policyName<Viscosity>() + " + " + policyName<Diffusion>();
        if constexpr (Walls::inertWalls) n += std::string(" + ") + Walls::name + " walls";
        return n + " (variable h)";
    }

private:
    Kernel<D> kernel_;
    Viscosity visc_;
    Diffusion diff_;
    const char* kernelName_;
    mutable VariableHScales scales_;   // per-particle scratch, refilled by every evaluate()
};

// The diffusion coefficient is 2 delta: the loop multiplies each pair by h_ij cbar_ij.
template <int D, class Walls, template <int> class Kernel, class Viscosity>
std::unique_ptr<ForceModel<D>> variableHWithDiffusion(const Schemes& s, const PhysicsParameters<D>& prm,
                                                      Viscosity visc, const char* kernelName) {
    const Kernel<D> k(prm.h);
    const Real twoDelta = 2 * prm.delta;
    switch (s.densityDiffusion) {
        case DensityDiffusionType::none:
            return std::make_unique<VariableHForceModel<D, Kernel, Viscosity, NoDensityDiffusion, Walls>>(
                k, visc, NoDensityDiffusion{}, kernelName);
        case DensityDiffusionType::molteni:
            return std::make_unique<VariableHForceModel<D, Kernel, Viscosity, DensityDiffusionMolteni, Walls>>(
                k, visc, DensityDiffusionMolteni{twoDelta}, kernelName);
        case DensityDiffusionType::fourtakas:
            return std::make_unique<VariableHForceModel<D, Kernel, Viscosity, DensityDiffusionFourtakas, Walls>>(
                k, visc, DensityDiffusionFourtakas{twoDelta, prm.rho0, prm.rho0 / prm.B, 1 / prm.gamma},
                kernelName);
    }
    return nullptr;
}

template <int D, class Walls, template <int> class Kernel>
std::unique_ptr<ForceModel<D>> variableHWithViscosity(const Schemes& s, const ViscositySettings& v,
                                                      const PhysicsParameters<D>& prm, const char* kernelName) {
    if (v.type == ViscosityType::laminar)
        return variableHWithDiffusion<D, Walls, Kernel>(s, prm, LaminarViscosity{prm.nu}, kernelName);
    return variableHWithDiffusion<D, Walls, Kernel>(s, prm, ArtificialViscosity{prm.alpha, prm.h}, kernelName);
}

template <int D, class Walls = DbcWalls>
std::unique_ptr<ForceModel<D>> buildVariableHForceModel(const Schemes& s, const ViscositySettings& v,
                                                        const PhysicsParameters<D>& prm) {
    switch (s.kernel) {
        case KernelType::wendlandC2: return variableHWithViscosity<D, Walls, WendlandC2>(s, v, prm, "WendlandC2");
        case KernelType::cubicSpline: return variableHWithViscosity<D, Walls, CubicSpline>(s, v, prm, "CubicSpline");
        case KernelType::quinticSpline: return variableHWithViscosity<D, Walls, QuinticSpline>(s, v, prm, "QuinticSpline");
    }
    return nullptr;
}

} // namespace sph
