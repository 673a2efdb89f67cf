#pragma once
// surgeFront (sphSuite's own type, for dam breaks): the position of the leading edge of the
// fluid along +x on the floor: the largest x of the fluid particles within 2 dp of the floor,
// plus dp/2 (the particle's half spacing). The floor is the lowest fluid level (lowest fluid
// particle minus dp/2), which for a dam break on a flat floor is the floor itself. With no
// fluid the value is nan. Files: front.dat (`# Time x`, OpenFOAM log-file layout), front.csv.

#include "functions/FunctionObject.h"
#include "functions/SeriesFile.h"

namespace sph {

// The front position (nan without fluid); up = the unit vector against gravity.
template <int D>
double surgeFrontPosition(const ParticleSet<D>& P, double hOverDp, const Vector3& up);

template <int D>
class SurgeFront : public FunctionObject<D> {
public:
    SurgeFront(const FunctionObjectSpec& spec, const FunctionContext& ctx);

    void open(const std::filesystem::path& dir) override;
    void sample(double time, SampleInput<D>& in) override;
    void close() override;
    std::vector<std::string> files() const override { return {"front.dat", "front.csv"}; }
    std::string describe() const override { return "surgeFront, along +x on the floor"; }
    std::string lastSummary() const override;

    double last() const { return last_; }

private:
    Vector3 up_;
    SeriesFile dat_, csv_;
    double last_ = 0;
};

} // namespace sph
