// `reference` of a function in controlDict (and in sphPostProcess -dict files): the three
// forms, the columns resolved against the data file's header, and bad input naming file,
// line, key and what was expected (docs/postprocessing.md).

#include "FunctionTestSupport.h"

#include "core/InputError.h"
#include "functions/FunctionDictionary.h"
#include "io/CaseDictionaries.h"

#include <gtest/gtest.h>

using namespace sphtest;

namespace {

// A case folder with the SPHERIC-2-like data file and a controlDict holding `functions`.
fs::path caseWith(const std::string& name, const std::string& functions) {
    const fs::path dir = freshDir("reference_" + name);
    writeText(dir / "constant" / "experiments" / "data.csv",
              "Time,P1,P2,H1,H2\n0,1,2,0.1,0.2\n0.001,1.5,2.5,0.11,0.21\n");
    writeText(dir / "constant" / "experiments" / "plain.txt", "# run three of the tests\n0 5\n1 6\n");
    writeText(dir / "system" / "controlDict", "endTime: 1\nwriteInterval: 0.1\nfunctions:\n" + functions);
    return dir;
}

ControlSettings read(const fs::path& dir) { return readControlDict(dir / "system" / "controlDict", 3); }

// The InputError of reading the case, checked for its file, line, key and text.
void expectError(const fs::path& dir, int line, const std::string& key, const std::string& text) {
    try {
        read(dir);
        ADD_FAILURE() << "no error for " << key;
    } catch (const InputError& e) {
        EXPECT_NE(e.file().find("controlDict"), std::string::npos) << e.what();
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_EQ(e.key(), key) << e.what();
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

const char* kGauges = "  gauges:\n"
                      "    type: waterHeight\n"
                      "    locations: [[0.5, 0.5, 0], [1, 0.5, 0], [1.5, 0.5, 0]]\n";

} // namespace

TEST(Reference, ColumnMapByHeaderNames) {
    const fs::path dir = caseWith("map", std::string(kGauges) +
        "    reference: {file: constant/experiments/data.csv, time: Time, columns: {H2: 1, H1: location0}, window: [0, 1.5]}\n");
    const auto c = read(dir);
    ASSERT_EQ(c.functions.size(), 1u);
    const auto& r = c.functions[0].reference;
    EXPECT_EQ(r.file, "constant/experiments/data.csv");
    EXPECT_EQ(r.timeColumn, 0);
    EXPECT_EQ(r.columns, (std::vector<int>{4, 3}));          // H2, H1 in the header's order
    EXPECT_EQ(r.series, (std::vector<int>{1, 0}));
    EXPECT_EQ(r.labels, (std::vector<std::string>{"H2", "H1"}));
    EXPECT_EQ(r.field, "hB");                                // waterHeight's first quantity
    EXPECT_EQ(r.window, (std::vector<double>{0, 1.5}));
    EXPECT_EQ(r.line, 7);
}

TEST(Reference, ShortFormListFormAndNumbers) {
    const fs::path dir = caseWith("forms",
        "  p1:\n    type: probes\n    fields: [U, p]\n    probeLocations: [[0.1, 0.1, 0.1], [0.2, 0.2, 0.2]]\n"
        "    reference: constant/experiments/plain.txt\n"
        "  p2:\n    type: probes\n    fields: [p]\n    probeLocations: [[0.1, 0.1, 0.1], [0.2, 0.2, 0.2]]\n"
        "    reference: {file: constant/experiments/data.csv, columns: [0, P2, 1]}\n"
        "  p3:\n    type: probes\n    fields: [p, U]\n    probeLocations: [[0.1, 0.1, 0.1], [0.2, 0.2, 0.2]]\n"
        "    reference: {file: constant/experiments/data.csv, time: 0, columns: {2: probe1}, field: U_z}\n"
        "  f:\n    type: forces\n    patches: [tank]\n"
        "    reference: {file: constant/experiments/data.csv, columns: {P1: 0}}\n");
    const auto c = read(dir);
    ASSERT_EQ(c.functions.size(), 4u);
    const auto& a = c.functions[0].reference;   // column 1 against probe 0, first quantity
    EXPECT_EQ(a.timeColumn, 0);
    EXPECT_EQ(a.columns, (std::vector<int>{1}));
    EXPECT_EQ(a.series, (std::vector<int>{0}));
    EXPECT_EQ(a.labels, (std::vector<std::string>{"column 1"}));   // no header line
    EXPECT_EQ(a.field, "U_x");
    const auto& b = c.functions[1].reference;   // [time, values...], the first panel
    EXPECT_EQ(b.columns, (std::vector<int>{2, 1}));
    EXPECT_EQ(b.series, (std::vector<int>{-1, -1}));
    EXPECT_EQ(b.labels, (std::vector<std::string>{"P2", "P1"}));
    const auto& d = c.functions[2].reference;
    EXPECT_EQ(d.columns, (std::vector<int>{2}));
    EXPECT_EQ(d.series, (std::vector<int>{1}));
    EXPECT_EQ(d.field, "U_z");
    EXPECT_EQ(c.functions[3].reference.field, "Fp_x");
    EXPECT_TRUE(c.functions[3].reference.window.empty());
}

TEST(Reference, BadInputNamesFileLineAndKey) {
    const std::string ref = std::string(kGauges) + "    reference:\n      file: constant/experiments/data.csv\n";
    // line numbers: 1 endTime, 2 writeInterval, 3 functions, 4 gauges, 5 type, 6 locations,
    // 7 reference, 8 file, 9 the next key
    expectError(caseWith("e1", ref + "      columns: {H9: 0}\n"), 9, "functions.gauges.reference.columns.H9",
                "one of Time, P1, P2, H1, H2");
    expectError(caseWith("e2", ref + "      columns: {H1: 3}\n"), 9, "functions.gauges.reference.columns.H1",
                "0..2 (or location0..location2)");
    expectError(caseWith("e3", ref + "      time: T\n"), 9, "functions.gauges.reference.time", "got 'T'");
    expectError(caseWith("e4", ref + "      field: p\n"), 9, "functions.gauges.reference.field",
                "hB, hL, got 'p'");
    expectError(caseWith("e5", ref + "      window: [1, 0.5]\n"), 9, "functions.gauges.reference.window",
                "to > from");
    expectError(caseWith("e6", ref + "      colums: {H1: 0}\n"), 9, "functions.gauges.reference.colums", "columns");
    expectError(caseWith("e7", ref + "      time: Time\n      columns: [0, 1]\n"), 10,
                "functions.gauges.reference.columns", "when `time` is given");
    expectError(caseWith("e8", ref + "      columns: {Time: 0}\n"), 9, "functions.gauges.reference.columns",
                "other than the time column Time");
    expectError(caseWith("e9", std::string(kGauges) + "    reference: constant/experiments/none.csv\n"), 7,
                "functions.gauges.reference", "not found");
    expectError(caseWith("e10", std::string(kGauges) + "    reference: [1, 2]\n"), 7, "functions.gauges.reference",
                "expected a data file, or a mapping");
    expectError(caseWith("e11", "  front:\n    type: surgeFront\n"
                                "    reference: {file: constant/experiments/data.csv, columns: {H1: 1}}\n"),
                6, "functions.front.reference.columns.H1", "expected 0 (function 'front' writes one series)");
}

TEST(Reference, DictFileUsesTheSameReader) {
    const fs::path dir = caseWith("dict", "");
    writeText(dir / "extra", std::string("gauges:\n  type: waterHeight\n  locations: [[0.5, 0.5, 0], [1, 0.5, 0]]\n") +
                                 "  reference: {file: constant/experiments/data.csv, time: Time, columns: {H2: 1}}\n");
    const auto defs = readFunctionDict(dir / "extra", 3, dir);
    ASSERT_EQ(defs.size(), 1u);
    EXPECT_EQ(defs[0].spec.reference.columns, (std::vector<int>{4}));
    EXPECT_EQ(defs[0].spec.reference.series, (std::vector<int>{1}));
    writeText(dir / "extra", "gauges:\n  type: waterHeight\n  locations: [[0.5, 0.5, 0]]\n"
                             "  reference: {file: constant/experiments/data.csv, columns: {H2: 1}}\n");
    try {
        readFunctionDict(dir / "extra", 3, dir);
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 4) << e.what();
        EXPECT_EQ(e.key(), "gauges.reference.columns.H2") << e.what();
    }
}
