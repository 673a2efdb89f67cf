// constant/boundaryElements (HDF5) and its VTP twin (io/BoundaryElementsFile.h): bit-exact
// round trip, errors name the file, the VTP reads back with VTK's own reader.
#include "io/BoundaryElementsFile.h"

#include "core/InputError.h"
#include "geometry/BoundaryElements.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;

namespace {

fs::path scratch(const std::string& name) {
    fs::path d = fs::temp_directory_path() / ("sph_be_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d / name;
}

template <int D>
void expectSame(const BoundaryElementSet<D>& a, const BoundaryElementSet<D>& b) {
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.patches, b.patches);
    EXPECT_EQ(a.patch, b.patch);
    EXPECT_EQ(std::memcmp(a.centre.data(), b.centre.data(), a.size() * sizeof(Vec<D>)), 0);
    EXPECT_EQ(std::memcmp(a.normal.data(), b.normal.data(), a.size() * sizeof(Vec<D>)), 0);
    EXPECT_EQ(a.area, b.area);
    EXPECT_EQ(std::memcmp(a.vertices.data(), b.vertices.data(), a.size() * sizeof(a.vertices[0])), 0);
}

} // namespace

TEST(BoundaryElementsFile, RoundTrip2DAnd3D) {
    BoundaryElementSet<2> e2;
    geometry::appendBoxTankElements<2>("tank", Vec2{{0, 0}}, Vec2{{1, 0.7}}, faceYMax, 0.1, e2);
    geometry::appendPolylineElements({"wedge", {{0.2, 0}, {0.6, 0}, {0.4, 0.2}}, true}, 0.1, e2);
    const fs::path f2 = scratch("be2");
    writeBoundaryElements<2>(f2, e2);
    expectSame(e2, readBoundaryElements<2>(f2));
    EXPECT_FALSE(fs::exists(f2.string() + ".tmp"));

    BoundaryElementSet<3> e3;
    geometry::appendBoxTankElements<3>("tank", Vec3{{0, 0, 0}}, Vec3{{1, 0.5, 0.4}}, faceZMax, 0.2, e3);
    const fs::path f3 = scratch("be3");
    writeBoundaryElements<3>(f3, e3);
    expectSame(e3, readBoundaryElements<3>(f3));

    // An empty set (a case without walls) round-trips too.
    const fs::path f0 = scratch("be0");
    writeBoundaryElements<3>(f0, BoundaryElementSet<3>{});
    EXPECT_EQ(readBoundaryElements<3>(f0).size(), 0u);
}

TEST(BoundaryElementsFile, ErrorsNameTheFile) {
    BoundaryElementSet<2> e2;
    geometry::appendBoxTankElements<2>("tank", Vec2{{0, 0}}, Vec2{{1, 1}}, 0, 0.5, e2);
    const fs::path f = scratch("beDim");
    writeBoundaryElements<2>(f, e2);
    try {
        readBoundaryElements<3>(f);
        FAIL() << "no error";
    } catch (const RunError& err) {
        EXPECT_NE(std::string(err.what()).find(f.string()), std::string::npos);
        EXPECT_NE(std::string(err.what()).find("2-D"), std::string::npos) << err.what();
    }
    EXPECT_THROW(readBoundaryElements<2>(scratch("missing")), RunError);
    const fs::path junk = scratch("junk");
    std::ofstream(junk) << "not hdf5";
    EXPECT_THROW(readBoundaryElements<2>(junk), RunError);
    // Inconsistent arrays are refused before anything is written.
    e2.area.pop_back();
    const fs::path bad = scratch("bad");
    EXPECT_THROW(writeBoundaryElements<2>(bad, e2), RunError);
    EXPECT_FALSE(fs::exists(bad));
}

TEST(BoundaryElementsFile, VtpReadsBackInVtk) {
    for (int D : {2, 3}) {
        const fs::path f = scratch("be" + std::to_string(D) + ".vtp");
        std::size_t n = 0;
        double area = 0;
        if (D == 2) {
            BoundaryElementSet<2> e;
            geometry::appendBoxTankElements<2>("tank", Vec2{{0, 0}}, Vec2{{1, 0.7}}, faceYMax, 0.1, e);
            writeBoundaryElementsVtp<2>(f, e);
            n = e.size();
            for (double a : e.area) area += a;
        } else {
            BoundaryElementSet<3> e;
            geometry::appendBoxTankElements<3>("tank", Vec3{{0, 0, 0}}, Vec3{{1, 0.5, 0.4}}, 0, 0.2, e);
            writeBoundaryElementsVtp<3>(f, e);
            n = e.size();
            for (double a : e.area) area += a;
        }
        vtkNew<vtkXMLPolyDataReader> reader;
        reader->SetFileName(f.c_str());
        reader->Update();
        vtkPolyData* poly = reader->GetOutput();
        ASSERT_EQ(poly->GetNumberOfCells(), vtkIdType(n));
        EXPECT_EQ(poly->GetNumberOfPoints(), vtkIdType(n * D));
        EXPECT_EQ(D == 2 ? poly->GetNumberOfLines() : poly->GetNumberOfPolys(), vtkIdType(n));
        vtkDataArray* cellArea = poly->GetCellData()->GetArray("area");
        vtkDataArray* cellNormal = poly->GetCellData()->GetArray("normal");
        ASSERT_NE(cellArea, nullptr);
        ASSERT_NE(cellNormal, nullptr);
        EXPECT_EQ(cellNormal->GetNumberOfComponents(), 3);
        ASSERT_NE(poly->GetCellData()->GetArray("patch"), nullptr);
        double sum = 0;
        for (vtkIdType i = 0; i < vtkIdType(n); ++i) sum += cellArea->GetTuple1(i);
        EXPECT_NEAR(sum, area, 1e-6 * area);   // single precision in the VTP
    }
}
