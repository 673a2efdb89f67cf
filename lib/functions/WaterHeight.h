#pragma once
// waterHeight: free-surface elevation along the vertical line through each location
// (vertical = against gravity; the location's vertical coordinate is ignored for finding the
// surface). Along the line the Shepard sum S(s) = sum_j W V_j of the fluid (plus the wall
// particles below the floor, so that a thin film on the floor is still seen) is evaluated in
// steps of dp/4 from the top of the fluid down to the floor; the surface is the highest
// height where S falls through 0.5 (linear interpolation between the two steps), as
// DualSPHysics' MeasureTool does with its mass threshold. A dry line gives the floor (hB = 0).
// The floor under a location is the top face of the lowest contiguous stack of wall particles
// on the line (their top + dp/2); without wall particles there, the bottom of the domain.
// Files (OpenFOAM-dev interfaceHeight layout): height.dat (hB: height above the floor, hL:
// height above the location), position.dat (the surface point), and .csv twins.

#include "functions/FunctionObject.h"
#include "functions/SeriesFile.h"

namespace sph {

struct SurfaceAtLine {
    double floor = 0;        // height coordinate of the floor under the location
    double surface = 0;      // height coordinate of the free surface (= floor when dry)
    Vector3 position{0, 0, 0};
    double hB = 0;           // surface - floor (>= 0)
    double hL = 0;           // surface - the location's own height
};

// The surface along the vertical line through `location`; up = the unit vector against gravity.
template <int D>
SurfaceAtLine findSurface(SampleInput<D>& in, const Vector3& location, const Vector3& up);

template <int D>
class WaterHeight : public FunctionObject<D> {
public:
    WaterHeight(const FunctionObjectSpec& spec, const FunctionContext& ctx);

    void open(const std::filesystem::path& dir) override;
    void sample(double time, SampleInput<D>& in) override;
    void close() override;
    std::vector<std::string> files() const override {
        return {"height.dat", "position.dat", "height.csv", "position.csv"};
    }
    std::string describe() const override;
    std::string lastSummary() const override;

    const std::vector<SurfaceAtLine>& last() const { return last_; }

private:
    Vector3 up_;
    SeriesFile height_, position_, heightCsv_, positionCsv_;
    std::vector<SurfaceAtLine> last_;
};

} // namespace sph
