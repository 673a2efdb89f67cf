#include "functions/SurgeFront.h"

#include "functions/Locations.h"

#include <cmath>
#include <limits>

namespace sph {

namespace fs = std::filesystem;

template <int D>
double surgeFrontPosition(const ParticleSet<D>& P, double hOverDp, const Vector3& up) {
    double floor = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < P.size(); ++j)
        if (P.type[j] == 0 && isFinite(P.x[j])) floor = std::min(floor, heightOf(P.x[j], up) - 0.5 * P.h[j] / hOverDp);
    if (!std::isfinite(floor)) return std::numeric_limits<double>::quiet_NaN();
    double front = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < P.size(); ++j) {
        if (P.type[j] != 0 || !isFinite(P.x[j])) continue;
        const double dp = P.h[j] / hOverDp;
        if (heightOf(P.x[j], up) - floor <= 2 * dp) front = std::max(front, P.x[j][0] + 0.5 * dp);
    }
    return front;
}

template <int D>
SurgeFront<D>::SurgeFront(const FunctionObjectSpec& spec, const FunctionContext& ctx)
    : FunctionObject<D>(spec), up_(upDirection(spec, ctx)) {}

template <int D>
void SurgeFront<D>::open(const fs::path& dir) {
    fs::create_directories(dir);
    dat_.open(dir / "front.dat");
    dat_.append("# x          : Surge front: largest x of the fluid within 2 dp of the floor, + dp/2\n"
                "# Time       x\n");
    csv_.open(dir / "front.csv");
    csv_.append("Time [s],x front [m]\n");
}

template <int D>
void SurgeFront<D>::sample(double time, SampleInput<D>& in) {
    last_ = surgeFrontPosition(in.P, in.ctx.hOverDp, up_);
    const std::string t = formatSampleTime(time);
    dat_.append(alignLeft(t, 13) + alignLeft(formatScientific(last_), 14) + "\n");
    csv_.append(t + "," + formatNumber(last_, 10) + "\n");
}

template <int D>
void SurgeFront<D>::close() {
    dat_.close();
    csv_.close();
}

template <int D>
std::string SurgeFront<D>::lastSummary() const {
    return "x = " + formatNumber(last_, 6);
}

template double surgeFrontPosition<2>(const ParticleSet<2>&, double, const Vector3&);
template double surgeFrontPosition<3>(const ParticleSet<3>&, double, const Vector3&);
template class SurgeFront<2>;
template class SurgeFront<3>;

} // namespace sph
