#pragma once
// probes: p, U, rho, h, level at fixed points, by kernel interpolation over the fluid
// particles with Shepard normalisation
//   f(x) = sum_j f_j W(x - x_j, h_j) V_j / sum_j W(x - x_j, h_j) V_j,   V_j = m_j / rho_j,
// p_j from the Tait equation of state. Where the Shepard sum is below 0.5 (less than half a
// kernel support of fluid: dry, at the free surface or too close to a wall) the probe has no
// data and writes nan. Files: one per field (OpenFOAM probes layout) plus a .csv twin.

#include "functions/FunctionObject.h"
#include "functions/SeriesFile.h"

#include <array>

namespace sph {

// The interpolated values at one point (all nan where the Shepard sum is below 0.5).
struct ProbeValues {
    double shepard = 0;                 // sum_j W V_j
    double p = 0, rho = 0, h = 0, level = 0;
    Vector3 U{0, 0, 0};
    bool valid() const { return shepard >= kShepardThreshold; }
};

template <int D>
ProbeValues interpolateProbe(SampleInput<D>& in, const Vec<D>& x);

template <int D>
class Probes : public FunctionObject<D> {
public:
    // Throws InputError (naming ctx.dictFile, the function and the location) for a probe
    // outside the domain.
    Probes(const FunctionObjectSpec& spec, const FunctionContext& ctx);

    void open(const std::filesystem::path& dir) override;
    void sample(double time, SampleInput<D>& in) override;
    void close() override;
    std::vector<std::string> files() const override;
    std::string describe() const override;
    std::string lastSummary() const override;

    const std::vector<ProbeValues>& last() const { return last_; }

private:
    std::vector<Vec<D>> points_;
    std::vector<SeriesFile> foam_, csv_;   // per field
    std::vector<ProbeValues> last_;
};

} // namespace sph
