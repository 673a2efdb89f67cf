#pragma once
// forces: the force and moment the fluid exerts on named wall patches (the wall entries of
// preProcessDict), as OpenFOAM's forces function object writes them. With DBC walls the
// force on the patch is minus the force its wall particles exert on the fluid through the
// momentum equation, summed over every fluid-wall pair inside the kernel support (the same
// pressure and viscosity terms as the solver: physics/ArtificialViscosity.h,
// LaminarViscosity.h), so a fluid at rest pushes on its tank with its weight. With LUST walls
// it sums the solver's per-wall-particle forces (FunctionContext::lustWallParticleForces:
// sphFoam only; refused offline); INTEGRAL is refused (not implemented).
// Files: forces.dat (OpenFOAM's layout: `# Forces`, `# CofR : (x y z)`,
// `# Time forces(pressure viscous porous) moment(pressure viscous porous)`, rows
// `t ((p) (v) (0 0 0)) ((p) (v) (0 0 0))`, 3 components in 2-D with z = 0) and forces.csv.

#include "functions/FunctionObject.h"
#include "functions/SeriesFile.h"

#include <array>

namespace sph {

struct WallForces {
    std::array<double, 3> pressure{0, 0, 0}, viscous{0, 0, 0};
    std::array<double, 3> pressureMoment{0, 0, 0}, viscousMoment{0, 0, 0};
};

// Force and moment about cofr on the wall particles whose ids lie in the patches' ranges.
template <int D>
WallForces wallForces(SampleInput<D>& in, const std::vector<FunctionContext::WallPatch>& patches,
                      const Vector3& cofr);

template <int D>
class Forces : public FunctionObject<D> {
public:
    Forces(const FunctionObjectSpec& spec, const FunctionContext& ctx);

    void open(const std::filesystem::path& dir) override;
    void sample(double time, SampleInput<D>& in) override;
    void close() override;
    std::vector<std::string> files() const override { return {"forces.dat", "forces.csv"}; }
    std::string describe() const override;
    std::string lastSummary() const override;

    const WallForces& last() const { return last_; }

private:
    std::vector<FunctionContext::WallPatch> patches_;
    SeriesFile dat_, csv_;
    WallForces last_;
};

} // namespace sph
