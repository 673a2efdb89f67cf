// system/refinementDict's smoothingLength: {relax, gradient} (io/RefinementDictionary.cpp,
// adaptivity/SmoothingLengthGrading.h): the documented defaults when absent, the values when
// given, kept but not read in a switched-off dictionary, and every kind of bad input an
// InputError naming the file, the line and the key.
#include "io/RefinementDictionary.h"

#include "core/InputError.h"

#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;

namespace {

struct TempFile {
    fs::path file;
    explicit TempFile(const std::string& text) {
        static int counter = 0;
        const fs::path dir = fs::temp_directory_path() /
                             ("sph-refinement-h-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::remove_all(dir);
        fs::create_directories(dir / "system");
        file = dir / "system" / "refinementDict";
        std::ofstream(file) << text;
    }
    ~TempFile() { fs::remove_all(file.parent_path().parent_path()); }
};

const std::string kHead =
    "maxLevel: 1\n"                                                  // 1
    "regions:\n"                                                     // 2
    "  a: {box: {min: [0, 0], max: [1, 1]}, level: 1}\n";            // 3

} // namespace

TEST(RefinementSmoothingLength, DefaultsAndValues) {
    {
        TempFile t(kHead);
        const auto s = readRefinementDict(t.file, 2);
        ASSERT_TRUE(s.has_value());
        EXPECT_FALSE(s->relaxSmoothingLength);   // default: alpha h kept (docs/variable-resolution.md)
        EXPECT_EQ(s->smoothingLengthGradient, 0.2);
        EXPECT_EQ(s->smoothingLengthTau, 5);
    }
    {
        TempFile t(kHead + "smoothingLength: {relax: true}\n");
        const auto s = readRefinementDict(t.file, 2);
        ASSERT_TRUE(s.has_value());
        EXPECT_TRUE(s->relaxSmoothingLength);
        EXPECT_EQ(s->smoothingLengthGradient, 0.2);
    }
    {
        TempFile t(kHead + "smoothingLength: {relax: true, gradient: 0.35, tau: 200}\n");
        const auto s = readRefinementDict(t.file, 2);
        ASSERT_TRUE(s.has_value());
        EXPECT_EQ(s->smoothingLengthGradient, 0.35);
        EXPECT_EQ(s->smoothingLengthTau, 200);
    }
    {   // a switched-off dictionary may keep the key (not validated: not read)
        TempFile t(kHead + "smoothingLength: {relax: true}\nenabled: false\n");
        EXPECT_FALSE(readRefinementDict(t.file, 2).has_value());
    }
}

TEST(RefinementSmoothingLength, BadInputNamesFileLineAndKey) {
    struct Bad {
        const char* what;
        std::string line4;
        const char* key;
        const char* says;
    };
    const std::vector<Bad> bad = {
        {"relax not a bool", "smoothingLength: {relax: maybe}", "smoothingLength.relax", "true"},
        {"gradient zero", "smoothingLength: {relax: true, gradient: 0}", "smoothingLength.gradient", "(0, 1]"},
        {"gradient above 1", "smoothingLength: {relax: true, gradient: 1.5}", "smoothingLength.gradient", "(0, 1]"},
        {"gradient not a number", "smoothingLength: {relax: true, gradient: steep}", "smoothingLength.gradient", "number"},
        {"unknown key", "smoothingLength: {relax: true, rate: 5}", "smoothingLength.rate", "unknown"},
        {"tau not positive", "smoothingLength: {relax: true, tau: 0}", "smoothingLength.tau", "> 0"},
        {"not a mapping", "smoothingLength: true", "smoothingLength", "mapping"},
    };
    for (const auto& b : bad) {
        TempFile t(kHead + b.line4 + "\n");
        try {
            readRefinementDict(t.file, 2);
            ADD_FAILURE() << b.what << ": accepted";
        } catch (const InputError& e) {
            const std::string msg = e.what();
            EXPECT_EQ(e.file(), t.file.string()) << b.what;
            EXPECT_EQ(e.line(), 4) << b.what << ": " << msg;
            EXPECT_NE(msg.find(b.key), std::string::npos) << b.what << ": " << msg;
            EXPECT_NE(msg.find(b.says), std::string::npos) << b.what << ": " << msg;
        }
    }
}
