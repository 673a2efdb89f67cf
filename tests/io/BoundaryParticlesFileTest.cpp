// constant/boundaryParticles.h5: written and read back exactly; wrong dimension, missing and
// corrupt files are RunErrors naming the file; no temporary file is left behind.

#include "io/BoundaryParticlesFile.h"

#include "core/InputError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;

namespace {

class BoundaryParticlesFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("sph_bp_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

template <int D>
BoundaryParticleData<D> sample(std::size_t n) {
    BoundaryParticleData<D> d;
    for (std::size_t i = 0; i < n; ++i) {
        d.id.push_back(std::int64_t(i));
        Vec<D> v = Vec<D>::zero();
        const double a = 0.37 * double(i);   // an arbitrary unit vector
        v[0] = std::cos(a);
        v[1] = std::sin(a);
        d.normal.push_back(v);
        d.distance.push_back(0.005 * double(i % 7) + 1.0 / 3.0);
    }
    return d;
}

template <int D>
void roundTrip(const fs::path& file, std::size_t n) {
    const BoundaryParticleData<D> d = sample<D>(n);
    writeBoundaryParticles<D>(file, d);
    const BoundaryParticleData<D> r = readBoundaryParticles<D>(file);
    ASSERT_EQ(r.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(r.id[i], d.id[i]);
        for (int k = 0; k < D; ++k) EXPECT_EQ(r.normal[i][k], d.normal[i][k]);   // doubles: exact
        EXPECT_EQ(r.distance[i], d.distance[i]);
    }
}

} // namespace

TEST_F(BoundaryParticlesFileTest, RoundTrip2D) { roundTrip<2>(dir / "constant" / "boundaryParticles.h5", 101); }
TEST_F(BoundaryParticlesFileTest, RoundTrip3D) { roundTrip<3>(dir / "boundaryParticles.h5", 57); }
TEST_F(BoundaryParticlesFileTest, Empty) { roundTrip<3>(dir / "boundaryParticles.h5", 0); }

TEST_F(BoundaryParticlesFileTest, OnlyTheFileIsLeft) {
    writeBoundaryParticles<2>(dir / "boundaryParticles.h5", sample<2>(5));
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename());
    EXPECT_EQ(left, std::vector<std::string>{"boundaryParticles.h5"});
}

TEST_F(BoundaryParticlesFileTest, WrongDimensionMissingCorrupt) {
    const fs::path file = dir / "boundaryParticles.h5";
    writeBoundaryParticles<2>(file, sample<2>(5));
    auto expectError = [&](const fs::path& f, const std::string& part) {
        try {
            readBoundaryParticles<3>(f);
            FAIL() << "expected RunError for " << part;
        } catch (const RunError& e) {
            const std::string w = e.what();
            EXPECT_NE(w.find(f.string()), std::string::npos) << w;
            EXPECT_NE(w.find(part), std::string::npos) << w;
        }
    };
    expectError(file, "2-D");
    expectError(dir / "none.h5", "does not exist");
    std::ofstream(dir / "bad.h5") << "not hdf5";
    expectError(dir / "bad.h5", "not an HDF5 file");
}

TEST_F(BoundaryParticlesFileTest, MismatchedArraysAreRefused) {
    BoundaryParticleData<3> d = sample<3>(4);
    d.distance.pop_back();
    EXPECT_THROW(writeBoundaryParticles<3>(dir / "b.h5", d), RunError);
    EXPECT_FALSE(fs::exists(dir / "b.h5"));
}
