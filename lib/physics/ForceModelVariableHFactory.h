#pragma once
// Builds every policy combination of the variable-h pair loop; included by
// ForceModelVariableH2D.cpp and ForceModelVariableH3D.cpp (DBC walls) and
// ForceModelVariableHLust2D.cpp and ForceModelVariableHLust3D.cpp (LUST walls) and
// ForceModelVariableHIntegral2D.cpp and ForceModelVariableHIntegral3D.cpp (INTEGRAL walls) so
// the two dimensions and the three wall modes compile apart.

#include "physics/ForceEvaluationVariableH.h"
#include "physics/ForceModelFactory.h"
#include "physics/ForceModelVariableH.h"

namespace sph {

// `integral`: with IntegralWalls the boundary pass (boundary/IntegralBoundary.h), run before each
// pair loop as the uniform INTEGRAL model does (physics/ForceModelIntegralImpl.h); null for DBC
// and LUST.
template <int D, template <int> class Kernel, class Viscosity, class Diffusion, class Walls>
class VariableHForceModel final : public ForceModel<D> {
public:
    VariableHForceModel(Kernel<D> k, Viscosity v, Diffusion d, const char* kernelName,
                        IntegralBoundary<D>* integral = nullptr)
        : kernel_(k), visc_(v), diff_(d), kernelName_(kernelName), integral_(integral) {
        if constexpr (std::is_same_v<Walls, IntegralWalls>) integral_->setKernel(integralKernel(kernel_));
    }
    void evaluate(const ForceInput<D>& in, ForceResult<D>& out) const override {
        if constexpr (std::is_same_v<Walls, IntegralWalls>) {
            IntegralInput<D> w = integral_->update(in.particles, in.p, in.grid, in.prm);
            w.gradGamma = integral_->gradGamma().data();   // the wall-lattice form (eqs. I-9w, I-10w)
            prepareVariableHScales<D>(in.particles, in.grid, in.prm.h, kernel_.support(), scales_);
            evaluateForcesVariableH<D, Kernel<D>, Viscosity, Diffusion, Walls>(in, kernel_, visc_, diff_, scales_, out, &w);
        } else {
            prepareVariableHScales<D>(in.particles, in.grid, in.prm.h, kernel_.support(), scales_);
            evaluateForcesVariableH<D, Kernel<D>, Viscosity, Diffusion, Walls>(in, kernel_, visc_, diff_, scales_, out);
        }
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
    IntegralBoundary<D>* integral_;    // owned by FluidSolver (INTEGRAL walls only)
    mutable VariableHScales scales_;   // per-particle scratch, refilled by every evaluate()
};

// The diffusion coefficient is 2 delta: the loop multiplies each pair by h_ij cbar_ij.
template <int D, class Walls, template <int> class Kernel, class Viscosity>
std::unique_ptr<ForceModel<D>> variableHWithDiffusion(const Schemes& s, const PhysicsParameters<D>& prm,
                                                      Viscosity visc, const char* kernelName,
                                                      IntegralBoundary<D>* integral) {
    const Kernel<D> k(prm.h);
    const Real twoDelta = 2 * prm.delta;
    switch (s.densityDiffusion) {
        case DensityDiffusionType::none:
            return std::make_unique<VariableHForceModel<D, Kernel, Viscosity, NoDensityDiffusion, Walls>>(
                k, visc, NoDensityDiffusion{}, kernelName, integral);
        case DensityDiffusionType::molteni:
            return std::make_unique<VariableHForceModel<D, Kernel, Viscosity, DensityDiffusionMolteni, Walls>>(
                k, visc, DensityDiffusionMolteni{twoDelta}, kernelName, integral);
        case DensityDiffusionType::fourtakas:
            return std::make_unique<VariableHForceModel<D, Kernel, Viscosity, DensityDiffusionFourtakas, Walls>>(
                k, visc, DensityDiffusionFourtakas{twoDelta, prm.rho0, prm.rho0 / prm.B, 1 / prm.gamma},
                kernelName, integral);
    }
    return nullptr;
}

template <int D, class Walls, template <int> class Kernel>
std::unique_ptr<ForceModel<D>> variableHWithViscosity(const Schemes& s, const ViscositySettings& v,
                                                      const PhysicsParameters<D>& prm, const char* kernelName,
                                                      IntegralBoundary<D>* integral) {
    if (v.type == ViscosityType::laminar)
        return variableHWithDiffusion<D, Walls, Kernel>(s, prm, LaminarViscosity{prm.nu}, kernelName, integral);
    return variableHWithDiffusion<D, Walls, Kernel>(s, prm, ArtificialViscosity{prm.alpha, prm.h}, kernelName, integral);
}

template <int D, class Walls = DbcWalls>
std::unique_ptr<ForceModel<D>> buildVariableHForceModel(const Schemes& s, const ViscositySettings& v,
                                                        const PhysicsParameters<D>& prm,
                                                        IntegralBoundary<D>* integral = nullptr) {
    switch (s.kernel) {
        case KernelType::wendlandC2: return variableHWithViscosity<D, Walls, WendlandC2>(s, v, prm, "WendlandC2", integral);
        case KernelType::cubicSpline: return variableHWithViscosity<D, Walls, CubicSpline>(s, v, prm, "CubicSpline", integral);
        case KernelType::quinticSpline: return variableHWithViscosity<D, Walls, QuinticSpline>(s, v, prm, "QuinticSpline", integral);
    }
    return nullptr;
}

} // namespace sph
