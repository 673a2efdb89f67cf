// particles.vtp read back with VTK's own XML reader.

#include "io/VtpWriter.h"

#include "core/InputError.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;

namespace {

class VtpWriterTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("sph_vtp_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

template <int D>
ParticleSet<D> someParticles(std::size_t n, std::vector<Real>& p) {
    std::mt19937 gen(42);
    std::uniform_real_distribution<double> u(0, 1);
    ParticleSet<D> ps;
    p.clear();
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> x, v;
        for (int k = 0; k < D; ++k) {
            x[k] = u(gen) * 4.0;
            v[k] = u(gen) - 0.5;
        }
        ps.push_back(x, v, 1000 + u(gen), 0.1 + u(gen), 0.013, static_cast<ParticleType>(i % 3),
                     static_cast<std::int64_t>(i) * 1000000007LL, static_cast<std::int8_t>(i % 4));
        p.push_back(9810 * u(gen) - 100);
    }
    return ps;
}

struct ReadBack {
    vtkNew<vtkXMLPolyDataReader> reader;
    vtkPolyData* poly = nullptr;
    explicit ReadBack(const fs::path& file) {
        reader->SetFileName(file.c_str());
        reader->Update();
        poly = reader->GetOutput();
    }
    vtkDataArray* array(const char* name) { return poly->GetPointData()->GetArray(name); }
};

template <int D>
void checkFile(const fs::path& dir, std::size_t n) {
    std::vector<Real> p;
    ParticleSet<D> ps = someParticles<D>(n, p);
    const fs::path file = dir / "0.05" / "particles.vtp";
    fs::create_directories(file.parent_path());
    writeParticlesVtp<D>(file, ps, p);
    ASSERT_TRUE(fs::exists(file));

    // Binary appended, raw (not base64), uncompressed.
    {
        std::ifstream in(file, std::ios::binary);
        std::string head(4096, '\0');
        in.read(head.data(), static_cast<std::streamsize>(head.size()));
        EXPECT_NE(head.find("<AppendedData encoding=\"raw\">"), std::string::npos);
        EXPECT_NE(head.find("type=\"PolyData\""), std::string::npos);
        EXPECT_EQ(head.find("compressor="), std::string::npos);
    }

    ReadBack rb(file);
    ASSERT_NE(rb.poly, nullptr);
    ASSERT_EQ(rb.poly->GetNumberOfPoints(), static_cast<vtkIdType>(n));
    EXPECT_EQ(rb.poly->GetNumberOfVerts(), static_cast<vtkIdType>(n));
    EXPECT_EQ(rb.poly->GetNumberOfCells(), static_cast<vtkIdType>(n));

    const char* names[] = {"U", "p", "rho", "mass", "h", "type", "id", "level"};
    const int comps[] = {3, 1, 1, 1, 1, 1, 1, 1};
    EXPECT_EQ(rb.poly->GetPointData()->GetNumberOfArrays(), 8);
    for (int a = 0; a < 8; ++a) {
        vtkDataArray* arr = rb.array(names[a]);
        ASSERT_NE(arr, nullptr) << names[a];
        EXPECT_EQ(arr->GetNumberOfComponents(), comps[a]) << names[a];
        EXPECT_EQ(arr->GetNumberOfTuples(), static_cast<vtkIdType>(n)) << names[a];
    }
    EXPECT_EQ(rb.array("id")->GetDataType(), VTK_TYPE_INT64);
    EXPECT_EQ(rb.array("type")->GetDataType(), VTK_TYPE_UINT8);
    EXPECT_EQ(rb.array("level")->GetDataType(), VTK_TYPE_INT8);

    for (std::size_t i = 0; i < n; ++i) {
        const vtkIdType j = static_cast<vtkIdType>(i);
        double x[3];
        rb.poly->GetPoint(j, x);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(x[k], k < D ? ps.x[i][k] : 0.0);   // points are doubles: exact
            const double u = rb.array("U")->GetComponent(j, k);
            EXPECT_FLOAT_EQ(u, k < D ? ps.v[i][k] : 0.0);
        }
        EXPECT_FLOAT_EQ(rb.array("p")->GetComponent(j, 0), p[i]);
        EXPECT_FLOAT_EQ(rb.array("rho")->GetComponent(j, 0), ps.rho[i]);
        EXPECT_FLOAT_EQ(rb.array("mass")->GetComponent(j, 0), ps.mass[i]);
        EXPECT_FLOAT_EQ(rb.array("h")->GetComponent(j, 0), ps.h[i]);
        EXPECT_EQ(rb.array("type")->GetComponent(j, 0), ps.type[i]);
        EXPECT_EQ(static_cast<std::int64_t>(rb.array("id")->GetComponent(j, 0)), ps.id[i]);
        EXPECT_EQ(rb.array("level")->GetComponent(j, 0), ps.level[i]);
    }

    // Each vertex cell holds exactly its own point.
    vtkCellArray* verts = rb.poly->GetVerts();
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    for (vtkIdType c = 0; c < static_cast<vtkIdType>(n); ++c) {
        verts->GetCellAtId(c, npts, pts);
        ASSERT_EQ(npts, 1);
        ASSERT_EQ(pts[0], c);
    }

    // Only particles.vtp is left in the folder.
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(file.parent_path()))
        left.push_back(e.path().filename());
    EXPECT_EQ(left, std::vector<std::string>{"particles.vtp"});
}

} // namespace

TEST_F(VtpWriterTest, ReadBack2D) { checkFile<2>(dir, 503); }
TEST_F(VtpWriterTest, ReadBack3D) { checkFile<3>(dir, 211); }

TEST_F(VtpWriterTest, EmptySet) {
    ParticleSet<2> ps;
    std::vector<Real> p;
    writeParticlesVtp<2>(dir / "particles.vtp", ps, p);
    ReadBack rb(dir / "particles.vtp");
    EXPECT_EQ(rb.poly->GetNumberOfPoints(), 0);
}

TEST_F(VtpWriterTest, OverflowingValuesBecomeInfinite) {
    std::vector<Real> p;
    ParticleSet<3> ps = someParticles<3>(3, p);
    p[0] = 1e300;
    p[1] = -1e300;
    writeParticlesVtp<3>(dir / "particles.vtp", ps, p);
    ReadBack rb(dir / "particles.vtp");
    EXPECT_TRUE(std::isinf(rb.array("p")->GetComponent(0, 0)));
    EXPECT_LT(rb.array("p")->GetComponent(1, 0), 0);
    EXPECT_TRUE(std::isinf(rb.array("p")->GetComponent(1, 0)));
}

TEST_F(VtpWriterTest, Rewrite) {
    std::vector<Real> p;
    ParticleSet<2> ps = someParticles<2>(20, p);
    writeParticlesVtp<2>(dir / "particles.vtp", ps, p);
    ps.resize(7);
    p.resize(7);
    writeParticlesVtp<2>(dir / "particles.vtp", ps, p);
    ReadBack rb(dir / "particles.vtp");
    EXPECT_EQ(rb.poly->GetNumberOfPoints(), 7);
}

TEST_F(VtpWriterTest, Errors) {
    std::vector<Real> p;
    ParticleSet<2> ps = someParticles<2>(5, p);
    p.pop_back();
    EXPECT_THROW(writeParticlesVtp<2>(dir / "particles.vtp", ps, p), RunError);
    p.push_back(0);

    const fs::path blocker = dir / "blocker";
    std::ofstream(blocker) << "x";
    const fs::path file = blocker / "particles.vtp";   // parent is a regular file
    try {
        writeParticlesVtp<2>(file, ps, p);
        FAIL() << "expected RunError";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();   // one line
    }
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename());
    EXPECT_EQ(left, std::vector<std::string>{"blocker"});
}

// sphPreProcess's wallNormal / wallDistance arrays: extra point arrays after the standard ones.
TEST_F(VtpWriterTest, ExtraPointArrays) {
    std::vector<Real> p;
    ParticleSet<3> ps = someParticles<3>(9, p);
    std::vector<VtpPointArray> extra(2);
    extra[0].name = "wallNormal";
    extra[0].components = 3;
    extra[1].name = "wallDistance";
    for (std::size_t i = 0; i < 9; ++i) {
        for (int k = 0; k < 3; ++k) extra[0].values.push_back(k == int(i % 3) ? 1.0 : 0.0);
        extra[1].values.push_back(0.01 * double(i));
    }
    writeParticlesVtp<3>(dir / "particles.vtp", ps, p, extra);
    ReadBack rb(dir / "particles.vtp");
    ASSERT_EQ(rb.poly->GetNumberOfPoints(), 9);
    EXPECT_EQ(rb.poly->GetPointData()->GetNumberOfArrays(), 10);
    ASSERT_NE(rb.array("wallNormal"), nullptr);
    ASSERT_NE(rb.array("wallDistance"), nullptr);
    EXPECT_EQ(rb.array("wallNormal")->GetNumberOfComponents(), 3);
    for (vtkIdType i = 0; i < 9; ++i) {
        for (int k = 0; k < 3; ++k) EXPECT_EQ(rb.array("wallNormal")->GetComponent(i, k), k == int(i % 3) ? 1.0 : 0.0);
        EXPECT_FLOAT_EQ(rb.array("wallDistance")->GetComponent(i, 0), 0.01 * double(i));
        double x[3];
        rb.poly->GetPoint(i, x);
        EXPECT_EQ(x[0], ps.x[std::size_t(i)][0]);   // the points still follow the extra blocks
    }
    extra[1].values.pop_back();
    EXPECT_THROW(writeParticlesVtp<3>(dir / "particles.vtp", ps, p, extra), RunError);
}
