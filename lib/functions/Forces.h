#pragma once
// forces: the force and moment the fluid exerts on named wall patches (the wall entries of
// preProcessDict), as OpenFOAM's forces function object writes them, from the wall treatment
// the case uses (sphSchemes `boundary`; docs/postprocessing.md "forces"):
//   dbc:      minus the force the patch's wall particles exert on the fluid through the
//             momentum equation, summed over every fluid-wall pair inside the kernel support
//             (the same pressure and viscosity terms as the solver: physics/ArtificialViscosity.h,
//             LaminarViscosity.h), so a fluid at rest pushes on its tank with its weight;
//   lust:     the reaction of the fluid particles' fictitious-particle accelerations, pressure
//             and viscous parts apart (functions/ForcesLust.h);
//   integral: the INTEGRAL wall pressure over the boundary elements, sum p_s A_s (-n_s); no
//             viscous part (free-slip walls; functions/ForcesIntegral.h).
// Each is computed from the sampled particles alone (plus the case's constant/ wall data), so
// sphFoam and sphPostProcess give the same values for the same stored state.
// Files: forces.dat (OpenFOAM's layout: `# Forces`, `# CofR : (x y z)`,
// `# Time forces(pressure viscous porous) moment(pressure viscous porous)`, rows
// `t ((p) (v) (0 0 0)) ((p) (v) (0 0 0))`, 3 components in 2-D with z = 0) and forces.csv.

#include "functions/FunctionObject.h"
#include "functions/ForcesIntegral.h"
#include "functions/ForcesLust.h"
#include "functions/ForcesPatch.h"
#include "functions/SeriesFile.h"

#include <array>
#include <memory>

namespace sph {

// DBC: force and moment about cofr on the wall particles whose ids lie in the patches' ranges.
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
    std::unique_ptr<LustWallForces<D>> lust_;           // boundary: lust
    std::unique_ptr<IntegralWallForces<D>> integral_;   // boundary: integral
};

} // namespace sph
