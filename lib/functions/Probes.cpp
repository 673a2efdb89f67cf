#include "functions/Probes.h"

#include "core/InputError.h"
#include "functions/Locations.h"

#include <cmath>
#include <limits>

namespace sph {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kWidth = 13;   // OpenFOAM: precision 6 + 7

const char* unitOf(const std::string& field) {
    if (field == "p") return "Pa";
    if (field == "U") return "m/s";
    if (field == "rho") return "kg/m^3";
    if (field == "h") return "m";
    return "-";
}

double scalarOf(const ProbeValues& v, const std::string& field) {
    if (field == "p") return v.p;
    if (field == "rho") return v.rho;
    if (field == "h") return v.h;
    return v.level;
}

} // namespace

template <int D>
ProbeValues interpolateProbe(SampleInput<D>& in, const Vec<D>& x) {
    ProbeValues v;
    double p = 0, rho = 0, h = 0, level = 0;
    double U[D] = {};
    const auto& P = in.P;
    v.shepard = shepardSum(
        in, in.fluid(), x, [](std::uint32_t) { return true; },
        [&](std::uint32_t j, double wV) {
            p += wV * in.pressure(P.rho[j]);
            rho += wV * P.rho[j];
            h += wV * P.h[j];
            level += wV * double(P.level[j]);
            for (int k = 0; k < D; ++k) U[k] += wV * P.v[j][k];
        });
    if (!v.valid()) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        v.p = v.rho = v.h = v.level = nan;
        v.U = {nan, nan, nan};
        return v;
    }
    const double inv = 1 / v.shepard;
    v.p = p * inv;
    v.rho = rho * inv;
    v.h = h * inv;
    v.level = level * inv;
    for (int k = 0; k < D; ++k) v.U[k] = U[k] * inv;
    return v;
}

template <int D>
Probes<D>::Probes(const FunctionObjectSpec& spec, const FunctionContext& ctx) : FunctionObject<D>(spec) {
    if (spec.locations.empty())
        throw InputError(ctx.dictFile.string(), spec.line, functionKey(ctx, spec, "probeLocations"),
                         "expected at least one probe location");
    checkInsideDomain(spec, ctx, "probeLocations", "probe");
    for (const auto& l : spec.locations) {
        Vec<D> x;
        for (int k = 0; k < D; ++k) x[k] = l[k];
        points_.push_back(x);
    }
}

template <int D>
void Probes<D>::open(const fs::path& dir) {
    fs::create_directories(dir);
    const auto& s = this->spec();
    foam_.clear();
    csv_.clear();
    for (const auto& field : s.fields) {
        std::string head;
        for (std::size_t i = 0; i < s.locations.size(); ++i) {
            Vector3 l = s.locations[i];
            if (D == 2) l[2] = 0;
            head += cat("# Probe ", std::to_string(i), " ", formatPoint(l), "\n");
        }
        head += cat("#", alignRight("Probe", kWidth - 1));
        for (std::size_t i = 0; i < s.locations.size(); ++i) head += cat(" ", alignRight(std::to_string(i), kWidth));
        head += cat("\n#", alignRight("Time", kWidth - 1), "\n");
        foam_.emplace_back().open(dir / field);
        foam_.back().append(head);

        std::string ch = "Time [s]";
        const std::string unit = unitOf(field);
        for (std::size_t i = 0; i < s.locations.size(); ++i) {
            if (field == "U") {
                for (const char* c : {"x", "y", "z"})
                    ch += ",U_" + std::string(c) + " probe " + std::to_string(i) + " [" + unit + "]";
            } else {
                ch += "," + field + " probe " + std::to_string(i) + " [" + unit + "]";
            }
        }
        csv_.emplace_back().open(dir / (field + ".csv"));
        csv_.back().append(ch + "\n");
    }
}

template <int D>
void Probes<D>::sample(double time, SampleInput<D>& in) {
    last_.clear();
    for (const auto& x : points_) last_.push_back(interpolateProbe(in, x));
    const auto& fields = this->spec().fields;
    for (std::size_t f = 0; f < fields.size(); ++f) {
        std::string row = alignRight(formatSampleTime(time), kWidth);
        std::string crow = formatSampleTime(time);
        for (const auto& v : last_) {
            if (fields[f] == "U") {
                row += cat(" ", alignRight(cat("(", formatNumber(v.U[0], 6), " ", formatNumber(v.U[1], 6), " ",
                                               formatNumber(v.U[2], 6), ")"),
                                           kWidth));
                for (int k = 0; k < 3; ++k) {
                    crow += ',';
                    crow += formatNumber(v.U[k], 10);
                }
            } else {
                const double value = scalarOf(v, fields[f]);
                row += ' ';
                row += alignRight(formatNumber(value, 6), kWidth);
                crow += ',';
                crow += formatNumber(value, 10);
            }
        }
        if (f < foam_.size()) foam_[f].append(row + "\n");
        if (f < csv_.size()) csv_[f].append(crow + "\n");
    }
}

template <int D>
void Probes<D>::close() {
    for (auto& f : foam_) f.close();
    for (auto& f : csv_) f.close();
}

template <int D>
std::vector<std::string> Probes<D>::files() const {
    std::vector<std::string> out;
    for (const auto& f : this->spec().fields) out.push_back(f);
    for (const auto& f : this->spec().fields) out.push_back(f + ".csv");
    return out;
}

template <int D>
std::string Probes<D>::describe() const {
    std::string fields;
    for (const auto& f : this->spec().fields) fields += (fields.empty() ? "" : " ") + f;
    return "probes, " + std::to_string(points_.size()) + " location(s), fields " + fields;
}

template <int D>
std::string Probes<D>::lastSummary() const {
    std::string s;
    for (const auto& field : this->spec().fields) {
        if (!s.empty()) s += "; ";
        s += field + " =";
        for (const auto& v : last_) {
            if (field == "U")
                s += " (" + formatNumber(v.U[0], 4) + " " + formatNumber(v.U[1], 4) + " " +
                     formatNumber(v.U[2], 4) + ")";
            else
                {
                s += ' ';
                s += formatNumber(scalarOf(v, field), 6);
            }
        }
    }
    return s;
}

template ProbeValues interpolateProbe<2>(SampleInput<2>&, const Vec<2>&);
template ProbeValues interpolateProbe<3>(SampleInput<3>&, const Vec<3>&);
template class Probes<2>;
template class Probes<3>;

} // namespace sph
