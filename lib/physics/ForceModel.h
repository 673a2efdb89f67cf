#pragma once
// The force evaluation of one case: kernel x viscosity x density diffusion, composed once at
// start-up from the dictionaries. The virtual call is once per evaluation, never per pair.

#include "core/Settings.h"
#include "physics/ForceEvaluation.h"

#include <memory>
#include <string>

namespace sph {

template <int D>
class ForceModel {
public:
    virtual ~ForceModel() = default;
    virtual void evaluate(const ForceInput<D>& in, ForceResult<D>& out) const = 0;
    virtual Real support() const = 0;          // kernel support radius for the uniform h
    virtual std::string name() const = 0;      // e.g. "WendlandC2 + ArtificialViscosity + DensityDiffusionMolteni"
};

template <int D>
std::unique_ptr<ForceModel<D>> makeForceModel(const Schemes& schemes, const ViscositySettings& viscosity,
                                              const PhysicsParameters<D>& prm);

} // namespace sph
