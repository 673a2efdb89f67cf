// The written files, parsed by a reader written here (not the library's): OpenFOAM probes
// layout, OpenFOAM-dev interfaceHeight height.dat, front.dat, the .csv twins, nan.

#include "FunctionTestSupport.h"

#include "functions/FunctionObjectList.h"

#include <gtest/gtest.h>

#include <regex>

using namespace sphtest;

namespace {

std::string rstrip(std::string s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
    return s;
}

struct Written {
    fs::path dir;
    std::vector<FunctionObjectSpec> specs;
};

// Runs probes (p, U, rho, h, level), waterHeight and surgeFront on the still tank at two times.
Written writeAll(const std::string& name) {
    Tank<2> t;
    const auto P = t.build();
    Written w;
    w.dir = freshDir(name);
    FunctionObjectSpec pr;
    pr.name = "probes1";
    pr.type = "probes";
    pr.fields = {"p", "U", "rho", "h", "level"};
    pr.locations = {{0.5, 0.3, 0}, {0.5, 0.8, 0}};
    FunctionObjectSpec wh;
    wh.name = "gauges";
    wh.type = "waterHeight";
    wh.locations = {{0.5, 0, 0}, {1.5, 0.1, 0}};
    FunctionObjectSpec sf;
    sf.name = "front";
    sf.type = "surgeFront";
    w.specs = {pr, wh, sf};
    FunctionListOptions opt;
    opt.quiet = true;
    FunctionObjectList<2> list(w.specs, t.context(w.dir), opt);
    list.execute(0, P);
    list.execute(0.05, P);
    list.end();
    return w;
}

} // namespace

TEST(Formats, ProbesFileIsTheOpenFoamLayout) {
    const Written w = writeAll("fmt_probes");
    const fs::path d = w.dir / "postProcessing" / "probes1" / "0";
    for (const char* f : {"p", "U", "rho", "h", "level", "p.csv", "U.csv", "rho.csv", "h.csv", "level.csv"})
        EXPECT_TRUE(fs::is_regular_file(d / f)) << f;
    EXPECT_FALSE(fs::exists(d / "p.dat"));          // OpenFOAM probes files have no extension

    const auto lines = readLines(d / "p");
    ASSERT_EQ(lines.size(), 6u);
    EXPECT_EQ(lines[0], "# Probe 0 (0.5 0.3 0)");
    EXPECT_EQ(lines[1], "# Probe 1 (0.5 0.8 0)");
    // '#', "Probe" right-aligned in 12, then one 13-wide right-aligned column per probe.
    EXPECT_EQ(lines[2], "#       Probe             0             1");
    EXPECT_EQ(lines[3], "#        Time");
    // Rows: the time right-aligned in 13, then ' ' + 13-wide columns; in air: nan.
    EXPECT_EQ(lines[4].substr(0, 13), "            0");
    EXPECT_EQ(lines[5].substr(0, 13), "         0.05");
    const auto t = tokens(lines[4]);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_NEAR(number(t[1]), kRho0 * kG * 0.3, 0.02 * kRho0 * kG * 0.3);
    EXPECT_EQ(t[2], "nan");
    EXPECT_EQ(lines[4].size(), 13u + 2 * 14u);

    // Vectors are (x y z), three components also in 2-D.
    const auto u = readLines(d / "U");
    ASSERT_EQ(u.size(), 6u);
    std::smatch m;
    const std::regex vec(R"(^\s*0\s+\((\S+) (\S+) (\S+)\)\s+\((\S+) (\S+) (\S+)\)$)");
    ASSERT_TRUE(std::regex_match(u[4], m, vec)) << u[4];
    EXPECT_EQ(m[1].str(), "0");
    EXPECT_EQ(m[3].str(), "0");
    EXPECT_EQ(m[4].str(), "nan");

    std::string header;
    const auto rows = csvRows(d / "p.csv", &header);
    EXPECT_EQ(header, "Time [s],p probe 0 [Pa],p probe 1 [Pa]");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].time, 0.05);
    EXPECT_NEAR(rows[0].values[0], number(t[1]), 1e-3);   // the twin holds more digits
    EXPECT_TRUE(std::isnan(rows[0].values[1]));
    csvRows(d / "U.csv", &header);
    EXPECT_EQ(header, "Time [s],U_x probe 0 [m/s],U_y probe 0 [m/s],U_z probe 0 [m/s],"
                      "U_x probe 1 [m/s],U_y probe 1 [m/s],U_z probe 1 [m/s]");
    csvRows(d / "rho.csv", &header);
    EXPECT_EQ(header, "Time [s],rho probe 0 [kg/m^3],rho probe 1 [kg/m^3]");
    csvRows(d / "level.csv", &header);
    EXPECT_EQ(header, "Time [s],level probe 0 [-],level probe 1 [-]");
}

TEST(Formats, HeightDatIsTheInterfaceHeightLayout) {
    const Written w = writeAll("fmt_height");
    const fs::path d = w.dir / "postProcessing" / "gauges" / "0";
    const auto lines = readLines(d / "height.dat");
    ASSERT_EQ(lines.size(), 6u + 2u);   // 6 header lines, 2 samples
    EXPECT_EQ(lines[0], "# Location 0 : (0.5 0 0)");
    EXPECT_EQ(lines[1], "# Location 1 : (1.5 0.1 0)");
    EXPECT_EQ(lines[2], "# hB         : Interface height above the boundary");
    EXPECT_EQ(lines[3], "# hL         : Interface height above the location");
    EXPECT_EQ(tokens(lines[4]), (std::vector<std::string>{"#", "Location", "0", "1"}));
    EXPECT_EQ(lines[4].substr(0, 14), "# Location   0");
    EXPECT_EQ(rstrip(lines[5]), "# Time       hB            hL            hB            hL");
    const std::regex sci(R"(^-?\d\.\d{6}e[+-]\d{2}$)");
    for (int r : {6, 7}) {
        const auto t = tokens(lines[r]);
        ASSERT_EQ(t.size(), 5u) << lines[r];
        for (int k = 1; k < 5; ++k) EXPECT_TRUE(std::regex_match(t[k], sci)) << t[k];
    }
    const auto rows = dataRows(d / "height.dat");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_NEAR(rows[0].values[0], 0.6, 0.01);     // hB at the column
    EXPECT_NEAR(rows[0].values[1], 0.6, 0.01);     // hL: the location is on the floor
    EXPECT_NEAR(rows[0].values[2], 0.0, 0.01);     // dry floor
    EXPECT_NEAR(rows[0].values[3], rows[0].values[2] - 0.1, 1e-6);   // 0.1 above the floor

    std::string header;
    csvRows(d / "height.csv", &header);
    EXPECT_EQ(header, "Time [s],hB location 0 [m],hL location 0 [m],hB location 1 [m],hL location 1 [m]");
    const auto pos = dataRows(d / "position.dat");
    ASSERT_EQ(pos.size(), 2u);
    ASSERT_EQ(pos[0].values.size(), 6u);
    EXPECT_NEAR(pos[0].values[0], 0.5, 1e-9);
    EXPECT_NEAR(pos[0].values[1], rows[0].values[0], 1e-6);
}

TEST(Formats, FrontDat) {
    const Written w = writeAll("fmt_front");
    const fs::path d = w.dir / "postProcessing" / "front" / "0";
    const auto lines = readLines(d / "front.dat");
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0].substr(0, 14), "# x          :");
    EXPECT_EQ(rstrip(lines[1]), "# Time       x");
    const auto rows = dataRows(d / "front.dat");
    EXPECT_NEAR(rows[0].values.at(0), 1.0, 1e-6);
    std::string header;
    csvRows(d / "front.csv", &header);
    EXPECT_EQ(header, "Time [s],x front [m]");
}
