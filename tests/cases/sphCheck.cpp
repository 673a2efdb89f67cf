// sphCheck: measures written time folders against analytic solutions and experiments, for the
// case tests of tests/cases. Each sub-command prints what it measured and exits non-zero if a
// check fails. It reads state.h5 with the suite's reader but computes everything itself.
//
//   sphCheck hydrostatic CASE TIME X TOL SPEEDFRAC   pressure on the vertical line x = X (2-D)
//   sphCheck front CASE DATAFILE X0 H TOL MAXLAG     dam-break surge front vs measurement (2-D)
//   sphCheck inside CASE XMIN YMIN [ZMIN] XMAX YMAX [ZMAX]   fluid stays in the tank, all times
//   sphCheck mass CASE                               total mass equal in every time folder
//   sphCheck tankForce CASE TIME CSV TOL             forces.csv's vertical force vs the fluid weight
//   sphCheck sideThrust CASE TIME CSV TOL [XMIN XMAX] forces.csv's horizontal force vs rho0 g d^2 / 2
//                                                    (d from the volume over XMAX - XMIN, or the fluid's extent)
//   sphCheck forcesMatch CSV_A CSV_B TOL             every row of B equals A's row of the same time
//   sphCheck excluded CASE                           particles + excluded = initial count, ids agree
//   sphCheck identical FILE_A FILE_B                 two state.h5 hold bit-identical particles
//   sphCheck gap CASE TIME FLOOR XMIN XMAX MAXGAP    fluid-floor gap of the lowest row (2-D)
//   sphCheck hydrostaticVR CASE TIME X TOL SPEEDFRAC as hydrostatic, for variable resolution (2-D)
//   sphCheck interfaceJump CASE TIME X REFERENCE     pressure jump across the vertical resolution interface
//                                                    near x = X against the uniform REFERENCE run's noise (2-D)
//   sphCheck hydrostaticTank CASE TIME TOL SPEEDFRAC XMIN [YMIN] XMAX [YMAX] FLOOR
//                                                    rows over the tank vs rho g (H - z), H from the volume
//   sphCheck tankGap CASE TIME XMIN YMIN ZMIN XMAX YMAX MINGAP   3-D box tank: nearest fluid particle
//                                                    and first-layer gap per wall face, in dp
//   sphCheck massVR CASE                             total mass equal to round-off in every time folder
//                                                    while particles split and merge
//   sphCheck fewerParticles CASE REFERENCE          CASE holds fewer particles (all, and fluid) than
//                                                    REFERENCE at every time both wrote (2-D/3-D)
#include "io/StateFile.h"
#include "io/TimeFolders.h"

#include <algorithm>
#include <iterator>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;
namespace fs = std::filesystem;

namespace {

template <int D>
struct Loaded {
    ParticleSet<D> P;
    StateInfo info;
};

template <int D>
Loaded<D> load(const fs::path& file) {
    Loaded<D> l;
    readStateFile<D>(file, l.P, l.info);
    return l;
}

double attr(const StateInfo& info, const char* name) {
    auto it = info.scalars.find(name);
    if (it == info.scalars.end()) throw std::runtime_error(std::string("state.h5 lacks attribute ") + name);
    return it->second;
}

// The Tait pressure of a state file's particle (its own rho0, B and gamma).
struct TaitPressure {
    double rho0, B, gamma;
    explicit TaitPressure(const StateInfo& info)
        : rho0(attr(info, "rho0")), B(attr(info, "B")), gamma(attr(info, "gamma")) {}
    double operator()(double rho) const { return B * (std::pow(rho / rho0, gamma) - 1); }
};

// Particle rows dp thick from the floor up: the mean pressure and mean height of each, for the
// hydrostatic checks below.
struct PressureRows {
    double floor, dp;
    std::vector<double> sumP, sumZ;
    std::vector<int> count;
    PressureRows(double floor_, double dp_, int rows) : floor(floor_), dp(dp_), sumP(rows, 0), sumZ(rows, 0), count(rows, 0) {}
    void add(double z, double p) {
        const int k = std::clamp(int((z - floor) / dp), 0, int(count.size()) - 1);
        sumP[k] += p;
        sumZ[k] += z;
        ++count[k];
    }
};

struct RowVerdict {
    int failures = 0, checked = 0;
    double worst = 0, sumErr = 0;
};

// Prints every row whose mean height is below the first kernel layer under the surface
// (z < H - 2h) against rho0 g (H - z) and counts those over tol.
RowVerdict checkRows(const PressureRows& R, double H, double h, double rho0, double g, double tol) {
    std::printf("  %8s %5s %12s %12s %8s\n", "z [m]", "n", "p [Pa]", "rho g(H-z)", "error");
    RowVerdict v;
    for (std::size_t k = 0; k < R.count.size(); ++k) {
        if (!R.count[k]) continue;
        const double z = R.sumZ[k] / R.count[k], p = R.sumP[k] / R.count[k];
        if (z >= H - 2 * h) continue;
        const double ref = rho0 * g * (H - z), err = std::fabs(p - ref) / ref;
        v.worst = std::max(v.worst, err);
        v.sumErr += err;
        ++v.checked;
        if (err > tol) ++v.failures;
        std::printf("  %8.4f %5d %12.1f %12.1f %7.2f%%%s\n", z, R.count[k], p, ref, 100 * err,
                    err > tol ? "  <-- over tolerance" : "");
    }
    return v;
}

// The summary line and the exit status: fails on a row over tolerance, a speed over
// speedFrac sqrt(g H), or fewer than 5 rows checked (too few to say anything).
int rowsAndSpeedVerdict(const RowVerdict& v, double tol, double vmax, double vRef, double speedFrac) {
    std::printf("  %d rows: worst pressure error %.2f %% (tolerance %.1f %%); largest fluid speed %.4g m/s = %.3f %% of "
                "sqrt(g H) (limit %.1f %%)\n",
                v.checked, 100 * v.worst, 100 * tol, vmax, 100 * vmax / vRef, 100 * speedFrac);
    const int failures = v.failures + (vmax > speedFrac * vRef ? 1 : 0);
    return failures || v.checked < 5 ? 1 : 0;
}

// Still water: the pressure of the fluid particles in a column |x - X| <= 2 dp, averaged per
// particle row (rows dp apart), against rho0 g (H - z), from the floor up to the first kernel
// layer under the surface (z < H - 2h). H is the level the water's volume gives,
// floor + sum_i m_i / rho_i / width (the compressed column is a little lower than the lattice
// it was built on); per-particle pressures avoid the kernel truncation an interpolation
// suffers next to the floor. The case's gravity is -9.81 along y.
int hydrostatic(const fs::path& caseDir, const std::string& time, double X, double tol, double speedFrac) {
    auto L = load<2>(caseDir / time / "state.h5");
    const auto& P = L.P;
    const TaitPressure pressure(L.info);
    const double dp = attr(L.info, "dp"), h = attr(L.info, "h");
    const double g = 9.81;
    double top = -1e30, floor = 1e30, xmin = 1e30, xmax = -1e30, vmax = 0, volume = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != 0) continue;
        top = std::max(top, P.x[i][1] + 0.5 * dp);
        floor = std::min(floor, P.x[i][1] - 0.5 * dp);
        xmin = std::min(xmin, P.x[i][0] - 0.5 * dp);
        xmax = std::max(xmax, P.x[i][0] + 0.5 * dp);
        vmax = std::max(vmax, norm(P.v[i]));
        volume += P.mass[i] / P.rho[i];
    }
    const double H = floor + volume / (xmax - xmin);
    PressureRows rows(floor, dp, int((top - floor) / dp) + 1);
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == 0 && std::fabs(P.x[i][0] - X) <= 2 * dp) rows.add(P.x[i][1], pressure(P.rho[i]));
    std::printf("hydrostatic: t = %s, step %lld, level from the volume H = %.4f m (highest particle top %.4f m), floor "
                "%.4f m, column x = %.3f +- %.3f m\n",
                time.c_str(), (long long)L.info.step, H, top, floor, X, 2 * dp);
    const RowVerdict v = checkRows(rows, H, h, pressure.rho0, g, tol);
    return rowsAndSpeedVerdict(v, tol, vmax, std::sqrt(g * (H - floor)), speedFrac);
}

// Dam break: front = largest x of fluid particles touching the floor (centre below the
// lowest fluid particle + 2 dp), plus dp/2, at every written time. Checks:
//  - Ritter's bound x0 + 2 sqrt(g H) t (the ideal-fluid front speed) is never exceeded;
//  - against the measured front, allowing the experiment a start-time lag tau: the
//    experiment's t = 0 is the gate's release, which is not instantaneous and whose duration
//    is not documented, while SPH releases the column at once. tau is fitted (least squares,
//    |tau| <= MAXLAG) and reported; the RMS difference after the shift must be below TOL*H.
int front(const fs::path& caseDir, const fs::path& dataFile, double x0, double H, double tol, double maxLag) {
    std::vector<std::pair<double, double>> data;
    {
        std::ifstream in(dataFile);
        std::string line;
        while (std::getline(in, line)) {
            std::istringstream s(line);
            double t, x;
            if (s >> t >> x) data.emplace_back(t, x);
        }
    }
    if (data.size() < 2) throw std::runtime_error("no data in " + dataFile.string());
    auto measured = [&](double t, double& x) {
        if (t < data.front().first || t > data.back().first) return false;
        auto it = std::lower_bound(data.begin(), data.end(), std::make_pair(t, -1e30));
        if (it == data.begin()) ++it;
        const auto a = *(it - 1), b = *it;
        x = a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first);
        return true;
    };
    const double g = 9.81;
    int failures = 0;
    std::vector<std::pair<double, double>> sph;  // (t, front)
    for (const auto& tf : listTimeFolders(caseDir)) {
        if (!fs::exists(tf.path / "state.h5") || tf.time <= 0) continue;
        auto L = load<2>(tf.path / "state.h5");
        const double dp = attr(L.info, "dp");
        double floor = 1e30;
        for (std::size_t i = 0; i < L.P.size(); ++i)
            if (L.P.type[i] == 0) floor = std::min(floor, L.P.x[i][1]);
        double xf = -1e30;
        for (std::size_t i = 0; i < L.P.size(); ++i)
            if (L.P.type[i] == 0 && L.P.x[i][1] < floor + 2 * dp) xf = std::max(xf, L.P.x[i][0] + 0.5 * dp);
        const double ritter = x0 + 2 * std::sqrt(g * H) * tf.time;
        if (xf > ritter + dp) {
            ++failures;
            std::printf("  front %.4f m ahead of Ritter's bound %.4f m at t = %g\n", xf, ritter, tf.time);
        }
        sph.emplace_back(tf.time, xf);
    }
    // Only the run-out over the dry bed: once the front reaches the far wall it stops.
    const double xWall = data.back().second;
    auto rmsFor = [&](double tau, int& n, double* worst) {
        double s = 0;
        n = 0;
        for (const auto& [t, x] : sph) {
            double xe;
            if (x >= xWall - 0.05 || !measured(t + tau, xe)) continue;
            const double e = (x - xe) / H;
            s += e * e;
            if (worst) *worst = std::max(*worst, std::fabs(e));
            ++n;
        }
        return n ? std::sqrt(s / n) : 1e30;
    };
    int n0 = 0, nBest = 0;
    const double rms0 = rmsFor(0, n0, nullptr);
    double bestTau = 0, best = rms0;
    for (double tau = -maxLag; tau <= maxLag + 1e-12; tau += 0.001) {
        int n;
        const double r = rmsFor(tau, n, nullptr);
        if (n >= 5 && r < best) {
            best = r;
            bestTau = tau;
        }
    }
    double worst = 0;
    rmsFor(bestTau, nBest, &worst);
    std::printf("front: %8s %10s %10s %12s %10s\n", "t [s]", "x sph [m]", "x exp [m]", "x exp(t+tau)", "Ritter");
    for (const auto& [t, x] : sph) {
        double xe = NAN, xs = NAN;
        measured(t, xe);
        measured(t + bestTau, xs);
        std::printf("       %8.3f %10.4f %10.4f %12.4f %10.4f\n", t, x, xe, xs, x0 + 2 * std::sqrt(g * H) * t);
    }
    std::printf("  without a lag: RMS error %.4f H over %d times\n", rms0, n0);
    std::printf("  fitted experiment lag tau = %.3f s (allowed |tau| <= %.3f s): RMS error %.4f H, worst %.4f H over %d "
                "times (tolerance on the RMS %.3f H)\n",
                bestTau, maxLag, best, worst, nBest, tol);
    if (nBest < 5) {
        std::printf("  too few written times inside the measured range\n");
        ++failures;
    }
    if (best > tol) ++failures;
    return failures ? 1 : 0;
}

template <int D>
int inside(const fs::path& caseDir, const double* lo, const double* hi) {
    int failures = 0, folders = 0;
    for (const auto& tf : listTimeFolders(caseDir)) {
        if (!fs::exists(tf.path / "state.h5")) continue;
        auto L = load<D>(tf.path / "state.h5");
        ++folders;
        for (std::size_t i = 0; i < L.P.size(); ++i) {
            if (L.P.type[i] != 0) continue;
            for (int k = 0; k < D; ++k)
                if (L.P.x[i][k] < lo[k] || L.P.x[i][k] > hi[k]) {
                    if (failures++ < 5)
                        std::printf("  t = %g: fluid particle %lld outside the tank on axis %d (%g)\n", tf.time,
                                    (long long)L.P.id[i], k, L.P.x[i][k]);
                    break;
                }
        }
        const auto ex = L.info.scalars.find("excluded");
        if (ex != L.info.scalars.end() && ex->second != 0) {
            std::printf("  t = %g: %g particles excluded\n", tf.time, ex->second);
            ++failures;
        }
    }
    std::printf("inside: %d time folders, %d fluid particles found outside the tank\n", folders, failures);
    return failures || folders == 0 ? 1 : 0;
}

// Mass: every particle (by id) keeps its mass exactly, no particle appears or disappears, and
// the total (summed in id order, so that the cell order of the arrays does not matter) is
// identical in every time folder.
template <int D>
int mass(const fs::path& caseDir) {
    std::vector<std::pair<std::int64_t, double>> first;
    double m0 = 0;
    int folders = 0, failures = 0;
    for (const auto& tf : listTimeFolders(caseDir)) {
        if (!fs::exists(tf.path / "state.h5")) continue;
        auto L = load<D>(tf.path / "state.h5");
        std::vector<std::pair<std::int64_t, double>> byId;
        for (std::size_t i = 0; i < L.P.size(); ++i) byId.emplace_back(L.P.id[i], L.P.mass[i]);
        std::sort(byId.begin(), byId.end());
        double m = 0;
        for (const auto& e : byId) m += e.second;
        if (folders++ == 0) {
            first = byId;
            m0 = m;
            continue;
        }
        if (byId != first || m != m0) {
            ++failures;
            std::printf("  t = %g: mass %.17g (initial %.17g), particles %zu (initial %zu)%s\n", tf.time, m, m0,
                        byId.size(), first.size(), byId == first ? "" : ", particle masses or ids differ");
        }
    }
    std::printf("mass: %d time folders, total mass %.17g kg, %d differ\n", folders, m0, failures);
    return failures || folders < 2 ? 1 : 0;
}

// Exclusion: in every time folder, particles + excluded (state.h5 attribute) = the initial
// count, and the excluded ids are exactly the initial ids that are missing.
template <int D>
int excluded(const fs::path& caseDir) {
    std::vector<std::int64_t> initial;
    int folders = 0, failures = 0;
    double last = 0;
    for (const auto& tf : listTimeFolders(caseDir)) {
        if (!fs::exists(tf.path / "state.h5")) continue;
        auto L = load<D>(tf.path / "state.h5");
        std::vector<std::int64_t> ids(L.P.id.begin(), L.P.id.end());
        std::sort(ids.begin(), ids.end());
        if (folders++ == 0) {
            initial = ids;
            continue;
        }
        std::vector<std::int64_t> gone, recorded;
        std::set_difference(initial.begin(), initial.end(), ids.begin(), ids.end(), std::back_inserter(gone));
        const auto s = L.info.strings.find("excludedIds");
        if (s != L.info.strings.end()) {
            std::istringstream in(s->second);
            for (std::int64_t id; in >> id;) recorded.push_back(id);
        }
        std::sort(recorded.begin(), recorded.end());
        const auto c = L.info.scalars.find("excluded");
        const double count = c == L.info.scalars.end() ? -1 : c->second;
        last = count;
        const bool ok = gone == recorded && count == double(gone.size()) && ids.size() + gone.size() == initial.size();
        if (!ok) ++failures;
        std::printf("  t = %g: %zu particles, %zu missing, excluded attribute %g, %zu ids recorded%s\n", tf.time,
                    ids.size(), gone.size(), count, recorded.size(), ok ? "" : "  <-- mismatch");
    }
    std::printf("excluded: %d time folders, %g particles excluded at the end, %d mismatches\n", folders, last, failures);
    return failures || folders < 2 ? 1 : 0;
}

// Forces on a settled tank: the vertical force in the last row of forces.csv (pressure +
// viscous) against the weight of the fluid in the state at TIME.
// Last data row of a forces.csv: Time, Fp(3), Fv(3), Mp(3), Mv(3).
std::vector<double> lastForcesRow(const fs::path& csv) {
    std::ifstream in(csv);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty() && line[0] != 'T') last = line;
    std::vector<double> v;
    std::istringstream s(last);
    for (std::string cell; std::getline(s, cell, ',');) v.push_back(std::stod(cell));
    if (v.size() < 7) throw std::runtime_error("no data row in " + csv.string());
    return v;
}

// Side wall of a settled 2-D tank: the horizontal force on the face against the hydrostatic
// thrust rho0 g d^2 / 2 per unit width, d the depth the water's volume gives.
// With XMIN < XMAX the width is the tank's, not the fluid's extent (INTEGRAL lets particles come
// nearer a wall than dp/2, which makes the extent too wide by up to dp).
int sideThrust(const fs::path& caseDir, const std::string& time, const fs::path& csv, double tol, double tankXmin = 0,
               double tankXmax = 0) {
    auto L = load<2>(caseDir / time / "state.h5");
    const double dp = attr(L.info, "dp"), rho0 = attr(L.info, "rho0");
    double floor = 1e30, xmin = 1e30, xmax = -1e30, volume = 0;
    for (std::size_t i = 0; i < L.P.size(); ++i) {
        if (L.P.type[i] != 0) continue;
        floor = std::min(floor, L.P.x[i][1] - 0.5 * dp);
        xmin = std::min(xmin, L.P.x[i][0] - 0.5 * dp);
        xmax = std::max(xmax, L.P.x[i][0] + 0.5 * dp);
        volume += L.P.mass[i] / L.P.rho[i];
    }
    if (tankXmax > tankXmin) {
        xmin = tankXmin;
        xmax = tankXmax;
    }
    const double depth = volume / (xmax - xmin);
    const double thrust = 0.5 * rho0 * 9.81 * depth * depth;
    const auto v = lastForcesRow(csv);
    const double horizontal = std::fabs(v[1] + v[4]);
    const double err = (horizontal - thrust) / thrust;
    std::printf("sideThrust: t = %s: horizontal force on the face %.6g N/m, rho0 g d^2/2 = %.6g N/m (d = %.4f m): "
                "%+.3f %% (tolerance %.1f %%)\n",
                time.c_str(), horizontal, thrust, depth, 100 * err, 100 * tol);
    return std::fabs(err) <= tol ? 0 : 1;
}

// Runtime against offline forces: every data row of B (offline, a few stored times) must have
// a row of A (runtime) with the same time column, and all 12 values must agree within TOL times
// the row's largest force (for the 6 force columns) and largest moment (for the 6 moment ones).
int forcesMatch(const fs::path& a, const fs::path& b, double tol) {
    auto rows = [](const fs::path& f) {
        std::vector<std::pair<std::string, std::vector<double>>> out;
        std::ifstream in(f);
        if (!in) throw std::runtime_error("cannot read " + f.string());
        for (std::string line; std::getline(in, line);) {
            if (line.empty() || line[0] == 'T') continue;
            std::istringstream s(line);
            std::string t, cell;
            std::getline(s, t, ',');
            std::vector<double> v;
            while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
            if (v.size() != 12) throw std::runtime_error("a row of " + f.string() + " has not 12 values");
            out.emplace_back(t, v);
        }
        return out;
    };
    const auto A = rows(a), B = rows(b);
    int bad = 0;
    double worst = 0;
    for (const auto& [t, vb] : B) {
        auto it = std::find_if(A.begin(), A.end(), [&](const auto& r) { return r.first == t; });
        if (it == A.end()) {
            std::printf("forcesMatch: no row at t = %s in %s\n", t.c_str(), a.string().c_str());
            ++bad;
            continue;
        }
        double scaleF = 0, scaleM = 0, dF = 0, dM = 0;
        for (int k = 0; k < 12; ++k) {
            const double m = std::max(std::fabs(vb[k]), std::fabs(it->second[k]));
            const double d = std::fabs(vb[k] - it->second[k]);
            if (k < 6) { scaleF = std::max(scaleF, m); dF = std::max(dF, d); }
            else { scaleM = std::max(scaleM, m); dM = std::max(dM, d); }
        }
        const double rel = std::max(scaleF > 0 ? dF / scaleF : dF, scaleM > 0 ? dM / scaleM : dM);
        worst = std::max(worst, rel);
        std::printf("forcesMatch: t = %s: largest difference %.3g of the row's largest force/moment\n", t.c_str(), rel);
        bad += !(rel <= tol);
    }
    std::printf("forcesMatch: %zu rows compared, largest relative difference %.3g (tolerance %.1g)\n", B.size(), worst,
                tol);
    return bad || B.empty() ? 1 : 0;
}

template <int D>
int tankForce(const fs::path& caseDir, const std::string& time, const fs::path& csv, double tol) {
    auto L = load<D>(caseDir / time / "state.h5");
    double m = 0;
    for (std::size_t i = 0; i < L.P.size(); ++i)
        if (L.P.type[i] == 0) m += L.P.mass[i];
    const double weight = m * 9.81;
    const auto v = lastForcesRow(csv);
    const double vertical = v[1 + (D - 1)] + v[4 + (D - 1)];  // Fp + Fv, vertical component
    const double err = (vertical + weight) / weight;
    std::printf("forces: t = %s: vertical force on the walls %.6g N, fluid weight %.6g N: %+.3f %% (tolerance %.1f %%)\n",
                time.c_str(), vertical, weight, 100 * err, 100 * tol);
    return std::fabs(err) <= tol ? 0 : 1;
}

template <int D>
int identical(const fs::path& a, const fs::path& b) {
    auto A = load<D>(a), Bs = load<D>(b);
    if (A.P.size() != Bs.P.size()) {
        std::printf("identical: %zu vs %zu particles\n", A.P.size(), Bs.P.size());
        return 1;
    }
    std::size_t diff = 0;
    for (std::size_t i = 0; i < A.P.size(); ++i) {
        bool same = A.P.id[i] == Bs.P.id[i] && A.P.rho[i] == Bs.P.rho[i] && A.P.mass[i] == Bs.P.mass[i];
        for (int k = 0; k < D; ++k) same = same && A.P.x[i][k] == Bs.P.x[i][k] && A.P.v[i][k] == Bs.P.v[i][k];
        diff += !same;
    }
    std::printf("identical: %zu particles, %zu differ; time %.17g vs %.17g, step %lld vs %lld\n", A.P.size(), diff,
                A.info.time, Bs.info.time, (long long)A.info.step, (long long)Bs.info.step);
    return diff || A.info.time != Bs.info.time || A.info.step != Bs.info.step ? 1 : 0;
}

// The fluid-wall gap at rest over a floor at y = FLOOR: the lowest fluid particles of the
// columns XMIN < x < XMAX (away from the side walls), their mean height above the floor minus
// dp/2 (where the lattice puts the first row: the gap is 0 when the wall holds the fluid with
// no extra repulsion). Passes when |gap| <= MAXGAP dp.
int gap(const fs::path& caseDir, const std::string& time, double floorY, double xmin, double xmax, double maxGap) {
    auto L = load<2>(caseDir / time / "state.h5");
    const auto& P = L.P;
    const double dp = attr(L.info, "dp");
    const int nCols = int(std::ceil((xmax - xmin) / dp));
    std::vector<double> lowest(nCols, 1e30);
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != 0 || P.x[i][0] <= xmin || P.x[i][0] >= xmax) continue;
        const int c = std::clamp(int((P.x[i][0] - xmin) / dp), 0, nCols - 1);
        lowest[c] = std::min(lowest[c], P.x[i][1]);
    }
    double sum = 0, lo = 1e30, hi = -1e30;
    int n = 0;
    for (double y : lowest)
        if (y < 1e29) {
            sum += y - floorY;
            lo = std::min(lo, y - floorY);
            hi = std::max(hi, y - floorY);
            ++n;
        }
    if (n == 0) throw std::runtime_error("no fluid particle between XMIN and XMAX");
    const double mean = sum / n, g = mean - 0.5 * dp;
    std::printf("gap: t = %s, %d columns, lowest fluid row %.5f m above the floor on average (min %.5f, max %.5f); "
                "gap = mean - dp/2 = %.5f m = %.3f dp (limit %.2f dp)\n",
                time.c_str(), n, mean, lo, hi, g, g / dp, maxGap);
    return std::fabs(g) <= maxGap * dp ? 0 : 1;
}

int dimensionOf(const fs::path& caseDir) {
    for (const auto& tf : listTimeFolders(caseDir))
        if (fs::exists(tf.path / "state.h5")) return stateFileDimension(tf.path / "state.h5");
    throw std::runtime_error("no state.h5 in " + caseDir.string());
}

// The level a variable-resolution state's water volume gives, and its floor: each particle's
// own spacing dp_i = (m_i/rho_i)^(1/2) bounds the fluid (floor, side walls), H = floor + volume /
// width (2-D).
struct VolumeLevel {
    double floor, H;
};
VolumeLevel volumeLevel(const ParticleSet<2>& P) {
    double floor = 1e30, xmin = 1e30, xmax = -1e30, volume = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != 0) continue;
        const double dpi = std::sqrt(P.mass[i] / P.rho[i]);
        floor = std::min(floor, P.x[i][1] - 0.5 * dpi);
        xmin = std::min(xmin, P.x[i][0] - 0.5 * dpi);
        xmax = std::max(xmax, P.x[i][0] + 0.5 * dpi);
        volume += P.mass[i] / P.rho[i];
    }
    return {floor, floor + volume / (xmax - xmin)};
}

// hydrostatic for a variable-resolution state: each particle's own spacing
// dp_i = (m_i/rho_i)^(1/2) (not the base dp) bounds the fluid (floor, side walls) and so the level
// H = floor + volume / width; rows of the base dp. Also prints, per refinement level, the
// particle count and the largest speed with its position.
int hydrostaticVR(const fs::path& caseDir, const std::string& time, double X, double tol, double speedFrac) {
    auto L = load<2>(caseDir / time / "state.h5");
    const auto& P = L.P;
    const TaitPressure pressure(L.info);
    const double dp = attr(L.info, "dp"), h = attr(L.info, "h");
    const double g = 9.81;
    const auto [floor, H] = volumeLevel(P);
    double vmax = 0;
    struct LevelStat {
        std::size_t n = 0;
        double vmax = 0, x = 0, y = 0;
    };
    std::vector<LevelStat> levels;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != 0) continue;
        vmax = std::max(vmax, norm(P.v[i]));
        const std::size_t l = static_cast<std::size_t>(std::max<int>(P.level[i], 0));
        if (levels.size() <= l) levels.resize(l + 1);
        auto& st = levels[l];
        ++st.n;
        if (norm(P.v[i]) > st.vmax) {
            st.vmax = norm(P.v[i]);
            st.x = P.x[i][0];
            st.y = P.x[i][1];
        }
    }
    PressureRows rows(floor, dp, int((H - floor) / dp) + 2);
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == 0 && std::fabs(P.x[i][0] - X) <= 2 * dp) rows.add(P.x[i][1], pressure(P.rho[i]));
    std::printf("hydrostaticVR: t = %s, step %lld, level from the volume H = %.4f m, floor %.4f m, column x = %.3f +- %.3f m\n",
                time.c_str(), (long long)L.info.step, H, floor, X, 2 * dp);
    for (std::size_t l = 0; l < levels.size(); ++l)
        std::printf("  level %zu: %zu fluid particles, largest speed %.4g m/s at (%.3f, %.3f)\n", l, levels[l].n,
                    levels[l].vmax, levels[l].x, levels[l].y);
    const RowVerdict v = checkRows(rows, H, h, pressure.rho0, g, tol);
    return rowsAndSpeedVerdict(v, tol, vmax, std::sqrt(g * (H - floor)), speedFrac);
}

// Issue 5: "no pressure jump at the resolution interface larger than the uniform run's noise".
// In the band |x - X| <= 2 dp (base dp) of the refined state, per particle row dp thick, the
// mean pressure error e = p - rho0 g (H - z) of the finer particles (a level above the row's
// lowest in the band) minus that of the coarser ones is the row's jump. The noise is the uniform REFERENCE
// run's at the same time: the pooled standard deviation of e within the rows of the same band
// (the particle-to-particle scatter of its pressure). Rows from the floor to the first kernel
// layer under the surface (z < H - 2h) with at least 2 particles on each side (reference: 3 in
// the row) count. Passes if the RMS of the rows' jumps is within the noise: a systematic jump
// (a ratio of pressures, growing with depth) shows in the RMS, while a jump made only of the
// two sides' sampling noise has an RMS of about 0.6 of it (sqrt(1/4 + 1/8) for 4 coarse and 8
// fine particles a row). Also fails on fewer than 5 rows.
int interfaceJump(const fs::path& caseDir, const std::string& time, double X, const fs::path& refDir) {
    auto L = load<2>(caseDir / time / "state.h5");
    auto R = load<2>(refDir / time / "state.h5");
    const TaitPressure pressure(L.info), refPressure(R.info);
    const double dp = attr(L.info, "dp"), h = attr(L.info, "h"), g = 9.81;
    const VolumeLevel lv = volumeLevel(L.P), rv = volumeLevel(R.P);
    const int rows = int((lv.H - lv.floor) / dp) + 2;
    const auto band = [&](std::size_t i) { return L.P.type[i] == 0 && std::fabs(L.P.x[i][0] - X) <= 2 * dp; };
    const auto rowOf = [&](double z) { return std::clamp(int((z - lv.floor) / dp), 0, rows - 1); };
    // per row, its lowest level in the band is the coarse side (a box of level 2 above a level-1
    // strip: each row sees the interface it crosses)
    std::vector<int> lowest(rows, 127);
    for (std::size_t i = 0; i < L.P.size(); ++i)
        if (band(i)) lowest[rowOf(L.P.x[i][1])] = std::min<int>(lowest[rowOf(L.P.x[i][1])], L.P.level[i]);
    std::vector<double> sumC(rows, 0), sumF(rows, 0), sumZ(rows, 0);
    std::vector<int> nC(rows, 0), nF(rows, 0), fineLevel(rows, 0);
    for (std::size_t i = 0; i < L.P.size(); ++i) {
        if (!band(i)) continue;
        const double z = L.P.x[i][1];
        const int k = rowOf(z);
        const double e = pressure(L.P.rho[i]) - pressure.rho0 * g * (lv.H - z);
        sumZ[k] += z;
        if (L.P.level[i] > lowest[k]) sumF[k] += e, ++nF[k], fineLevel[k] = std::max<int>(fineLevel[k], L.P.level[i]);
        else sumC[k] += e, ++nC[k];
    }
    // the reference's scatter per row (its own level and floor)
    const int rrows = int((rv.H - rv.floor) / dp) + 2;
    std::vector<double> s1(rrows, 0), s2(rrows, 0), rz(rrows, 0);
    std::vector<int> rn(rrows, 0);
    for (std::size_t i = 0; i < R.P.size(); ++i) {
        if (R.P.type[i] != 0 || std::fabs(R.P.x[i][0] - X) > 2 * dp) continue;
        const double z = R.P.x[i][1];
        const int k = std::clamp(int((z - rv.floor) / dp), 0, rrows - 1);
        const double e = refPressure(R.P.rho[i]) - refPressure.rho0 * g * (rv.H - z);
        s1[k] += e, s2[k] += e * e, rz[k] += z, ++rn[k];
    }
    double pooled = 0;
    int dof = 0;
    for (int k = 0; k < rrows; ++k) {
        if (rn[k] < 3 || rz[k] / rn[k] >= rv.H - 2 * h) continue;
        pooled += s2[k] - s1[k] * s1[k] / rn[k];
        dof += rn[k] - 1;
    }
    const double noise = dof > 0 ? std::sqrt(pooled / dof) : 0;
    std::printf("interfaceJump: t = %s, column x = %.3f +- %.3f m; H = %.4f m, floor %.4f m; "
                "reference %s: H = %.4f m, pressure noise %.1f Pa (pooled over %d degrees of freedom)\n",
                time.c_str(), X, 2 * dp, lv.H, lv.floor, refDir.string().c_str(), rv.H, noise, dof);
    std::printf("  %8s %6s %4s %4s %12s %12s %10s %8s\n", "z [m]", "levels", "nC", "nF", "e coarse", "e fine",
                "jump [Pa]", "/noise");
    double sumJ2 = 0, worst = 0;
    int checked = 0;
    for (int k = 0; k < rows; ++k) {
        if (nC[k] < 2 || nF[k] < 2) continue;
        const double z = sumZ[k] / (nC[k] + nF[k]);
        if (z >= lv.H - 2 * h) continue;
        const double eC = sumC[k] / nC[k], eF = sumF[k] / nF[k], jump = eF - eC;
        sumJ2 += jump * jump;
        worst = std::max(worst, std::fabs(jump));
        ++checked;
        std::printf("  %8.4f %3d|%-2d %4d %4d %12.1f %12.1f %10.1f %8.2f\n", z, lowest[k], fineLevel[k], nC[k], nF[k],
                    eC, eF, jump, noise > 0 ? jump / noise : 0.0);
    }
    const double rms = checked ? std::sqrt(sumJ2 / checked) : 0;
    std::printf("  %d rows: RMS jump %.1f Pa, largest %.1f Pa; the uniform run's noise %.1f Pa: RMS jump / noise = %.2f "
                "(limit 1)\n",
                checked, rms, worst, noise, noise > 0 ? rms / noise : 0.0);
    return checked < 5 || !(noise > 0) || rms > noise ? 1 : 0;
}

// Splitting and coalescing conserve mass exactly but change particle counts and ids: the total
// mass (summed in id order, so the sum does not depend on the memory order) must agree with the
// first folder's to 1e-12 relative (round-off of sums over 10^4 particles).
template <int D>
int massVR(const fs::path& caseDir) {
    double m0 = 0;
    int folders = 0, failures = 0;
    for (const auto& tf : listTimeFolders(caseDir)) {
        if (!fs::exists(tf.path / "state.h5")) continue;
        auto L = load<D>(tf.path / "state.h5");
        std::vector<std::pair<std::int64_t, double>> byId;
        for (std::size_t i = 0; i < L.P.size(); ++i) byId.emplace_back(L.P.id[i], L.P.mass[i]);
        std::sort(byId.begin(), byId.end());
        double m = 0;
        for (const auto& e : byId) m += e.second;
        if (folders++ == 0) m0 = m;
        const bool bad = std::fabs(m - m0) > 1e-12 * m0;
        failures += bad;
        std::printf("  t = %g: %zu particles, mass %.15g kg%s\n", tf.time, byId.size(), m, bad ? "  <-- differs" : "");
    }
    std::printf("massVR: %d time folders, %d differ from %.15g kg by more than 1e-12\n", folders, failures, m0);
    return failures || folders < 2 ? 1 : 0;
}


// 3-D tank diagnostics (printed by hydrostaticTank, nothing asserted): each row's signed pressure
// error split by the distance to the side walls, to tell a wall or corner defect from a bulk one:
// "interior" farther than 2h from every side wall, "face" within 2h of one, "edge" within 2h of
// two (a vertical corner of the box).
void tankRowsByWallDistance(const ParticleSet<3>& P, const StateInfo& info, const double* lo, const double* hi,
                            double floorZ, double H) {
    const TaitPressure pressure(info);
    const double rho0 = pressure.rho0;
    const double dp = attr(info, "dp"), h = attr(info, "h"), g = 9.81;
    const int rows = int((H - floorZ) / dp) + 2;
    std::vector<double> sumP(3 * rows, 0), sumZ(3 * rows, 0);
    std::vector<int> count(3 * rows, 0);
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != 0) continue;
        int near = 0;
        for (int k = 0; k < 2; ++k) near += std::min(P.x[i][k] - lo[k], hi[k] - P.x[i][k]) < 2 * h;
        const int r = std::clamp(int((P.x[i][2] - floorZ) / dp), 0, rows - 1), c = 3 * r + near;
        sumP[c] += pressure(P.rho[i]);
        sumZ[c] += P.x[i][2];
        ++count[c];
    }
    std::printf("  signed error by distance to the side walls (interior > 2h from both, face: one, edge: two)\n");
    std::printf("  %8s %16s %16s %16s\n", "z [m]", "interior (n)", "face (n)", "edge (n)");
    for (int r = 0; r < rows; ++r) {
        const int n = count[3 * r] + count[3 * r + 1] + count[3 * r + 2];
        if (!n) continue;
        const double z = (sumZ[3 * r] + sumZ[3 * r + 1] + sumZ[3 * r + 2]) / n;
        if (z >= H - 2 * h) continue;
        std::printf("  %8.4f", z);
        for (int c = 0; c < 3; ++c) {
            const int m = count[3 * r + c];
            if (!m) {
                std::printf(" %16s", "-");
                continue;
            }
            const double zc = sumZ[3 * r + c] / m, ref = rho0 * g * (H - zc);
            std::printf("   %+7.2f%% (%4d)", 100 * (sumP[3 * r + c] / m - ref) / ref, m);
        }
        std::printf("\n");
    }
}

// The fluid-wall gap in a settled 3-D box tank (side walls x = XMIN, XMAX, y = YMIN, YMAX, floor
// z = ZMIN; open top): for each face, the distance of the nearest fluid particle and the gap of
// the first layer, the mean distance of the particles within dp/2 of the nearest one minus dp/2
// (where the lattice puts the first layer: 0 when the wall holds the fluid with no extra
// repulsion or attraction). All in dp. Passes when no fluid particle is nearer a face than
// MINGAP dp (MINGAP 0: none inside a wall).
int tankGap(const fs::path& caseDir, const std::string& time, const double* lo, const double* hi, double minGap) {
    auto L = load<3>(caseDir / time / "state.h5");
    const auto& P = L.P;
    const double dp = attr(L.info, "dp");
    const char* names[5] = {"x min", "x max", "y min", "y max", "floor"};
    auto distance = [&](std::size_t i, int f) {
        return f == 4 ? P.x[i][2] - lo[2] : (f % 2 == 0 ? P.x[i][f / 2] - lo[f / 2] : hi[f / 2] - P.x[i][f / 2]);
    };
    int failures = 0;
    std::printf("tankGap: t = %s, step %lld, dp = %g m\n", time.c_str(), (long long)L.info.step, dp);
    std::printf("  %6s %14s %14s %8s\n", "face", "nearest [dp]", "gap [dp]", "layer n");
    for (int f = 0; f < 5; ++f) {
        double nearest = 1e30;
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.type[i] == 0) nearest = std::min(nearest, distance(i, f));
        double sum = 0;
        int n = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.type[i] == 0 && distance(i, f) < nearest + 0.5 * dp) {
                sum += distance(i, f);
                ++n;
            }
        const double gap = sum / n - 0.5 * dp;
        const bool bad = nearest <= minGap * dp;
        failures += bad;
        std::printf("  %6s %14.3f %14.3f %8d%s\n", names[f], nearest / dp, gap / dp, n,
                    bad ? "  <-- nearer than the limit" : "");
    }
    std::printf("  limit: no fluid particle within %.2f dp of a face\n", minGap);
    return failures ? 1 : 0;
}

// Hydrostatic pressure in a tank of known horizontal extent (2-D: x in [lo0, hi0]; 3-D: x, y in
// [lo0, hi0] x [lo1, hi1]) and floor z = FLOOR: the level follows from the fluid volume and the
// tank's own cross-section, H = FLOOR + sum m/rho / area, so it does not depend on how close the
// wall condition lets particles come to the walls (INTEGRAL lets them nearer than dp/2, which
// biases hydrostatic's level from the particles' extent). Rows of width dp over the whole
// tank below H - 2h; each row's mean pressure within TOL of rho0 g (H - z).
template <int D>
int hydrostaticTank(const fs::path& caseDir, const std::string& time, double tol, double speedFrac,
                    const double* lo, const double* hi, double floorZ) {
    auto L = load<D>(caseDir / time / "state.h5");
    const auto& P = L.P;
    const TaitPressure pressure(L.info);
    const double dp = attr(L.info, "dp"), h = attr(L.info, "h");
    const double g = 9.81;
    double area = 1, volume = 0, vmax = 0;
    for (int k = 0; k < D - 1; ++k) area *= hi[k] - lo[k];
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != 0) continue;
        volume += P.mass[i] / P.rho[i];
        vmax = std::max(vmax, norm(P.v[i]));
    }
    const double H = floorZ + volume / area;
    PressureRows rows(floorZ, dp, int((H - floorZ) / dp) + 2);
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == 0) rows.add(P.x[i][D - 1], pressure(P.rho[i]));
    std::printf("hydrostaticTank: t = %s, step %lld, level from the volume and the tank area H = %.4f m\n", time.c_str(),
                (long long)L.info.step, H);
    const RowVerdict v = checkRows(rows, H, h, pressure.rho0, g, tol);
    if constexpr (D == 3) tankRowsByWallDistance(P, L.info, lo, hi, floorZ, H);
    if constexpr (D == 3) std::printf("  mean row error %.2f %%\n", v.checked ? 100 * v.sumErr / v.checked : 0.0);
    return rowsAndSpeedVerdict(v, tol, vmax, std::sqrt(g * (H - floorZ)), speedFrac);
}

// Variable resolution against a uniform run: at every time written by both cases (times equal
// to 1e-9 s), CASE must hold fewer particles than REFERENCE, counting all of them (the cost of a
// step) and the fluid ones alone. At least 5 common times (else the comparison says nothing).
template <int D>
int fewerParticles(const fs::path& caseDir, const fs::path& refDir) {
    auto counts = [](const fs::path& file, std::size_t& fluid) {
        auto L = load<D>(file);
        fluid = 0;
        for (std::size_t i = 0; i < L.P.size(); ++i) fluid += L.P.type[i] == 0;
        return L.P.size();
    };
    const auto ref = listTimeFolders(refDir);
    int failures = 0, common = 0;
    std::printf("fewerParticles: %8s %10s %10s %12s %12s\n", "t [s]", "all", "all ref", "fluid", "fluid ref");
    for (const auto& tf : listTimeFolders(caseDir)) {
        if (!fs::exists(tf.path / "state.h5")) continue;
        auto it = std::find_if(ref.begin(), ref.end(), [&](const auto& r) { return std::fabs(r.time - tf.time) < 1e-9; });
        if (it == ref.end() || !fs::exists(it->path / "state.h5")) continue;
        std::size_t f = 0, fr = 0;
        const std::size_t n = counts(tf.path / "state.h5", f), nr = counts(it->path / "state.h5", fr);
        const bool ok = n < nr && f < fr;
        failures += !ok;
        ++common;
        std::printf("                %8.3f %10zu %10zu %12zu %12zu%s\n", tf.time, n, nr, f, fr, ok ? "" : "  <-- not fewer");
    }
    std::printf("  %d common times, %d with not fewer particles\n", common, failures);
    return failures || common < 5 ? 1 : 0;
}
} // namespace

int main(int argc, char** argv) {
    try {
        const std::string cmd = argc > 1 ? argv[1] : "";
        if (cmd == "hydrostatic" && argc == 7)
            return hydrostatic(argv[2], argv[3], std::stod(argv[4]), std::stod(argv[5]), std::stod(argv[6]));
        if (cmd == "front" && argc == 8)
            return front(argv[2], argv[3], std::stod(argv[4]), std::stod(argv[5]), std::stod(argv[6]), std::stod(argv[7]));
        if (cmd == "inside" && (argc == 7 || argc == 9)) {
            const int D = (argc - 3) / 2;
            double lo[3], hi[3];
            for (int k = 0; k < D; ++k) {
                lo[k] = std::stod(argv[3 + k]);
                hi[k] = std::stod(argv[3 + D + k]);
            }
            return D == 2 ? inside<2>(argv[2], lo, hi) : inside<3>(argv[2], lo, hi);
        }
        if (cmd == "hydrostaticTank" && (argc == 9 || argc == 11)) {
            const int D = argc == 9 ? 2 : 3;
            double lo[2], hi[2];
            for (int k = 0; k < D - 1; ++k) {
                lo[k] = std::stod(argv[6 + k]);
                hi[k] = std::stod(argv[6 + D - 1 + k]);
            }
            const double floorZ = std::stod(argv[argc - 1]);
            return D == 2 ? hydrostaticTank<2>(argv[2], argv[3], std::stod(argv[4]), std::stod(argv[5]), lo, hi, floorZ)
                          : hydrostaticTank<3>(argv[2], argv[3], std::stod(argv[4]), std::stod(argv[5]), lo, hi, floorZ);
        }
        if (cmd == "tankGap" && argc == 10) {
            double lo[3], hi[2];
            for (int k = 0; k < 3; ++k) lo[k] = std::stod(argv[4 + k]);
            for (int k = 0; k < 2; ++k) hi[k] = std::stod(argv[7 + k]);
            return tankGap(argv[2], argv[3], lo, hi, std::stod(argv[9]));
        }
        if (cmd == "mass" && argc == 3) return dimensionOf(argv[2]) == 2 ? mass<2>(argv[2]) : mass<3>(argv[2]);
        if (cmd == "sideThrust" && argc == 6) return sideThrust(argv[2], argv[3], argv[4], std::stod(argv[5]));
        if (cmd == "sideThrust" && argc == 8)
            return sideThrust(argv[2], argv[3], argv[4], std::stod(argv[5]), std::stod(argv[6]), std::stod(argv[7]));
        if (cmd == "forcesMatch" && argc == 5) return forcesMatch(argv[2], argv[3], std::stod(argv[4]));
        if (cmd == "tankForce" && argc == 6)
            return dimensionOf(argv[2]) == 2 ? tankForce<2>(argv[2], argv[3], argv[4], std::stod(argv[5]))
                                             : tankForce<3>(argv[2], argv[3], argv[4], std::stod(argv[5]));
        if (cmd == "excluded" && argc == 3)
            return dimensionOf(argv[2]) == 2 ? excluded<2>(argv[2]) : excluded<3>(argv[2]);
        if (cmd == "gap" && argc == 8)
            return gap(argv[2], argv[3], std::stod(argv[4]), std::stod(argv[5]), std::stod(argv[6]), std::stod(argv[7]));
        if (cmd == "fewerParticles" && argc == 4)
            return dimensionOf(argv[2]) == 2 ? fewerParticles<2>(argv[2], argv[3]) : fewerParticles<3>(argv[2], argv[3]);
        if (cmd == "massVR" && argc == 3) return dimensionOf(argv[2]) == 2 ? massVR<2>(argv[2]) : massVR<3>(argv[2]);
        if (cmd == "hydrostaticVR" && argc == 7)
            return hydrostaticVR(argv[2], argv[3], std::stod(argv[4]), std::stod(argv[5]), std::stod(argv[6]));
        if (cmd == "interfaceJump" && argc == 6)
            return interfaceJump(argv[2], argv[3], std::stod(argv[4]), argv[5]);
        if (cmd == "identical" && argc == 4)
            return stateFileDimension(argv[2]) == 2 ? identical<2>(argv[2], argv[3]) : identical<3>(argv[2], argv[3]);
        std::cerr << "usage: see the header of tests/cases/sphCheck.cpp\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "sphCheck: " << e.what() << "\n";
        return 2;
    }
}
