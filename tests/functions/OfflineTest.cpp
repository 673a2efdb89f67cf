// Runtime (FunctionObjectList::execute on the in-memory particles) and offline
// (sphPostProcess's runOffline over stored state.h5) give the same values at the same times;
// restarts continue without gap or repeat; -time selections; -dict files; bad input.

#include "FunctionTestSupport.h"

#include "core/InputError.h"
#include "functions/FunctionDictionary.h"
#include "functions/FunctionObjectList.h"
#include "functions/OfflinePostProcess.h"
#include "functions/SampleSchedule.h"
#include "functions/TimeSelection.h"
#include "io/CaseDictionaries.h"
#include "io/StateFile.h"
#include "io/TimeFolders.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

using namespace sphtest;

namespace {

const char* kControlDict = R"(endTime: 1
writeInterval: 0.1
functions:
  probes1:
    type: probes
    fields: [p, U, rho]
    probeLocations: [[0.5, 0.3], [0.5, 0.8], [1.2, 0.05]]
  gauges:
    type: waterHeight
    locations: [[0.5, 0], [1.5, 0]]
    sampleInterval: 0.05
)";

// A case with three stored times of a slowly changing tank; returns the particle sets.
std::vector<ParticleSet<2>> writeCase(const fs::path& dir, const std::string& controlDict = kControlDict) {
    writeText(dir / "system" / "controlDict", controlDict);
    writeText(dir / "system" / "sphSchemes", "kernel: wendlandC2\nhOverDp: 1.3\n");
    writeText(dir / "constant" / "physicalProperties",
              "dimension: 2\nrho0: 1000\ngravity: [0, -9.81]\n"
              "equationOfState: {type: tait, gamma: 7, c0: auto, coefSound: 10}\n");
    Tank<2> t;
    const auto base = t.build();
    const auto ctx = t.context(dir);
    std::vector<ParticleSet<2>> sets;
    for (int k = 0; k < 3; ++k) {
        ParticleSet<2> P = base;
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (P.type[i] != 0) continue;
            P.x[i][0] += 0.004 * k * (P.x[i][1] / t.H);
            P.v[i][0] = 0.1 * k * P.x[i][1];
            P.rho[i] *= 1 + 0.0005 * k;
        }
        StateInfo info;
        info.time = 0.1 * k;
        info.step = 10 * k;
        info.dimension = 2;
        info.scalars = {{"dp", t.dp},   {"h", t.hOverDp * t.dp}, {"B", t.B},
                        {"rho0", kRho0}, {"gamma", kGamma},       {"Hfluid", t.H},
                        {"domainMinX", ctx.domainMin[0]}, {"domainMinY", ctx.domainMin[1]}, {"domainMinZ", 0.0},
                        {"domainMaxX", ctx.domainMax[0]}, {"domainMaxY", ctx.domainMax[1]}, {"domainMaxZ", 0.0}};
        const fs::path folder = dir / timeName(info.time);
        fs::create_directories(folder);
        writeStateFile<2>(folder / "state.h5", P, info);
        sets.push_back(std::move(P));
    }
    return sets;
}

std::string slurp(const fs::path& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace

TEST(Offline, RuntimeAndOfflineGiveTheSameValuesAtTheSameTimes) {
    const fs::path dir = freshDir("same");
    const auto sets = writeCase(dir);
    const fs::path runtimeCopy = dir.parent_path() / (dir.filename().string() + "_runtime");
    fs::remove_all(runtimeCopy);
    {
        // What sphFoam does: the list from controlDict, executed on the in-memory particles.
        const CaseSettings cs = readCase(dir, true, false);
        ParticleSet<2> P0;
        StateInfo info0;
        readStateFile<2>(dir / "0" / "state.h5", P0, info0);
        FunctionListOptions opt;
        opt.quiet = true;
        FunctionObjectList<2> list(cs.control.functions, makeFunctionContext(cs, info0), opt);
        for (int k = 0; k < 3; ++k) list.execute(0.1 * k, sets[k]);
        list.end();
        fs::rename(dir / "postProcessing", runtimeCopy);
    }
    for (const char* fn : {"probes1", "gauges"}) {
        OfflineRequest r;
        r.caseDir = dir;
        r.function = fn;
        std::ostringstream log;
        const OfflineResult res = runOffline(r, log);
        EXPECT_EQ(res.timesProcessed, 3u);
        EXPECT_EQ(res.outputDir, dir / "postProcessing" / fn / "0");
        EXPECT_NE(log.str().find("Time = 0.2"), std::string::npos);
        for (const auto& f : res.files) {
            const std::string a = slurp(runtimeCopy / fn / "0" / f), b = slurp(res.outputDir / f);
            EXPECT_FALSE(a.empty()) << f;
            EXPECT_EQ(a, b) << fn << "/" << f;
        }
    }
    // The values themselves are the physics: the first probe at rest is hydrostatic at t = 0.
    const auto rows = csvRows(dir / "postProcessing" / "probes1" / "0" / "p.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_NEAR(rows[0].values[0], kRho0 * kG * 0.3, 0.02 * kRho0 * kG * 0.3);
    EXPECT_TRUE(std::isnan(rows[0].values[1]));   // in air
    EXPECT_TRUE(std::isnan(rows[0].values[2]));   // on the dry floor
    fs::remove_all(runtimeCopy);
}

TEST(Offline, TimeSelectionWritesIntoTheFirstSelectedTime) {
    const fs::path dir = freshDir("timesel");
    writeCase(dir);
    OfflineRequest r;
    r.caseDir = dir;
    r.function = "gauges";
    r.times = parseTimeSelection("0.1:");
    std::ostringstream log;
    const OfflineResult res = runOffline(r, log);
    EXPECT_EQ(res.outputDir, dir / "postProcessing" / "gauges" / "0.1");
    const auto rows = dataRows(res.outputDir / "height.dat");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_DOUBLE_EQ(rows[0].time, 0.1);
    EXPECT_DOUBLE_EQ(rows[1].time, 0.2);
}

TEST(Offline, BadRequestsWriteNothing) {
    const fs::path dir = freshDir("bad");
    writeCase(dir);
    std::ostringstream log;
    OfflineRequest r;
    r.caseDir = dir;
    r.function = "nope";
    try {
        runOffline(r, log);
        FAIL();
    } catch (const PostProcessError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.find('\n'), std::string::npos);
        EXPECT_NE(m.find("unknown function 'nope'"), std::string::npos) << m;
        EXPECT_NE(m.find("probes1, gauges"), std::string::npos) << m;
    }
    r.function = "gauges";
    r.times = parseTimeSelection("5:");
    EXPECT_THROW(runOffline(r, log), PostProcessError);
    EXPECT_FALSE(fs::exists(dir / "postProcessing"));

    // A probe outside the domain: the error names controlDict, the function and the point.
    std::string cd = kControlDict;
    cd.replace(cd.find("[1.2, 0.05]"), 11, "[9.5, 0.05]");
    writeText(dir / "system" / "controlDict", cd);
    r.function = "probes1";
    r.times = {};
    try {
        runOffline(r, log);
        FAIL();
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("controlDict"), std::string::npos) << m;
        EXPECT_NE(m.find("probes1"), std::string::npos) << m;
        EXPECT_NE(m.find("(9.5 0.05)"), std::string::npos) << m;
    }
    EXPECT_FALSE(fs::exists(dir / "postProcessing"));
}

TEST(Offline, DictFileWithSurgeFrontAndReference) {
    const fs::path dir = freshDir("dict");
    writeCase(dir);
    writeText(dir / "constant" / "experiments" / "front.txt", "title line\ntime front\n0.1 1.2\n0.2 1.4\n");
    writeText(dir / "system" / "extraFunctions",
              "front:\n  type: surgeFront\n  reference: {file: constant/experiments/front.txt, columns: [0, 1]}\n"
              "p2:\n  type: probes\n  fields: [p]\n  probeLocations: [[0.5, 0.2]]\n");
    const auto defs = readFunctionDict(dir / "system" / "extraFunctions", 2, dir);
    ASSERT_EQ(defs.size(), 2u);
    EXPECT_EQ(defs[0].spec.type, "surgeFront");
    const auto& ref = defs[0].spec.reference;
    EXPECT_EQ(ref.file, "constant/experiments/front.txt");
    EXPECT_EQ(ref.timeColumn, 0);
    EXPECT_EQ(ref.columns, (std::vector<int>{1}));
    EXPECT_EQ(ref.series, (std::vector<int>{-1}));       // list form: the first panel
    EXPECT_EQ(ref.labels, (std::vector<std::string>{"front"}));
    EXPECT_EQ(ref.field, "x");
    EXPECT_TRUE(defs[1].spec.reference.file.empty());

    OfflineRequest r;
    r.caseDir = dir;
    r.function = "front";
    r.dictFile = "system/extraFunctions";     // relative to the case
    std::ostringstream log;
    const OfflineResult res = runOffline(r, log);
    const auto rows = dataRows(res.outputDir / "front.dat");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_NEAR(rows[0].values[0], 1.0, 1e-6);
    EXPECT_GT(rows[2].values[0], rows[0].values[0]);

    // Unknown keys and missing reference files are errors naming the file and the key.
    writeText(dir / "bad1", "f:\n  type: surgeFront\n  colour: red\n");
    EXPECT_THROW(readFunctionDict(dir / "bad1", 2, dir), InputError);
    writeText(dir / "bad2", "f:\n  type: surgeFront\n  reference: {file: nothere.txt}\n");
    EXPECT_THROW(readFunctionDict(dir / "bad2", 2, dir), InputError);
    writeText(dir / "bad3", "f:\n  type: probes\n  fields: [T]\n  probeLocations: [[0, 0]]\n");
    EXPECT_THROW(readFunctionDict(dir / "bad3", 2, dir), InputError);
}

namespace {

// Every sample time of a function over all its start-time folders, in order.
std::vector<double> allTimes(const fs::path& functionDir, const std::string& file) {
    std::vector<std::pair<double, fs::path>> folders;
    for (const auto& e : fs::directory_iterator(functionDir)) {
        double t = 0;
        if (parseTimeName(e.path().filename().string(), t)) folders.emplace_back(t, e.path());
    }
    std::sort(folders.begin(), folders.end());
    std::vector<double> times;
    for (const auto& f : folders)
        for (const auto& r : dataRows(f.second / file)) times.push_back(r.time);
    return times;
}

} // namespace

TEST(Restart, ContinuesWithoutGapOrRepeatedTime) {
    Tank<2> t;
    const auto P = t.build();
    FunctionObjectSpec every;
    every.name = "every";
    every.type = "waterHeight";
    every.locations = {{0.5, 0, 0}};
    FunctionObjectSpec coarse;
    coarse.name = "coarse";
    coarse.type = "probes";
    coarse.fields = {"p"};
    coarse.locations = {{0.5, 0.3, 0}};
    coarse.sampleInterval = 0.1;
    const std::vector<FunctionObjectSpec> specs = {every, coarse};
    FunctionListOptions opt;
    opt.quiet = true;
    auto stepTime = [](int k) { return 0.03 * k; };

    // A run from `first` to `last` step, as sphFoam: once at the start time, then every step.
    auto run = [&](const fs::path& dir, int first, int last) {
        FunctionObjectList<2> list(specs, t.context(dir, stepTime(first)), opt);
        list.execute(stepTime(first), P);
        for (int k = first + 1; k <= last; ++k) list.execute(stepTime(k), P);
    };
    const fs::path straight = freshDir("straight");
    run(straight, 0, 33);
    for (int restartAt : {17, 19}) {     // 0.51 was a sample of `coarse`, 0.57 was not
        const fs::path dir = freshDir("restart" + std::to_string(restartAt));
        run(dir, 0, restartAt);
        run(dir, restartAt, 33);
        EXPECT_TRUE(fs::is_directory(dir / "postProcessing" / "every" / timeName(stepTime(restartAt))));
        for (const auto& [name, file] : {std::pair<std::string, std::string>{"every", "height.dat"}, {"coarse", "p"}}) {
            const auto a = allTimes(straight / "postProcessing" / name, file);
            const auto b = allTimes(dir / "postProcessing" / name, file);
            EXPECT_EQ(a, b) << name << " restarted at step " << restartAt;
            EXPECT_EQ(std::set<double>(b.begin(), b.end()).size(), b.size()) << "repeated time in " << name;
        }
    }
    // `coarse` sampled the first step at or after each multiple of 0.1.
    const auto c = allTimes(straight / "postProcessing" / "coarse", "p");
    ASSERT_EQ(c.size(), 10u);
    for (std::size_t i = 0; i < c.size(); ++i) {
        EXPECT_GE(c[i], 0.1 * double(i) - 1e-9);
        EXPECT_LT(c[i], 0.1 * double(i) + 0.03 - 1e-9);
    }
    // A run restarted from the same start time again replaces that folder (no appending).
    run(straight, 0, 33);
    EXPECT_EQ(allTimes(straight / "postProcessing" / "every", "height.dat").size(), 34u);
}

TEST(Schedule, IntervalsAndPreviousSamples) {
    SampleSchedule every;
    EXPECT_TRUE(every.due(0));
    every.taken(0);
    EXPECT_FALSE(every.due(0));
    EXPECT_TRUE(every.due(1e-6));
    SampleSchedule s(0.1, 0.31);          // the previous run's last sample at 0.31
    EXPECT_DOUBLE_EQ(s.next(), 0.4);
    EXPECT_FALSE(s.due(0.35));
    EXPECT_TRUE(s.due(0.4 - 1e-12));      // round-off below the grid point counts
    EXPECT_TRUE(s.due(0.43));
    SampleSchedule fresh(0.1);
    EXPECT_TRUE(fresh.due(0.37));         // a fresh run samples its start time
}

TEST(TimeSelection, OpenFoamSyntax) {
    std::vector<TimeFolder> f;
    for (double t : {0.0, 0.1, 0.2, 0.5, 1.0, 1.5}) f.push_back({t, timeName(t)});
    auto names = [&](const std::string& s, bool latest = false, bool noZero = false) {
        TimeSelection sel = s.empty() ? TimeSelection{} : parseTimeSelection(s);
        sel.latestTime = latest;
        sel.noZero = noZero;
        std::string out;
        for (const auto& t : selectTimes(f, sel)) out += (out.empty() ? "" : " ") + t.path.string();
        return out;
    };
    EXPECT_EQ(names("0.2:1.0"), "0.2 0.5 1");
    EXPECT_EQ(names("0.5"), "0.5");
    EXPECT_EQ(names("0.45"), "0.5");          // the nearest stored time
    EXPECT_EQ(names(":0.5"), "0 0.1 0.2 0.5");
    EXPECT_EQ(names("0.5:"), "0.5 1 1.5");
    EXPECT_EQ(names("0,1:"), "0 1 1.5");
    EXPECT_EQ(names(""), "0 0.1 0.2 0.5 1 1.5");
    EXPECT_EQ(names("", true), "1.5");
    EXPECT_EQ(names(":0.2", false, true), "0.1 0.2");
    EXPECT_EQ(names("2:3"), "");
    for (const char* bad : {"", "abc", "1:0.5", "0.1:0.2:0.3", "0.1,", "nan"})
        EXPECT_THROW(parseTimeSelection(bad), std::invalid_argument) << bad;
}
