#pragma once
// Definitions behind physics/ForceModelIntegral.h; included by ForceModelIntegral2D.cpp and
// ForceModelIntegral3D.cpp only (the two dimensions compile in parallel).

#include "physics/ForceEvaluationIntegral.h"
#include "physics/ForceModelFactory.h"
#include "physics/ForceModelIntegral.h"

#include <stdexcept>
#include <string>

namespace sph {

template <int D, template <int> class Kernel, class Viscosity, class Diffusion, class Pressure>
class IntegralForceModel final : public ForceModel<D> {
public:
    IntegralForceModel(Kernel<D> k, Viscosity v, Diffusion d, const char* kernelName, IntegralBoundary<D>* b)
        : kernel_(k), visc_(v), diff_(d), kernelName_(kernelName), boundary_(b) {
        boundary_->setKernel(integralKernel(kernel_));
        boundary_->setWallLists(Pressure::wallLattice);   // the wall-lattice sum's wall lists, only for that policy
    }
    void evaluate(const ForceInput<D>& in, ForceResult<D>& out) const override {
        const IntegralInput<D>& w = boundary_->update(in.particles, in.p, in.grid, in.prm);
        if constexpr (Pressure::wallLattice) {
            evaluateForcesIntegral<D, Pressure, Kernel<D>, Viscosity, Diffusion>(
                in, w, kernel_, visc_, diff_, out, boundary_->gradGamma().data());
        } else {
            evaluateForcesIntegral<D, Pressure, Kernel<D>, Viscosity, Diffusion>(in, w, kernel_, visc_, diff_, out);
        }
    }
    Real support() const override { return kernel_.support(); }
    std::string name() const override {
        return std::string(kernelName_) + " + " + policyName<Viscosity>() + " + " + policyName<Diffusion>() +
               " + INTEGRAL walls, " + Pressure::name();
    }

private:
    Kernel<D> kernel_;
    Viscosity visc_;
    Diffusion diff_;
    const char* kernelName_;
    IntegralBoundary<D>* boundary_;   // owned by FluidSolver; the boundary pass mutates it
};

namespace integral_detail {

template <int D, template <int> class Kernel, class Viscosity, class Pressure>
std::unique_ptr<ForceModel<D>> withDiffusion(const Schemes& s, const PhysicsParameters<D>& prm, Viscosity visc,
                                             const char* kernelName, IntegralBoundary<D>* b) {
    const Kernel<D> k(prm.h);
    const Real twoDeltaHC0 = 2 * prm.delta * prm.h * prm.c0;
    switch (s.densityDiffusion) {
        case DensityDiffusionType::none:
            return std::make_unique<IntegralForceModel<D, Kernel, Viscosity, NoDensityDiffusion, Pressure>>(
                k, visc, NoDensityDiffusion{}, kernelName, b);
        case DensityDiffusionType::molteni:
            return std::make_unique<IntegralForceModel<D, Kernel, Viscosity, DensityDiffusionMolteni, Pressure>>(
                k, visc, DensityDiffusionMolteni{twoDeltaHC0}, kernelName, b);
        case DensityDiffusionType::fourtakas:
            return std::make_unique<IntegralForceModel<D, Kernel, Viscosity, DensityDiffusionFourtakas, Pressure>>(
                k, visc, DensityDiffusionFourtakas{twoDeltaHC0, prm.rho0, prm.rho0 / prm.B, 1 / prm.gamma},
                kernelName, b);
    }
    return nullptr;
}

template <int D, template <int> class Kernel, class Pressure>
std::unique_ptr<ForceModel<D>> withViscosity(const Schemes& s, const ViscositySettings& v,
                                             const PhysicsParameters<D>& prm, const char* kernelName,
                                             IntegralBoundary<D>* b) {
    if (v.type == ViscosityType::laminar)
        return withDiffusion<D, Kernel, LaminarViscosity, Pressure>(s, prm, LaminarViscosity{prm.nu}, kernelName, b);
    return withDiffusion<D, Kernel, ArtificialViscosity, Pressure>(s, prm, ArtificialViscosity{prm.alpha, prm.h}, kernelName, b);
}

template <int D, template <int> class Kernel>
std::unique_ptr<ForceModel<D>> withPressure(const Schemes& s, const ViscositySettings& v,
                                            const PhysicsParameters<D>& prm, const char* kernelName,
                                            IntegralBoundary<D>* b, IntegralPressureForm form) {
    if (form == IntegralPressureForm::wallLattice)
        return withViscosity<D, Kernel, IntegralWallLatticePressure>(s, v, prm, kernelName, b);
    return withViscosity<D, Kernel, IntegralSymmetricPressure>(s, v, prm, kernelName, b);
}

template <int D>
class Placeholder final : public ForceModel<D> {
public:
    Placeholder(Real support, std::string name) : support_(support), name_(std::move(name)) {}
    void evaluate(const ForceInput<D>&, ForceResult<D>&) const override {
        throw std::logic_error("boundary integral: FluidSolver::setIntegralWalls was not called");
    }
    Real support() const override { return support_; }
    std::string name() const override { return name_; }

private:
    Real support_;
    std::string name_;
};

} // namespace integral_detail

template <int D>
std::unique_ptr<ForceModel<D>> buildIntegralForceModel(const Schemes& s, const ViscositySettings& v,
                                                       const PhysicsParameters<D>& prm, IntegralBoundary<D>* b,
                                                       IntegralPressureForm form) {
    using namespace integral_detail;
    if (!b) throw std::logic_error("makeIntegralForceModel: no boundary");
    switch (s.kernel) {
        case KernelType::wendlandC2: return withPressure<D, WendlandC2>(s, v, prm, "WendlandC2", b, form);
        case KernelType::cubicSpline: return withPressure<D, CubicSpline>(s, v, prm, "CubicSpline", b, form);
        case KernelType::quinticSpline: return withPressure<D, QuinticSpline>(s, v, prm, "QuinticSpline", b, form);
    }
    return nullptr;
}

template <int D>
std::unique_ptr<ForceModel<D>> buildIntegralPlaceholder(const Schemes& s, const ViscositySettings& v,
                                                        const PhysicsParameters<D>& prm) {
    Real support = 0;
    switch (s.kernel) {
        case KernelType::wendlandC2: support = WendlandC2<D>(prm.h).support(); break;
        case KernelType::cubicSpline: support = CubicSpline<D>(prm.h).support(); break;
        case KernelType::quinticSpline: support = QuinticSpline<D>(prm.h).support(); break;
    }
    (void)v;
    return std::make_unique<integral_detail::Placeholder<D>>(support, "INTEGRAL walls (boundary elements not bound)");
}

} // namespace sph
