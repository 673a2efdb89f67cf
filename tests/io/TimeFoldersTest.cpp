// Time folder names, listing, <case>.pvd, purgeWrite and atomic text writes.

#include "io/TimeFolders.h"

#include "core/InputError.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;

namespace {

class TimeFoldersTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        root = fs::temp_directory_path() /
               ("sph_timefolders_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(root);
        caseDir = root / "damBreak";
        fs::create_directories(caseDir / "system");
        fs::create_directories(caseDir / "constant");
    }
    void TearDown() override { fs::remove_all(root); }

    void makeTime(const std::string& name, bool withVtp = true) {
        fs::create_directories(caseDir / name);
        if (withVtp) std::ofstream(caseDir / name / "particles.vtp") << "<VTKFile/>";
        std::ofstream(caseDir / name / "state.h5") << "x";
    }
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& f : listTimeFolders(caseDir)) out.push_back(f.path.filename());
        return out;
    }
    static std::string slurp(const fs::path& p) {
        std::ifstream in(p);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }

    fs::path root, caseDir;
};

bool noTmpFiles(const fs::path& dir) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        const std::string n = e.path().filename();
        if (n.find(".tmp") != std::string::npos) return false;
    }
    return true;
}

} // namespace

TEST(TimeName, GeneralFormatPrecision6) {
    EXPECT_EQ(timeName(0.0), "0");
    EXPECT_EQ(timeName(-0.0), "0");
    EXPECT_EQ(timeName(0.05), "0.05");
    EXPECT_EQ(timeName(0.1), "0.1");
    EXPECT_EQ(timeName(1.0), "1");
    EXPECT_EQ(timeName(1.25), "1.25");
    EXPECT_EQ(timeName(0.000125), "0.000125");
    EXPECT_EQ(timeName(1e-05), "1e-05");
    EXPECT_EQ(timeName(0.0001), "0.0001");
    EXPECT_EQ(timeName(10.0), "10");
    EXPECT_EQ(timeName(123456.0), "123456");
    EXPECT_EQ(timeName(1234567.0), "1.23457e+06");
    EXPECT_EQ(timeName(-0.5), "-0.5");
    EXPECT_EQ(timeName(2.0 / 3.0), "0.666667");
}

TEST(TimeName, RoundOffIsHidden) {
    EXPECT_EQ(timeName(0.1 + 0.2), "0.3");              // 0.30000000000000004
    EXPECT_EQ(timeName(0.7 + 0.1), "0.8");              // 0.7999999999999999
    EXPECT_EQ(timeName(0.9999999999), "1");
    EXPECT_EQ(timeName(2.0000000001), "2");
    EXPECT_EQ(timeName(0.1 + 0.2 - 0.3), "0");          // 5.55e-17
    double t = 0;
    for (int i = 0; i < 50; ++i) t += 0.02;             // 50 write intervals of 0.02
    EXPECT_EQ(timeName(t), "1");
    EXPECT_EQ(timeName(0.1234567891, 8), "0.12345679");
}

TEST(TimeName, ParseTimeName) {
    double t = -1;
    EXPECT_TRUE(parseTimeName("0", t));
    EXPECT_EQ(t, 0);
    EXPECT_TRUE(parseTimeName("0.05", t));
    EXPECT_EQ(t, 0.05);
    EXPECT_TRUE(parseTimeName("1e-05", t));
    EXPECT_EQ(t, 1e-05);
    EXPECT_TRUE(parseTimeName("-0.1", t));
    EXPECT_EQ(t, -0.1);
    for (const char* bad : {"", "0.orig", "system", "constant", "inf", "nan", " 1", "1 ", "+1",
                            "0x10", "1e", "postProcessing", "1.2.3"})
        EXPECT_FALSE(parseTimeName(bad, t)) << bad;
    // Names written by timeName parse back to (almost) the same value.
    for (double v : {0.0, 0.05, 1e-05, 1.25, 0.000125, 1234567.0}) {
        ASSERT_TRUE(parseTimeName(timeName(v), t));
        EXPECT_NEAR(t, v, 5e-6 * (1 + v));
    }
}

TEST_F(TimeFoldersTest, ListIgnoresNonNumeric) {
    for (const char* n : {"0", "0.1", "0.05", "1", "1e-05", "10", "0.orig", "0.2.bak", "log"})
        fs::create_directories(caseDir / n);
    std::ofstream(caseDir / "2") << "a file, not a folder";
    EXPECT_EQ(names(), (std::vector<std::string>{"0", "1e-05", "0.05", "0.1", "1", "10"}));
    const auto folders = listTimeFolders(caseDir);
    EXPECT_EQ(folders[1].time, 1e-05);
    EXPECT_EQ(folders.back().time, 10.0);
    EXPECT_THROW(listTimeFolders(root / "missingCase"), RunError);
}

TEST_F(TimeFoldersTest, PvdListsTimesWithParticles) {
    makeTime("0");
    makeTime("0.05");
    makeTime("0.1");
    makeTime("1e-05");
    makeTime("0.15", false);   // state.h5 only: not in the collection
    fs::create_directories(caseDir / "0.orig");
    std::ofstream(caseDir / "0.orig" / "particles.vtp") << "x";

    writePvd(caseDir);
    const fs::path pvd = caseDir / "damBreak.pvd";
    ASSERT_TRUE(fs::exists(pvd));
    EXPECT_EQ(pvdFile(caseDir), pvd);
    EXPECT_TRUE(noTmpFiles(caseDir));

    const std::string text = slurp(pvd);
    EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos) << text;
    EXPECT_NE(text.find("<Collection>"), std::string::npos) << text;
    EXPECT_NE(text.find("</VTKFile>"), std::string::npos) << text;

    std::regex ds("<DataSet\\s+timestep=\"([^\"]+)\"[^>]*\\sfile=\"([^\"]+)\"\\s*/>");
    std::vector<std::pair<double, std::string>> entries;
    for (std::sregex_iterator it(text.begin(), text.end(), ds), end; it != end; ++it)
        entries.emplace_back(std::stod((*it)[1]), (*it)[2]);
    ASSERT_EQ(entries.size(), 4u) << text;
    EXPECT_EQ(entries[0], (std::pair<double, std::string>{0.0, "0/particles.vtp"}));
    EXPECT_EQ(entries[1], (std::pair<double, std::string>{1e-05, "1e-05/particles.vtp"}));
    EXPECT_EQ(entries[2], (std::pair<double, std::string>{0.05, "0.05/particles.vtp"}));
    EXPECT_EQ(entries[3], (std::pair<double, std::string>{0.1, "0.1/particles.vtp"}));
    for (const auto& e : entries) EXPECT_TRUE(fs::exists(caseDir / e.second)) << e.second;

    // Rewritten as times are added; the case name comes from a path like "case/." too.
    makeTime("0.2");
    writePvd(caseDir / ".");
    EXPECT_NE(slurp(pvd).find("file=\"0.2/particles.vtp\""), std::string::npos);
    EXPECT_EQ(fs::weakly_canonical(pvdFile(caseDir / ".")), fs::weakly_canonical(pvd));
    EXPECT_TRUE(noTmpFiles(caseDir));
}

TEST_F(TimeFoldersTest, PvdRelativeCaseDir) {
    makeTime("0");
    const fs::path old = fs::current_path();
    fs::current_path(caseDir);
    writePvd(".");
    fs::current_path(old);
    EXPECT_TRUE(fs::exists(caseDir / "damBreak.pvd"));
}

TEST_F(TimeFoldersTest, PurgeKeepsNewestAndZero) {
    for (const char* n : {"0", "0.1", "0.2", "0.3", "0.4", "0.5"}) makeTime(n);
    fs::create_directories(caseDir / "0.orig");

    purgeTimeFolders(caseDir, 0);   // 0 = keep all
    EXPECT_EQ(names().size(), 6u);

    purgeTimeFolders(caseDir, 2);
    EXPECT_EQ(names(), (std::vector<std::string>{"0", "0.4", "0.5"}));
    EXPECT_TRUE(fs::exists(caseDir / "0.orig"));
    EXPECT_TRUE(fs::exists(caseDir / "system"));

    purgeTimeFolders(caseDir, 5);   // fewer than keep: nothing removed
    EXPECT_EQ(names(), (std::vector<std::string>{"0", "0.4", "0.5"}));

    purgeTimeFolders(caseDir, 1);
    EXPECT_EQ(names(), (std::vector<std::string>{"0", "0.5"}));
    writePvd(caseDir);
    const std::string text = slurp(caseDir / "damBreak.pvd");
    EXPECT_EQ(text.find("0.4/"), std::string::npos);
    EXPECT_NE(text.find("0.5/particles.vtp"), std::string::npos);
}

TEST_F(TimeFoldersTest, WriteTextAtomic) {
    const fs::path f = caseDir / "note.txt";
    writeTextAtomic(f, "first\n");
    EXPECT_EQ(slurp(f), "first\n");
    writeTextAtomic(f, "second, longer\n");
    EXPECT_EQ(slurp(f), "second, longer\n");
    EXPECT_TRUE(noTmpFiles(caseDir));
    writeTextAtomic(caseDir / "new" / "folder" / "f.txt", "made");   // folders are created
    EXPECT_EQ(slurp(caseDir / "new" / "folder" / "f.txt"), "made");
    std::ofstream(caseDir / "blocker") << "x";
    EXPECT_THROW(writeTextAtomic(caseDir / "blocker" / "f.txt", "x"), RunError);
    EXPECT_TRUE(noTmpFiles(caseDir));
}
