#include "functions/WaterHeight.h"

#include "core/InputError.h"
#include "functions/Locations.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kChar = 13;    // OpenFOAM writeFile::charWidth (precision 6 + 7)
constexpr std::size_t kValue = 14;   // valueWidth(1)

std::string headerValue(const std::string& property, const std::string& value) {
    return "# " + alignLeft(property, kChar - 2) + ": " + value + "\n";
}
std::string commented(const std::string& s) { return "# " + alignLeft(s, kChar - 2); }

template <int D>
Vec<D> pointOnLine(const Vector3& base, const Vector3& up, double s) {
    Vec<D> x;
    for (int k = 0; k < D; ++k) x[k] = base[k] + s * up[k];
    return x;
}

} // namespace

template <int D>
SurfaceAtLine findSurface(SampleInput<D>& in, const Vector3& location, const Vector3& up) {
    const auto& P = in.P;
    const auto& ctx = in.ctx;
    SurfaceAtLine r;
    double sLoc = 0;
    for (int k = 0; k < D; ++k) sLoc += location[k] * up[k];
    Vector3 base{0, 0, 0};
    for (int k = 0; k < D; ++k) base[k] = location[k] - sLoc * up[k];

    // Horizontal distance of a particle from the line.
    auto offLine = [&](const Vec<D>& x) {
        double s = heightOf(x, up), d2 = 0;
        for (int k = 0; k < D; ++k) {
            const double dk = x[k] - base[k] - s * up[k];
            d2 += dk * dk;
        }
        return std::sqrt(d2);
    };

    // ---- floor: the lowest contiguous stack of wall particles on the line
    const double reach = 0.5 * std::sqrt(double(D - 1));   // of dp: the farthest lattice column
    std::vector<std::pair<double, double>> stack;           // (height, dp) of wall particles on the line
    const auto wallType = static_cast<std::uint8_t>(ParticleType::wall);
    for (std::size_t j = 0; j < P.size(); ++j) {
        if (P.type[j] != wallType) continue;
        const double dpj = in.dpOf(j);
        if (offLine(P.x[j]) <= reach * dpj * (1 + 1e-6) + 1e-12) stack.emplace_back(heightOf(P.x[j], up), dpj);
    }
    double floor = 0;
    if (!stack.empty()) {
        std::sort(stack.begin(), stack.end());
        std::size_t top = 0;
        for (std::size_t k = 1; k < stack.size(); ++k) {
            if (stack[k].first - stack[top].first > 1.5 * std::max(stack[k].second, stack[top].second)) break;
            top = k;
        }
        floor = stack[top].first + 0.5 * stack[top].second;
    } else if (ctx.hasDomain) {
        floor = lowestDomainHeight(ctx, up);
    } else {
        floor = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < P.size(); ++j)
            if (P.type[j] == 0) floor = std::min(floor, heightOf(P.x[j], up) - 0.5 * in.dpOf(j));
        if (!std::isfinite(floor)) floor = 0;
    }

    // ---- surface: march down from the top of the fluid
    const auto& fluid = in.fluid();
    double sTop = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < P.size(); ++j)
        if (P.type[j] == 0 && isFinite(P.x[j])) sTop = std::max(sTop, heightOf(P.x[j], up));
    double surface = floor;
    if (std::isfinite(sTop)) {
        sTop += fluid.maxSupport();
        if (ctx.hasDomain) sTop = std::min(sTop, highestDomainHeight(ctx, up));
        const auto& walls = in.walls();
        auto S = [&](double s) {
            const Vec<D> x = pointOnLine<D>(base, up, s);
            double sum = shepardSum(in, fluid, x, [](std::uint32_t) { return true; }, [](std::uint32_t, double) {});
            sum += shepardSum(
                in, walls, x, [&](std::uint32_t j) { return heightOf(P.x[j], up) < floor; },
                [](std::uint32_t, double) {});
            return sum;
        };
        const double step = 0.25 * ctx.dp;
        double sPrev = sTop, Sprev = S(sTop);
        if (Sprev >= kShepardThreshold) {
            surface = sTop;
        } else {
            for (std::size_t k = 1; sPrev > floor; ++k) {
                const double s = std::max(floor, sTop - double(k) * step);
                const double Sk = S(s);
                if (Sk >= kShepardThreshold) {
                    surface = s + (sPrev - s) * (Sk - kShepardThreshold) / (Sk - Sprev);
                    break;
                }
                sPrev = s;
                Sprev = Sk;
            }
        }
    }
    r.floor = floor;
    r.surface = std::max(surface, floor);
    r.hB = r.surface - floor;
    r.hL = r.surface - sLoc;
    for (int k = 0; k < 3; ++k) r.position[k] = base[k] + r.surface * up[k];
    if (D == 2) r.position[2] = 0;
    return r;
}

template <int D>
WaterHeight<D>::WaterHeight(const FunctionObjectSpec& spec, const FunctionContext& ctx)
    : FunctionObject<D>(spec), up_(upDirection(spec, ctx)) {
    if (spec.locations.empty())
        throw InputError(ctx.dictFile.string(), spec.line, functionKey(ctx, spec, "locations"),
                         "expected at least one location");
    checkInsideDomain(spec, ctx, "locations", "location", verticalAxis(up_));
}

template <int D>
void WaterHeight<D>::open(const fs::path& dir) {
    fs::create_directories(dir);
    const auto& locs = this->spec().locations;
    std::string loc;
    for (std::size_t i = 0; i < locs.size(); ++i) {
        Vector3 l = locs[i];
        if (D == 2) l[2] = 0;
        loc += headerValue("Location " + std::to_string(i), formatPoint(l));
    }
    std::string h = loc + headerValue("hB", "Interface height above the boundary") +
                    headerValue("hL", "Interface height above the location") + commented("Location");
    std::string p = loc + headerValue("p", "Interface position") + commented("Location");
    for (std::size_t i = 0; i < locs.size(); ++i) {
        h += alignLeft(std::to_string(i), kValue) + alignLeft(" ", kValue);
        p += alignLeft(std::to_string(i), kValue) + alignLeft(" ", kValue) + alignLeft(" ", kValue) + "  ";
    }
    h += "\n" + commented("Time");
    p += "\n" + commented("Time");
    for (std::size_t i = 0; i < locs.size(); ++i) {
        h += alignLeft("hB", kValue) + alignLeft("hL", kValue);
        p += alignLeft("p", kValue) + alignLeft(" ", kValue) + alignLeft(" ", kValue) + "  ";
    }
    height_.open(dir / "height.dat");
    height_.append(h + "\n");
    position_.open(dir / "position.dat");
    position_.append(p + "\n");

    std::string hc = "Time [s]", pc = "Time [s]";
    for (std::size_t i = 0; i < locs.size(); ++i) {
        const std::string n = " location " + std::to_string(i) + " [m]";
        hc += ",hB" + n + ",hL" + n;
        pc += ",x" + n + ",y" + n + ",z" + n;
    }
    heightCsv_.open(dir / "height.csv");
    heightCsv_.append(hc + "\n");
    positionCsv_.open(dir / "position.csv");
    positionCsv_.append(pc + "\n");
}

template <int D>
void WaterHeight<D>::sample(double time, SampleInput<D>& in) {
    last_.clear();
    for (const auto& l : this->spec().locations) last_.push_back(findSurface(in, l, up_));
    const std::string t = formatSampleTime(time);
    std::string h = alignLeft(t, kChar), p = alignLeft(t, kChar), hc = t, pc = t;
    for (const auto& r : last_) {
        h += alignLeft(formatScientific(r.hB), kValue) + alignLeft(formatScientific(r.hL), kValue);
        p += '(';
        for (int k = 0; k < 3; ++k) {
            if (k) p += ' ';
            p += formatScientific(r.position[k]);
        }
        p += ") ";
        hc += cat(",", formatNumber(r.hB, 10), ",", formatNumber(r.hL, 10));
        for (int k = 0; k < 3; ++k) {
            pc += ',';
            pc += formatNumber(r.position[k], 10);
        }
    }
    height_.append(h + "\n");
    position_.append(p + "\n");
    heightCsv_.append(hc + "\n");
    positionCsv_.append(pc + "\n");
}

template <int D>
void WaterHeight<D>::close() {
    height_.close();
    position_.close();
    heightCsv_.close();
    positionCsv_.close();
}

template <int D>
std::string WaterHeight<D>::describe() const {
    return "waterHeight, " + std::to_string(this->spec().locations.size()) + " location(s)";
}

template <int D>
std::string WaterHeight<D>::lastSummary() const {
    std::string s = "hB =";
    for (const auto& r : last_) {
        s += ' ';
        s += formatNumber(r.hB, 6);
    }
    return s;
}

template SurfaceAtLine findSurface<2>(SampleInput<2>&, const Vector3&, const Vector3&);
template SurfaceAtLine findSurface<3>(SampleInput<3>&, const Vector3&, const Vector3&);
template class WaterHeight<2>;
template class WaterHeight<3>;

} // namespace sph
