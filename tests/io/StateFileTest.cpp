// state.h5: bit-exact round trip, extras and StateInfo entries, and clear errors.

#include "io/StateFile.h"

#include "core/InputError.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <fstream>
#include <random>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;

namespace {

class StateFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("sph_statefile_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Random particles, including awkward values: denormals, -0, huge and tiny magnitudes.
template <int D>
ParticleSet<D> randomParticles(std::size_t n, unsigned seed) {
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    std::uniform_int_distribution<int> t(0, 2), l(-1, 5);
    ParticleSet<D> ps;
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> x, v;
        for (int k = 0; k < D; ++k) {
            x[k] = u(gen) * 1e-3 + 1e3;
            v[k] = u(gen) / 3.0;
        }
        ps.push_back(x, v, 1000.0 + u(gen) / 7.0, 1e-4 * (1 + u(gen) / 11.0), 0.013 + u(gen) * 1e-5,
                     static_cast<ParticleType>(t(gen)),
                     static_cast<std::int64_t>(gen() >> 1) * (i % 2 ? 1 : -1),
                     static_cast<std::int8_t>(l(gen)));
    }
    if (n >= 3) {
        ps.rho[0] = 4.9e-324;     // smallest denormal
        ps.v[1][0] = -0.0;
        ps.mass[2] = 1.7976931348623157e308;
    }
    return ps;
}

template <int D>
void expectBitExact(const ParticleSet<D>& a, const ParticleSet<D>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (int k = 0; k < D; ++k) {
            ASSERT_TRUE(sameBits(a.x[i][k], b.x[i][k])) << "x " << i << " " << k;
            ASSERT_TRUE(sameBits(a.v[i][k], b.v[i][k])) << "v " << i << " " << k;
        }
        ASSERT_TRUE(sameBits(a.rho[i], b.rho[i])) << i;
        ASSERT_TRUE(sameBits(a.mass[i], b.mass[i])) << i;
        ASSERT_TRUE(sameBits(a.h[i], b.h[i])) << i;
        ASSERT_EQ(a.type[i], b.type[i]) << i;
        ASSERT_EQ(a.id[i], b.id[i]) << i;
        ASSERT_EQ(a.level[i], b.level[i]) << i;
    }
}

template <int D>
void roundTrip(const fs::path& dir, std::size_t n) {
    ParticleSet<D> ps = randomParticles<D>(n, 1234u + D);
    StateInfo info;
    info.time = 0.1 + 0.2;   // 0.30000000000000004
    info.step = 123456789012LL;
    info.deltaT = 1.0 / 3.0 * 1e-4;
    info.dimension = D;
    info.scalars = {{"c0", 34.3}, {"Hfluid", 0.6}, {"excluded", 3}, {"tiny", 5e-320}};
    info.strings = {{"kernel", "wendlandC2"}, {"schemes", "boundary: dbc\nunicode: \xc3\xa9"},
                    {"empty", ""}};

    std::mt19937_64 gen(99);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<ExtraArray> extras = {{"vPrev", D, {}}, {"rhoPrev", 1, {}}, {"a_tensor", 4, {}}};
    for (auto& e : extras) {
        e.data.resize(n * e.components);
        for (auto& d : e.data) d = u(gen) * 1e-7;
    }

    const fs::path file = dir / "0.3" / "state.h5";
    fs::create_directories(file.parent_path());
    writeStateFile<D>(file, ps, info, extras);
    ASSERT_TRUE(fs::exists(file));
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
    EXPECT_EQ(stateFileDimension(file), D);

    ParticleSet<D> back;
    StateInfo infoBack;
    std::vector<ExtraArray> extrasBack;
    readStateFile<D>(file, back, infoBack, &extrasBack);
    expectBitExact(ps, back);

    EXPECT_TRUE(sameBits(infoBack.time, info.time));
    EXPECT_EQ(infoBack.step, info.step);
    EXPECT_TRUE(sameBits(infoBack.deltaT, info.deltaT));
    EXPECT_EQ(infoBack.dimension, D);
    ASSERT_EQ(infoBack.scalars.size(), info.scalars.size());
    for (const auto& [k, v] : info.scalars) {
        ASSERT_TRUE(infoBack.scalars.count(k)) << k;
        EXPECT_TRUE(sameBits(infoBack.scalars.at(k), v)) << k;
    }
    EXPECT_EQ(infoBack.strings, info.strings);

    ASSERT_EQ(extrasBack.size(), extras.size());
    for (std::size_t e = 0; e < extras.size(); ++e) {
        EXPECT_EQ(extrasBack[e].name, extras[e].name);   // written order is kept
        EXPECT_EQ(extrasBack[e].components, extras[e].components);
        ASSERT_EQ(extrasBack[e].data.size(), extras[e].data.size());
        for (std::size_t i = 0; i < extras[e].data.size(); ++i)
            ASSERT_TRUE(sameBits(extrasBack[e].data[i], extras[e].data[i]));
    }

    // Reading without asking for extras still works; a second write replaces the file.
    ParticleSet<D> again;
    StateInfo info2;
    readStateFile<D>(file, again, info2);
    expectBitExact(ps, again);
    ps.resize(n / 2);
    writeStateFile<D>(file, ps, info);
    readStateFile<D>(file, again, info2, &extrasBack);
    EXPECT_EQ(again.size(), n / 2);
    EXPECT_TRUE(extrasBack.empty());
}

template <int D>
std::string readError(const fs::path& file) {
    ParticleSet<D> ps;
    ps.push_back(Vec<D>::zero(), Vec<D>::zero(), 1, 1, 1, ParticleType::fluid, 7);
    StateInfo info;
    info.time = 42;
    try {
        readStateFile<D>(file, ps, info);
    } catch (const RunError& e) {
        // A failed read leaves the caller's data untouched.
        EXPECT_EQ(ps.size(), 1u);
        EXPECT_EQ(ps.id[0], 7);
        EXPECT_EQ(info.time, 42);
        return e.what();
    }
    ADD_FAILURE() << "no RunError for " << file;
    return {};
}

} // namespace

TEST_F(StateFileTest, RoundTripBitExact2D) { roundTrip<2>(dir, 1000); }
TEST_F(StateFileTest, RoundTripBitExact3D) { roundTrip<3>(dir, 777); }

TEST_F(StateFileTest, EmptyParticleSet) {
    ParticleSet<2> ps;
    StateInfo info;
    info.time = 1.5;
    std::vector<ExtraArray> extras = {{"vPrev", 2, {}}};
    writeStateFile<2>(dir / "state.h5", ps, info, extras);
    ParticleSet<2> back = randomParticles<2>(5, 1);
    StateInfo infoBack;
    std::vector<ExtraArray> ex;
    readStateFile<2>(dir / "state.h5", back, infoBack, &ex);
    EXPECT_EQ(back.size(), 0u);
    EXPECT_EQ(infoBack.time, 1.5);
    ASSERT_EQ(ex.size(), 1u);
    EXPECT_EQ(ex[0].components, 2);
    EXPECT_TRUE(ex[0].data.empty());
}

TEST_F(StateFileTest, DimensionMismatch) {
    const fs::path file = dir / "state.h5";
    writeStateFile<3>(file, randomParticles<3>(10, 3), StateInfo{});
    EXPECT_EQ(stateFileDimension(file), 3);
    std::string msg = readError<2>(file);
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("3-D"), std::string::npos) << msg;
    EXPECT_NE(msg.find("2-D"), std::string::npos) << msg;
}

TEST_F(StateFileTest, MissingFile) {
    const fs::path file = dir / "nowhere" / "state.h5";
    std::string msg = readError<2>(file);
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
    EXPECT_THROW(stateFileDimension(file), RunError);
}

TEST_F(StateFileTest, NotAnHdf5File) {
    const fs::path file = dir / "state.h5";
    std::ofstream(file) << "this is not HDF5\n";
    std::string msg = readError<2>(file);
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("not an HDF5 file"), std::string::npos) << msg;
    EXPECT_THROW(stateFileDimension(file), RunError);
}

TEST_F(StateFileTest, TruncatedFile) {
    const fs::path file = dir / "state.h5";
    writeStateFile<2>(file, randomParticles<2>(5000, 4), StateInfo{});
    const auto size = fs::file_size(file);
    fs::resize_file(file, size / 2);
    std::string msg = readError<2>(file);
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
}

TEST_F(StateFileTest, CorruptedBytes) {
    const fs::path file = dir / "state.h5";
    writeStateFile<2>(file, randomParticles<2>(200, 5), StateInfo{});
    // Overwrite everything after the superblock with garbage: the reader must fail cleanly.
    {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(96);
        std::string junk(static_cast<std::size_t>(fs::file_size(file)) - 96, '\x5a');
        f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
    }
    std::string msg = readError<2>(file);
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
}

TEST_F(StateFileTest, WriteRejectsInconsistentInput) {
    const fs::path file = dir / "state.h5";
    ParticleSet<2> ps = randomParticles<2>(10, 6);
    ps.rho.pop_back();
    EXPECT_THROW(writeStateFile<2>(file, ps, StateInfo{}), RunError);

    ps = randomParticles<2>(10, 6);
    std::vector<ExtraArray> wrongSize = {{"vPrev", 2, std::vector<double>(19)}};
    EXPECT_THROW(writeStateFile<2>(file, ps, StateInfo{}, wrongSize), RunError);
    std::vector<ExtraArray> badName = {{"a/b", 1, std::vector<double>(10)}};
    EXPECT_THROW(writeStateFile<2>(file, ps, StateInfo{}, badName), RunError);
    std::vector<ExtraArray> twice = {{"a", 1, std::vector<double>(10)},
                                     {"a", 1, std::vector<double>(10)}};
    EXPECT_THROW(writeStateFile<2>(file, ps, StateInfo{}, twice), RunError);

    StateInfo reserved;
    reserved.scalars["time"] = 1;
    EXPECT_THROW(writeStateFile<2>(file, ps, reserved), RunError);
    StateInfo clash;
    clash.scalars["x"] = 1;
    clash.strings["x"] = "y";
    EXPECT_THROW(writeStateFile<2>(file, ps, clash), RunError);
    StateInfo wrongDim;
    wrongDim.dimension = 3;
    EXPECT_THROW(writeStateFile<2>(file, ps, wrongDim), RunError);

    EXPECT_FALSE(fs::exists(file));
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST_F(StateFileTest, UnwritableLocationThrowsAndLeavesNothing) {
    const fs::path blocker = dir / "file";
    std::ofstream(blocker) << "x";
    const fs::path file = blocker / "state.h5";   // parent is a regular file
    try {
        writeStateFile<2>(file, randomParticles<2>(3, 7), StateInfo{});
        FAIL() << "expected RunError";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename(), "file");
}

TEST_F(StateFileTest, NoTemporaryLeftBehind) {
    for (int i = 0; i < 3; ++i)
        writeStateFile<3>(dir / "state.h5", randomParticles<3>(50, 8 + i), StateInfo{});
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
    EXPECT_EQ(names, std::vector<std::string>{"state.h5"});
}

// Files edited behind the writer's back (another tool, a bad copy): sizes are validated.
TEST_F(StateFileTest, InconsistentContentsAreReported) {
    const fs::path file = dir / "state.h5";
    auto edit = [&](auto&& change) {
        writeStateFile<2>(file, randomParticles<2>(10, 9), StateInfo{});
        hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(f, 0);
        change(f);
        H5Fclose(f);
    };

    edit([](hid_t f) {
        hid_t a = H5Aopen(f, "nParticles", H5P_DEFAULT);
        std::int64_t n = 11;
        H5Awrite(a, H5T_NATIVE_INT64, &n);
        H5Aclose(a);
    });
    std::string msg = readError<2>(file);
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("shape"), std::string::npos) << msg;

    edit([](hid_t f) { H5Ldelete(f, "rho", H5P_DEFAULT); });
    msg = readError<2>(file);
    EXPECT_NE(msg.find("missing dataset 'rho'"), std::string::npos) << msg;

    edit([](hid_t f) { H5Adelete(f, "dimension"); });
    msg = readError<2>(file);
    EXPECT_NE(msg.find("missing attribute 'dimension'"), std::string::npos) << msg;
    EXPECT_THROW(stateFileDimension(file), RunError);

    edit([](hid_t f) {
        hsize_t dims[1] = {3};
        hid_t s = H5Screate_simple(1, dims, nullptr);
        hid_t g = H5Gopen2(f, "extra", H5P_DEFAULT);
        hid_t d = H5Dcreate2(g, "short", H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        H5Dclose(d);
        H5Gclose(g);
        H5Sclose(s);
    });
    {
        ParticleSet<2> ps;
        StateInfo info;
        std::vector<ExtraArray> ex;
        try {
            readStateFile<2>(file, ps, info, &ex);
            ADD_FAILURE() << "no RunError";
        } catch (const RunError& e) {
            EXPECT_NE(std::string(e.what()).find("/extra/short"), std::string::npos) << e.what();
        }
        EXPECT_NO_THROW(readStateFile<2>(file, ps, info));   // extras not asked for
    }

    // Fixed-length string attributes and integer scalars written by other tools are read.
    edit([](hid_t f) {
        hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, 5);
        H5Tset_strpad(t, H5T_STR_NULLPAD);
        hid_t s = H5Screate(H5S_SCALAR);
        hid_t a = H5Acreate2(f, "note", t, s, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, t, "abc\0\0");
        H5Aclose(a);
        hid_t b = H5Acreate2(f, "count", H5T_STD_I32LE, s, H5P_DEFAULT, H5P_DEFAULT);
        int v = 17;
        H5Awrite(b, H5T_NATIVE_INT, &v);
        H5Aclose(b);
        H5Sclose(s);
        H5Tclose(t);
    });
    ParticleSet<2> ps;
    StateInfo info;
    readStateFile<2>(file, ps, info);
    EXPECT_EQ(info.strings.at("note"), "abc");
    EXPECT_EQ(info.scalars.at("count"), 17.0);
}
