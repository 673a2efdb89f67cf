#include "Simulation.h"

#include "RunLog.h"
#include "core/InputError.h"
#include "integration/FluidSolver.h"
#include "integration/StabilityGuard.h"
#include "io/BoundaryElementsFile.h"
#include "io/BoundaryParticlesFile.h"
#include "io/RefinementDictionary.h"
#include "io/StateFile.h"
#include "io/TimeFolders.h"
#include "io/VtpWriter.h"
#include "functions/FunctionObjectList.h"
#include "geometry/SurfaceRegionMask.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sph {

namespace {

namespace fs = std::filesystem;

double scalar(const StateInfo& info, const std::string& name, const fs::path& file) {
    auto it = info.scalars.find(name);
    if (it == info.scalars.end())
        throw RunError(file.string() + ": attribute '" + name + "' missing (re-run sphPreProcess)");
    return it->second;
}

// The time folder to start from (DESIGN.md: startFrom latestTime | startTime).
fs::path startFolder(const CaseSettings& s) {
    const auto folders = listTimeFolders(s.caseDir);
    std::vector<TimeFolder> withState;
    for (const auto& f : folders)
        if (fs::exists(f.path / "state.h5")) withState.push_back(f);
    const fs::path controlDict = s.caseDir / "system" / "controlDict";
    if (withState.empty())
        throw InputError((s.caseDir / "0").string(), 0, "",
                         "no time folder with state.h5: run sphPreProcess -case " + s.caseDir.string() + " first");
    if (s.control.startFrom == StartFrom::latestTime) return withState.back().path;
    for (const auto& f : withState)
        if (timeName(f.time) == timeName(s.control.startTime)) return f.path;
    throw InputError(controlDict.string(), 0, "startTime",
                     "no time folder " + timeName(s.control.startTime) + " with state.h5 in the case");
}

template <int D>
Vec<D> toVec(const Vector3& a) {
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = a[k];
    return v;
}

struct WriteClock {
    double start, interval;
    // Index of the next write after time t (adjustableRunTime / runTime).
    double nextWriteTime(double t) const {
        const double k = std::floor((t - start) / interval + 1e-9);
        return start + (k + 1) * interval;
    }
};

// OpenFOAM's adjustDeltaT: reach the next write time in a whole number of nearly equal steps
// rather than one full step and a sliver (a sliver would look like a time-step collapse).
double adjustToWriteTime(double dt, double t, double tWrite) {
    const double remaining = tWrite - t;
    if (remaining <= 0) return dt;
    const double nSteps = remaining / dt;
    if (nSteps > 1e6) return dt;
    const double nWhole = std::max(1.0, std::ceil(nSteps - 1e-9));
    return remaining / nWhole;
}

// A per-particle vector field as a state.h5 extra (n x D) and back.
template <int D>
ExtraArray vectorExtra(const char* name, const std::vector<Vec<D>>& v) {
    ExtraArray e{name, D, {}};
    e.data.reserve(v.size() * D);
    for (const auto& vi : v)
        for (int k = 0; k < D; ++k) e.data.push_back(vi[k]);
    return e;
}
template <int D>
std::vector<Vec<D>> vectorsOf(const std::vector<double>& data) {
    std::vector<Vec<D>> v(data.size() / D);
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < D; ++k) v[i][k] = data[i * D + k];
    return v;
}

// INTEGRAL: the transport state of gamma written beside the particles (state.h5 /extra,
// docs/output-formats.md), so that a restart continues bit for bit. A state written without it
// (another wall method, an older version) starts with gamma exact on every particle.
template <int D>
void restoreIntegralTransport(IntegralBoundary<D>& b, const std::vector<std::int64_t>& ids, const std::vector<ExtraArray>& extras,
                              double evaluations, const fs::path& file) {
    const auto find = [&](const char* name, int components) -> const std::vector<double>& {
        for (const auto& e : extras)
            if (e.name == name && e.components == components) return e.data;
        throw RunError(file.string() + ": /extra/" + name + " with " + std::to_string(components) +
                       " component(s) is missing (an INTEGRAL run writes it; a restart needs it)");
    };
    const auto& gamma = find("integralGamma", 1);
    const auto& grad = find("integralGradGamma", D);
    const auto& x = find("integralPosition", D);
    const auto& h = find("integralH", 1);
    const auto& seen = find("integralSeen", 1);
    typename IntegralBoundary<D>::TransportState ts;
    ts.evaluations = std::int64_t(evaluations);
    // the state file checked each extra's size: n * components
    ts.gamma.assign(gamma.begin(), gamma.end());
    ts.h.assign(h.begin(), h.end());
    ts.gradGamma = vectorsOf<D>(grad);
    ts.position = vectorsOf<D>(x);
    for (double f : seen) ts.seen.push_back(f != 0);
    b.setTransportState(ids, ts);
}

template <int D>
class Run {
public:
    Run(const CaseSettings& s, const fs::path& startDir) : s_(s) {
        const fs::path file = startDir / "state.h5";
        ParticleSet<D> particles;
        std::vector<ExtraArray> extras;
        readStateFile<D>(file, particles, info_, &extras);
        const std::vector<std::int64_t> fileIds = particles.id;   // the order of the extras
        time_ = info_.time;
        step_ = info_.step;

        const auto& eos = s.physics.equationOfState;
        PhysicsParameters<D> prm;
        prm.rho0 = s.physics.rho0;
        prm.gamma = eos.gamma;
        const double g = std::sqrt(s.physics.gravity[0] * s.physics.gravity[0] + s.physics.gravity[1] * s.physics.gravity[1] +
                                   s.physics.gravity[2] * s.physics.gravity[2]);
        prm.c0 = eos.c0Auto ? eos.coefSound * std::sqrt(g * scalar(info_, "Hfluid", file)) : eos.c0;
        if (!(prm.c0 > 0))
            throw InputError((s.caseDir / "constant" / "physicalProperties").string(), 0, "equationOfState.c0",
                             "c0: auto needs gravity and a water depth; give c0 explicitly");
        prm.B = prm.c0 * prm.c0 * prm.rho0 / prm.gamma;
        // What this run uses (c0 may differ from sphPreProcess' if physicalProperties changed):
        // written time folders and the function objects see the solver's values.
        info_.scalars["c0"] = prm.c0;
        info_.scalars["B"] = prm.B;
        info_.scalars["rho0"] = prm.rho0;
        info_.scalars["gamma"] = prm.gamma;
        prm.gravity = toVec<D>(s.physics.gravity);
        const double dp = scalar(info_, "dp", file);
        prm.h = s.schemes.hOverDp * dp;
        // With variable resolution split and merged fluid particles carry their own h: only the
        // walls must still have the base one.
        for (std::size_t i = 0; i < particles.size(); ++i)
            if ((!s.refinement || particles.type[i] != std::uint8_t(ParticleType::fluid)) &&
                std::fabs(particles.h[i] - prm.h) > 1e-12 * prm.h)
                throw InputError((s.caseDir / "system" / "sphSchemes").string(), 0, "hOverDp",
                                 "particles in " + file.string() + " carry h = " + std::to_string(particles.h[i]) +
                                     " but hOverDp * dp = " + std::to_string(prm.h) + ": re-run sphPreProcess");
        prm.eta2 = 0.01 * prm.h * prm.h;
        prm.alpha = s.physics.viscosity.alpha;
        prm.nu = s.physics.viscosity.nu;
        prm.delta = s.schemes.delta;

        DomainBox<D> domain;
        const char* axis[3] = {"X", "Y", "Z"};
        for (int k = 0; k < D; ++k) {
            domain.lo[k] = scalar(info_, std::string("domainMin") + axis[k], file);
            domain.hi[k] = scalar(info_, std::string("domainMax") + axis[k], file);
        }

        solver_ = std::make_unique<FluidSolver<D>>(std::move(particles), prm, s.schemes, s.physics.viscosity, domain,
                                                   s.control.maxCo);
        if (s.schemes.boundary == BoundaryType::lust) {   // LUST: the walls' signed-distance grid
            const fs::path bp = s.caseDir / "constant" / "boundaryParticles.h5";
            if (!fs::exists(bp))
                throw RunError(bp.string() + " is missing: boundary lust needs the wall normals (re-run sphPreProcess)");
            solver_->setLustWalls(readBoundaryParticles<D>(bp), dp);
        }
        if (s.schemes.boundary == BoundaryType::integral) {   // INTEGRAL: the walls' boundary elements
            const fs::path be = s.caseDir / "constant" / "boundaryElements";
            if (!fs::exists(be))
                throw RunError(be.string() + " is missing: boundary integral needs the wall boundary elements (re-run sphPreProcess)");
            // gamma exactly every 10 evaluations in 2-D, every 20 in 3-D (the exact gamma costs more than a transport step),
            // transported in between (error 5e-5 over 60 steps: IntegralBoundaryTest)
            // (boundary/IntegralBoundary.h, docs/boundary-conditions.md "INTEGRAL").
            solver_->setIntegralWalls(readBoundaryElements<D>(be), s.schemes, s.physics.viscosity, D == 2 ? 10 : 20, dp);
        }
        if (s.refinement) {   // system/refinementDict: the variable-h loop and the adapt step
            // distanceTo regions: the wall patches' particle ids (state string wallPatches)
            RefinementSettings refinement = *s.refinement;
            std::vector<std::string> bodyNames;
            if (s.preProcess)
                for (const auto& b : s.preProcess->bodies) bodyNames.push_back(b.name);
            const auto wp = info_.strings.find("wallPatches");
            const auto bp = info_.strings.find("bodyPatches");   // distanceTo a body: its particle ids
            const fs::path refinementDict = s.caseDir / "system" / "refinementDict";
            resolveRefinementTargets(refinement, refinementDict, wp == info_.strings.end() ? std::string() : wp->second,
                                     bodyNames, bp == info_.strings.end() ? std::string() : bp->second, 0.5 * dp);
            // surface regions: their signed-distance grids (cells dp/2, reaching the hysteresis
            // margin, one base kernel support, beyond the region: ResolutionAdapter.h)
            geometry::buildSurfaceRegionMasks(refinement, refinementDict, s.caseDir, D, 0.5 * dp,
                                              solver_->forceModel().support(), refinementNotes_);
            solver_->enableRefinement(refinement, s.schemes, s.physics.viscosity,
                                      prm.rho0 * std::pow(dp, double(D)));
            // the wall surface for the clearance test at splitting (adaptivity/SplittingWallClearance.h)
            const fs::path bpFile = s.caseDir / "constant" / "boundaryParticles.h5";
            if (fs::exists(bpFile)) solver_->setRefinementWalls(readBoundaryParticles<D>(bpFile), dp);
        }
        for (auto& e : extras) {
            if (e.name == "verletPreviousVelocity" && e.components == D) {
                solver_->verletPreviousVelocity() = vectorsOf<D>(e.data);
            } else if (e.name == "verletPreviousDensity") {
                solver_->verletPreviousDensity() = e.data;
            }
        }
        if (auto it = info_.scalars.find("verletStep"); it != info_.scalars.end())
            solver_->verletStepCounter() = std::int64_t(it->second);
        if (auto* b = solver_->integral(); b && info_.scalars.count("integralEvaluations"))
            restoreIntegralTransport(*b, fileIds, extras, info_.scalars.at("integralEvaluations"), file);
        if (auto it = info_.scalars.find("dtInitial"); it != info_.scalars.end()) dtInitial_ = it->second;
        if (auto it = info_.strings.find("excludedIds"); it != info_.strings.end()) {
            std::istringstream in(it->second);
            std::vector<std::int64_t> ids;
            for (std::int64_t id; in >> id;) ids.push_back(id);
            solver_->setExcludedIds(std::move(ids));
        }
        startDir_ = startDir;
        FunctionContext fctx = makeFunctionContext(s, info_);
        functions_ = std::make_unique<FunctionObjectList<D>>(s.control.functions, fctx);
    }

    int run() {
        auto& out = std::cout;
        const auto& c = s_.control;
        const auto& P = solver_->particles();
        const auto& prm = solver_->parameters();
        out << describe(s_) << "\n";
        out << "Starting from " << startDir_.string() << " (Time = " << time_ << ", step " << step_ << ")\n"
            << "Particles: " << P.size() << " (fluid " << P.count(ParticleType::fluid) << ", wall "
            << P.count(ParticleType::wall) << ")\n"
            << "Resolved: h = " << prm.h << " m, c0 = " << prm.c0 << " m/s, B = " << prm.B << " Pa\n"
            << "Force model: " << solver_->forceModel().name() << " (support " << solver_->forceModel().support()
            << " m), boundary " << (s_.schemes.boundary == BoundaryType::lust ? "LUST" : s_.schemes.boundary == BoundaryType::integral ? "INTEGRAL" : "DBC") << ", time scheme " << toString(solver_->scheme()) << "\n"
#ifdef _OPENMP
            << "Threads: " << omp_get_max_threads() << "\n"
#endif
            << std::flush;
        if (const auto* a = solver_->adapter()) {
            const auto& r = *s_.refinement;
            out << "Variable resolution: maxLevel " << r.maxLevel << ", " << r.regions.size() << " region(s), stencil "
                << a->plan().stencil.name << " (" << a->plan().stencil.size() << " daughters, eps " << a->plan().eps
                << ", alpha " << a->plan().alpha << ", E* " << a->plan().Estar << "), coalescing "
                << (r.coalescing ? "on" : "off") << ", hysteresis margin " << a->hysteresisMargin() << " m\n";
            // splitting: {placement: lattice, levelAlpha: [...]} replace eps h and the one alpha
            // (E* above is then the stencil's, not what the daughters get)
            if (a->plan().latticeOffset > 0)
                out << "    daughters on the lattice of half the mother's spacing (placement: lattice), not at eps h\n";
            if (!a->plan().levelAlpha.empty()) {
                out << "    alpha per level:";
                for (std::size_t k = 0; k < a->plan().levelAlpha.size(); ++k)
                    out << (k ? ", " : " ") << "level " << k + 1 << " " << a->plan().levelAlpha[k];
                out << "\n";
            }
            out << "    smoothing length: ";
            if (r.relaxSmoothingLength)
                out << "relaxed towards the graded volume h (gradient " << r.smoothingLengthGradient << ", tau "
                    << r.smoothingLengthTau << " h0/c0)\n";
            else
                out << "daughters keep alpha h (smoothingLength: {relax: false})\n";
            for (const auto& note : refinementNotes_) out << "    " << note << "\n";
            if (a->wallDistance().empty())
                out << "Warning: no wall surface (constant/boundaryParticles.h5 missing or no walls): particles "
                       "next to a wall split without the wall clearance test\n";
            else
                out << "Wall clearance at splitting: daughters of level 1 keep " << a->wallClearance(1)
                    << " m from the walls\n";
            // A fresh run refines its initial particles before the first step (one level per
            // pass); a restart starts from a state that was adapted before it was written.
            if (step_ == 0) {
                AdaptCounts total;
                for (int pass = 0; pass < r.maxLevel; ++pass) {
                    const AdaptCounts c = solver_->adapt(time_);
                    total.splits += c.splits;
                    total.merges += c.merges;
                    total.heldAtWall = c.heldAtWall;   // the last pass: the particles still held
                }
                out << "Initial refinement: " << total.splits << " split(s), " << total.heldAtWall
                    << " held by the wall clearance; " << levelLine() << "\n";
            }
        }
        out << "\nStarting time loop\n\n" << std::flush;
        const double initialMass = solver_->mass();
        functions_->execute(time_, solver_->particles());

        WriteClock wc{c.startTime, c.writeInterval};
        double nextWrite = wc.nextWriteTime(time_);
        const std::int64_t stepAtStart = step_;
        const double timeAtStart = time_;
        const double tEnd = c.endTime;
        const double tol = 1e-12 * std::max(1.0, std::fabs(tEnd));
        double lastDt = info_.deltaT;
        double lastProgress = clock_.clockTime();

        while (time_ < tEnd - tol) {
            const double dtAllowed = solver_->prepareStep();
            if (dtInitial_ <= 0) dtInitial_ = dtAllowed;
            if (auto f = checkTimeStep(dtAllowed, dtInitial_, c.guard)) return stop(*f, /*restore*/ false);

            double dt = c.deltaTAuto ? dtAllowed : c.deltaT;
            if (c.writeControl == WriteControl::adjustableRunTime) dt = adjustToWriteTime(dt, time_, std::min(nextWrite, tEnd));
            else if (time_ + dt > tEnd) dt = tEnd - time_;

            solver_->advance(dt);
            const double tNew = time_ + dt;
            ++step_;
            lastDt = dt;
            if (auto f = checkParticles(solver_->particles(), prm.rho0, c.guard)) return stop(*f, /*restore*/ true);
            time_ = tNew;
            const AdaptCounts adapted = solver_->adapt(time_);   // variable resolution only
            splitsSinceWrite_ += adapted.splits;
            mergesSinceWrite_ += adapted.merges;

            bool write = false;
            if (c.writeControl == WriteControl::timeStep) {
                write = step_ % std::int64_t(std::llround(c.writeInterval)) == 0;
            } else if (time_ >= nextWrite - 1e-9 * c.writeInterval) {
                if (c.writeControl == WriteControl::adjustableRunTime) time_ = nextWrite;  // no drift
                write = true;
                nextWrite = wc.nextWriteTime(time_);
            }
            if (time_ >= tEnd - tol) write = true;
            functions_->execute(time_, solver_->particles());

            if (write) {
                writeTime(lastDt);
                const double clock = clock_.clockTime();
                const double done = (time_ - timeAtStart) / std::max(tEnd - timeAtStart, 1e-300);
                out << "Time = " << timeName(time_) << "\n"
                    << "deltaT = " << lastDt << "  steps = " << step_ << "  particles = " << solver_->particles().size()
                    << "  excluded = " << solver_->excludedIds().size() << "\n"
                    << "ExecutionTime = " << std::setprecision(4) << clock_.executionTime() << " s  ClockTime = "
                    << std::setprecision(4) << clock << " s  (" << std::setprecision(3) << 100 * done << " %, about "
                    << formatDuration(done > 0 ? clock * (1 - done) / done : 0) << " left)\n";
                if (solver_->adapter()) {
                    out << "Adaptivity: " << splitsSinceWrite_ << " split(s), " << mergesSinceWrite_
                        << " merge(s) since the last write; " << levelLine() << "\n";
                    splitsSinceWrite_ = mergesSinceWrite_ = 0;
                }
                out << "\n"
                    << std::setprecision(6) << std::flush;  // the log is followed while it runs
                lastProgress = clock;
            } else if (clock_.clockTime() - lastProgress > 30) {
                lastProgress = clock_.clockTime();
                out << "  ... Time = " << time_ << ", step " << step_ << ", deltaT = " << dt << std::endl;
            }
            if (solver_->lastExcludedCount() > 0)
                out << "  excluded " << solver_->lastExcludedCount() << " particle(s) that left the domain at Time = "
                    << time_ << " (total " << solver_->excludedIds().size() << ")\n";
        }

        functions_->end();
        const double finalMass = solver_->mass();
        out << "Mass: initial " << std::setprecision(12) << initialMass << " kg, final " << finalMass
            << " kg (change from excluded particles only)\n"
            << std::setprecision(6);
        if (const auto* b = solver_->integral())   // boundary: integral
            out << "INTEGRAL walls: " << b->elements().size() << " boundary elements, gamma exact every "
                << b->anchorEvery() << " evaluation(s); impermeability safeguard (within dp/4 of a wall) acted "
                << b->repelledCount() << " time(s) (particle x evaluation)\n";
        TimingBreakdown tb;
        tb.neighbours = solver_->timings().neighbours;
        tb.interactions = solver_->timings().interactions;
        tb.integration = solver_->timings().integration;
        tb.adaptivity = solver_->timings().adaptivity;
        tb.io = ioSeconds_;
        tb.total = clock_.clockTime();
        printTimingBreakdown(out, tb, step_ - stepAtStart, solver_->particles().size());
        out << "\nEnd\n";
        return 0;
    }

private:
    // "fluid per level: 0: n0, 1: n1, ..." (variable resolution).
    std::string levelLine() const {
        std::ostringstream o;
        o << "fluid per level:";
        const auto counts = solver_->adapter()->levelCounts(solver_->particles());
        for (std::size_t l = 0; l < counts.size(); ++l) o << (l ? ", " : " ") << l << ": " << counts[l];
        return o.str();
    }

    void writeTime(double lastDt) {
        const auto t0 = std::chrono::steady_clock::now();
        const fs::path dir = s_.caseDir / timeName(time_);
        fs::create_directories(dir);
        solver_->updatePressure();
        const auto& P = solver_->particles();
        if (s_.control.writeHdf5) {
            StateInfo info = info_;
            info.time = time_;
            info.step = step_;
            info.deltaT = lastDt;
            info.dimension = D;
            info.scalars["dtInitial"] = dtInitial_;
            info.scalars["excluded"] = double(solver_->excludedIds().size());
            info.scalars["verletStep"] = double(solver_->verletStepCounter());
            std::ostringstream ids;
            for (auto id : solver_->excludedIds()) ids << id << ' ';
            info.strings["excludedIds"] = ids.str();
            info.strings["schemes"] = solver_->forceModel().name() + (s_.schemes.boundary == BoundaryType::lust ? ", LUST, " : s_.schemes.boundary == BoundaryType::integral ? ", INTEGRAL, " : ", DBC, ") + toString(solver_->scheme());
            std::vector<ExtraArray> extras;
            if (!solver_->verletPreviousVelocity().empty()) {
                extras.push_back(vectorExtra<D>("verletPreviousVelocity", solver_->verletPreviousVelocity()));
                extras.push_back(ExtraArray{"verletPreviousDensity", 1, solver_->verletPreviousDensity()});
            }
            if (const auto* b = solver_->integral()) {   // INTEGRAL: gamma's transport state
                const auto ts = b->transportState(P.id);
                info.scalars["integralEvaluations"] = double(ts.evaluations);
                extras.push_back(ExtraArray{"integralGamma", 1, ts.gamma});
                extras.push_back(vectorExtra<D>("integralGradGamma", ts.gradGamma));
                extras.push_back(vectorExtra<D>("integralPosition", ts.position));
                extras.push_back(ExtraArray{"integralH", 1, ts.h});
                extras.push_back(ExtraArray{"integralSeen", 1, std::vector<double>(ts.seen.begin(), ts.seen.end())});
            }
            writeStateFile<D>(dir / "state.h5", P, info, extras);
        }
        if (s_.control.writeVtk) writeParticlesVtp<D>(dir / "particles.vtp", P, solver_->pressure());
        purgeTimeFolders(s_.caseDir, s_.control.purgeWrite);
        if (s_.control.writeVtk) writePvd(s_.caseDir);  // after the purge: list what remains
        ioSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }

    int stop(const GuardFailure& f, bool restore) {
        const double tFail = time_;        // the step that failed started here
        const std::int64_t stepFail = step_;
        if (restore) {
            solver_->restoreStepStart();
            --step_;                           // the state is again the one before that step
        }
        // time_ is still the start of the failed step: that is the last good state.
        writeTime(s_.control.deltaTAuto ? 0 : s_.control.deltaT);
        const std::string msg = describe(f, D, stepFail, tFail) + "; last good state written to " +
                                (s_.caseDir / timeName(time_)).string();
        std::cout << "\n--> FATAL: " << msg << "\n";
        std::cerr << "sphFoam: " << msg << "\n";
        return 2;
    }

    const CaseSettings& s_;
    StateInfo info_;
    std::unique_ptr<FluidSolver<D>> solver_;
    std::unique_ptr<FunctionObjectList<D>> functions_;
    fs::path startDir_;
    double time_ = 0;
    std::int64_t step_ = 0;
    double dtInitial_ = 0;
    double ioSeconds_ = 0;
    std::size_t splitsSinceWrite_ = 0, mergesSinceWrite_ = 0;
    std::vector<std::string> refinementNotes_;   // surface regions' grids, for the log
    RunClock clock_;
};

} // namespace

int runSimulation(const CaseSettings& s) {
#ifdef _OPENMP
    if (s.control.threads > 0) omp_set_num_threads(s.control.threads);
#endif
    const fs::path start = startFolder(s);
    const int dim = stateFileDimension(start / "state.h5");
    if (dim != s.physics.dimension)
        throw InputError((s.caseDir / "constant" / "physicalProperties").string(), 0, "dimension",
                         "dimension " + std::to_string(s.physics.dimension) + " but " + (start / "state.h5").string() +
                             " holds a " + std::to_string(dim) + "-D state: re-run sphPreProcess");
    if (dim == 2) return Run<2>(s, start).run();
    return Run<3>(s, start).run();
}

} // namespace sph
