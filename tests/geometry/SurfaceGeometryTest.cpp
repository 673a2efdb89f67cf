// Surface geometry (issue 3): surface files through CGAL, primitives, 2-D polygons and slices
// as walls, fluid volumes and bodies; wall normals of surfaces; the case surfaces of
// geometry/CaseSurfaces.h; bad geometry. Exact answers: a solid's volume is the lattice count
// x dp^D up to the lattice's discretisation error, which falls with dp (for a smooth body
// like O(dp^2) on average); a box's volume and faces are exact.

#include "core/InputError.h"
#include "geometry/CaseSurfaces.h"
#include "geometry/InitialParticles.h"
#include "geometry/MeshSolid.h"
#include "geometry/SurfaceFile.h"
#include "geometry/Tessellation.h"
#include "kernels/WendlandC2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;
using namespace sph::geometry;

namespace {

class SurfaceGeometryTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("sph_surf_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir / "constant" / "triSurface");
        fs::create_directories(dir / "system");
    }
    void TearDown() override { fs::remove_all(dir); }
    BuildOptions options() const {
        BuildOptions o;
        o.caseDir = dir;
        o.preProcessFile = (dir / "system" / "preProcessDict").string();
        return o;
    }
    fs::path dir;
};

// ASCII STL of a surface, optionally with reversed triangles.
void writeAsciiStl(const fs::path& file, const TriangleSurface& s, bool reverse = false) {
    std::ofstream out(file);
    out.precision(17);
    out << "solid test\n";
    for (auto t : s.triangles) {
        if (reverse) std::swap(t[1], t[2]);
        out << " facet normal 0 0 0\n  outer loop\n";
        for (auto i : t) out << "   vertex " << s.points[i][0] << ' ' << s.points[i][1] << ' ' << s.points[i][2] << "\n";
        out << "  endloop\n endfacet\n";
    }
    out << "endsolid test\n";
}

// Binary STL (float coordinates).
void writeBinaryStl(const fs::path& file, const TriangleSurface& s) {
    std::ofstream out(file, std::ios::binary);
    char header[80] = {};
    out.write(header, 80);
    const std::uint32_t n = std::uint32_t(s.triangles.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : s.triangles) {
        float v[12] = {};
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) v[3 + 3 * c + k] = float(s.points[t[c]][k]);
        out.write(reinterpret_cast<const char*>(v), sizeof v);
        const std::uint16_t attr = 0;
        out.write(reinterpret_cast<const char*>(&attr), 2);
    }
}

TriangleSurface cube(const P3& lo, const P3& hi) { return tessellateBox(lo, hi, 1e9, false, 0, "cube"); }

PhysicalProperties water(int dim) {
    PhysicalProperties p;
    p.dimension = dim;
    p.rho0 = 1000;
    p.gravity = dim == 2 ? Vector3{0, -9.81, 0} : Vector3{0, 0, -9.81};
    return p;
}

WallSpec tankWall(Vector3 min, Vector3 max) {
    WallSpec w;
    w.name = "tank";
    w.kind = "box";
    w.box.min = min;
    w.box.max = max;
    return w;
}

template <class Spec>
Spec shape(const std::string& name, const std::string& kind) {
    Spec s;
    s.name = name;
    s.kind = kind;
    return s;
}

template <int D>
std::size_t countType(const InitialParticles<D>& r, ParticleType t) { return r.particles.count(t); }

// Fluid volume of one fluid entry inside a large tank.
template <int D>
double fluidVolume(const FluidSpec& f, double dp, const BuildOptions& o, Vector3 lo, Vector3 hi) {
    PreProcessSettings pre;
    pre.dp = dp;
    pre.walls = {tankWall(lo, hi)};
    pre.fluids = {f};
    const auto r = buildInitialParticles<D>(pre, water(D), Schemes{}, o);
    return double(r.nFluid) * std::pow(dp, D);
}

} // namespace

// A unit cube from an ASCII STL, off the lattice: count x dp^3 within 1 % of 1 at dp = 0.02,
// and the error falls with dp (a box's error is at most one lattice layer per face pair).
TEST_F(SurfaceGeometryTest, unitCubeStlFluidVolume) {
    writeAsciiStl(dir / "constant/triSurface/cube.stl", cube({0.013, 0.021, 0.007}, {1.013, 1.021, 1.007}));
    FluidSpec f = shape<FluidSpec>("cube", "stl");
    f.file = "constant/triSurface/cube.stl";
    std::vector<double> err;
    for (double dp : {0.1, 0.05, 0.02}) {
        const double v = fluidVolume<3>(f, dp, options(), {-0.5, -0.5, -0.5}, {1.5, 1.5, 1.5});
        err.push_back(std::abs(v - 1.0));
    }
    EXPECT_LT(err.back(), 0.01);
    EXPECT_LE(err[2], err[0]);
}

// A sphere (primitive) and the same sphere as a fine binary STL: within 1 % of 4/3 pi r^3
// (of the mesh's own enclosed volume for the STL) at dp = r/25, converging as dp falls.
TEST_F(SurfaceGeometryTest, sphereFluidVolume) {
    const double r = 0.5, exact = 4.0 / 3.0 * M_PI * r * r * r;
    FluidSpec f = shape<FluidSpec>("ball", "sphere");
    f.centre = {0.5013, 0.4987, 0.5031};
    f.radius = r;
    std::vector<double> err;
    for (double dp : {0.1, 0.05, 0.02}) {
        const double v = fluidVolume<3>(f, dp, options(), {-0.2, -0.2, -0.2}, {1.2, 1.2, 1.2});
        err.push_back(std::abs(v - exact) / exact);
    }
    EXPECT_LT(err.back(), 0.01) << err[0] << " " << err[1];
    EXPECT_LT(err[2], err[0]);

    const TriangleSurface mesh = tessellateSphere({0.5013, 0.4987, 0.5031}, r, 0.01, "ball");
    const double meshVolume = enclosedVolume(mesh);
    EXPECT_NEAR(meshVolume, exact, 0.005 * exact);   // chords of 0.01 on r = 0.5
    writeBinaryStl(dir / "constant/triSurface/ball.stl", mesh);
    FluidSpec g = shape<FluidSpec>("ball", "stl");
    g.file = "constant/triSurface/ball.stl";
    const double v = fluidVolume<3>(g, 0.02, options(), {-0.2, -0.2, -0.2}, {1.2, 1.2, 1.2});
    EXPECT_NEAR(v, meshVolume, 0.01 * meshVolume);
}

// A circle (2-D primitive) and a polygon: area within 1 % at dp = r/50, converging.
TEST_F(SurfaceGeometryTest, circleAndPolygonFluidArea) {
    const double r = 0.4, exact = M_PI * r * r;
    FluidSpec f = shape<FluidSpec>("disc", "circle");
    f.centre = {0.5021, 0.4993, 0};
    f.radius = r;
    std::vector<double> err;
    for (double dp : {0.05, 0.02, 0.008}) {
        const double a = fluidVolume<2>(f, dp, options(), {0, 0, 0}, {1, 1, 0});
        err.push_back(std::abs(a - exact) / exact);
    }
    EXPECT_LT(err.back(), 0.01);
    EXPECT_LT(err[2], err[0]);

    // A clockwise triangle (reversed with a note) of area 0.5 * 0.8 * 0.6 = 0.24.
    FluidSpec t = shape<FluidSpec>("wedge", "polygon");
    t.points = {{0.1, 0.1, 0}, {0.1, 0.7, 0}, {0.9, 0.1, 0}};
    const double a = fluidVolume<2>(t, 0.005, options(), {0, 0, 0}, {1, 1, 0});
    EXPECT_NEAR(a, 0.24, 0.01 * 0.24);
}

// 2-D slice of a 3-D STL: a cube cut at z = 0.5 is a unit square.
TEST_F(SurfaceGeometryTest, sliceOfCubeIsSquare) {
    const TriangleSurface c = cube({0, 0, 0}, {1, 1, 1});
    const auto loops = sliceSurface(c, 0.5, {"dict", 1, "walls.c.stl"});
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_NEAR(signedArea(loops[0]), 1.0, 1e-12);   // counter-clockwise around the solid
    writeAsciiStl(dir / "constant/triSurface/cube.stl", c);
    FluidSpec f = shape<FluidSpec>("sq", "stl");
    f.file = "constant/triSurface/cube.stl";
    f.sliceGiven = true;
    f.sliceZ = 0.5;
    f.translate = {0.25, 0.25, 0};
    f.scale = 0.5;   // 0.5 x 0.5 square at (0.25, 0.25)
    EXPECT_NEAR(fluidVolume<2>(f, 0.01, options(), {0, 0, 0}, {1, 1, 0}), 0.25, 1e-9);
    EXPECT_THROW(sliceSurface(c, 2.0, {"dict", 1, "walls.c.stl"}), InputError);
}

// An STL obstacle (the SPHERIC 2 box, off the lattice) as a wall: its particles lie inside it
// within nLayers dp of the surface, or less than dp/2 outside it (distance 0); their normals
// are the box's outward face normals and their distances the depth below the nearest face;
// fluid stays dp/2 away.
TEST_F(SurfaceGeometryTest, stlObstacleWallAndNormals) {
    const P3 lo{0.6635, 0.2955, 0}, hi{0.8245, 0.6985, 0.161};
    writeBinaryStl(dir / "constant/triSurface/obstacle.stl", cube(lo, hi));
    PreProcessSettings pre;
    pre.dp = 0.02;
    pre.walls = {tankWall({0, 0, 0}, {1.2, 1, 0.4})};
    WallSpec o = shape<WallSpec>("obstacle", "stl");
    o.file = "constant/triSurface/obstacle.stl";
    pre.walls.push_back(o);
    FluidSpec f = shape<FluidSpec>("water", "fillBelow");
    f.level = 0.3;
    pre.fluids = {f};
    const auto r = buildInitialParticles<3>(pre, water(3), Schemes{}, options());
    const std::size_t nTank = r.entries[0].count, nObstacle = r.entries[1].count;
    ASSERT_GT(nObstacle, 0u);
    const double tol = 1e-5;   // float STL coordinates
    std::size_t checked = 0, outside = 0;
    for (std::size_t i = nTank; i < nTank + nObstacle; ++i) {
        const auto& x = r.particles.x[i];
        double depth = 1e9;
        int axis = -1;
        double sign = 0;
        bool in = true;
        for (int k = 0; k < 3; ++k) {
            ASSERT_GT(x[k], lo[k] - pre.dp / 2);
            ASSERT_LT(x[k], hi[k] + pre.dp / 2);
            in = in && x[k] > lo[k] - tol && x[k] < hi[k] + tol;
        }
        if (!in) {
            ++outside;
            EXPECT_EQ(r.boundary.distance[i], 0.0);
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            if (x[k] - lo[k] < depth) depth = x[k] - lo[k], axis = k, sign = -1;
            if (hi[k] - x[k] < depth) depth = hi[k] - x[k], axis = k, sign = 1;
        }
        EXPECT_LE(depth, r.nLayers * pre.dp + tol);
        EXPECT_NEAR(r.boundary.distance[i], depth, tol);
        // Unambiguous nearest face (not an edge): the normal is that face's.
        bool tie = false;
        for (int k = 0; k < 3; ++k)
            for (double d : {x[k] - lo[k], hi[k] - x[k]})
                if (std::abs(d - depth) < 1e-4 && !(k == axis && std::abs(d - depth) < 1e-12)) tie = true;
        if (tie) continue;
        ++checked;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.boundary.normal[i][k], k == axis ? sign : 0.0, 1e-6);
    }
    EXPECT_GT(checked, nObstacle / 3);
    EXPECT_GT(outside, 0u);   // the box is off the lattice: some points lie in the dp/2 band
    // Fluid at least dp/2 from the obstacle.
    for (std::size_t i = r.nWall; i < r.nWall + r.nFluid; ++i) {
        const auto& x = r.particles.x[i];
        double out2 = 0;
        for (int k = 0; k < 3; ++k) {
            const double e = std::max({lo[k] - x[k], x[k] - hi[k], 0.0});
            out2 += e * e;
        }
        ASSERT_GE(std::sqrt(out2), pre.dp / 2 - tol) << "fluid particle " << i << " too close to the obstacle";
    }
}

// Wall layers complete: a submerged sphere obstacle (STL) in a full tank; every fluid particle
// within the support of the obstacle has a kernel sum sum_j W_ij dp^3 over wall and fluid
// particles close to that of a particle far from every wall. Measured: with the lattice points
// of the dp/2 clearance band left empty (before they became wall particles) the worst
// particle had 0.82 of the reference, which this catches; with the band filled the remaining
// shortfall (< 6 %) is the lattice's misfit to the curved surface.
TEST_F(SurfaceGeometryTest, wallLayersCompleteAroundSphere) {
    const double dp = 0.025;
    writeBinaryStl(dir / "constant/triSurface/ball.stl", tessellateSphere({0.5, 0.5, 0.5}, 0.2, 0.01, "ball"));
    PreProcessSettings pre;
    pre.dp = dp;
    pre.walls = {tankWall({0, 0, 0}, {1, 1, 1})};
    WallSpec o = shape<WallSpec>("ball", "stl");
    o.file = "constant/triSurface/ball.stl";
    pre.walls.push_back(o);
    FluidSpec f = shape<FluidSpec>("water", "box");
    f.box = {{0, 0, 0}, {1, 1, 1}};
    pre.fluids = {f};
    Schemes schemes;
    const auto r = buildInitialParticles<3>(pre, water(3), schemes, options());
    const WendlandC2<3> W(r.h);
    const double R = W.support();
    // Bucket the particles by lattice cell for the neighbour sums.
    std::map<std::array<long, 3>, std::vector<std::size_t>> cells;
    auto cellOf = [&](const Vec<3>& x) {
        return std::array<long, 3>{long(std::floor(x[0] / R)), long(std::floor(x[1] / R)), long(std::floor(x[2] / R))};
    };
    for (std::size_t i = 0; i < r.particles.size(); ++i) cells[cellOf(r.particles.x[i])].push_back(i);
    auto shepard = [&](std::size_t i) {
        const auto c = cellOf(r.particles.x[i]);
        double s = 0;
        for (long a = -1; a <= 1; ++a)
            for (long b = -1; b <= 1; ++b)
                for (long d = -1; d <= 1; ++d) {
                    auto it = cells.find({c[0] + a, c[1] + b, c[2] + d});
                    if (it == cells.end()) continue;
                    for (std::size_t j : it->second) s += W.W(norm(r.particles.x[i] - r.particles.x[j])) * dp * dp * dp;
                }
        return s;
    };
    double reference = 0;
    double worst = 1e9;
    std::size_t near = 0;
    for (std::size_t i = r.nWall; i < r.nWall + r.nFluid; ++i) {
        const auto& x = r.particles.x[i];
        const double dc = norm(x - Vec<3>{{0.5, 0.5, 0.5}});
        if (reference == 0 && std::abs(x[0] - 0.2125) < 1e-9 && std::abs(x[1] - 0.2125) < 1e-9 &&
            std::abs(x[2] - 0.2125) < 1e-9)
            reference = shepard(i);   // 0.21 from the tank's faces, 0.3 from the sphere
        if (dc - 0.2 < R) {
            ++near;
            worst = std::min(worst, shepard(i));
        }
    }
    ASSERT_GT(reference, 0);
    EXPECT_NEAR(reference, 1.0, 0.02);   // the lattice sum of a full support (Wendland C2, h = 1.3 dp)
    EXPECT_GT(near, 100u);
    EXPECT_GT(worst, 0.94 * reference);
}

// Bodies: a solid box body and a sphere body: count x dp^3 = volume, type 2, mass = density dp^3,
// ids after the fluid; fluid never enters a body.
TEST_F(SurfaceGeometryTest, bodiesAreFilledAndKeptFromFluid) {
    PreProcessSettings pre;
    pre.dp = 0.02;
    pre.walls = {tankWall({0, 0, 0}, {1, 1, 1})};
    FluidSpec f = shape<FluidSpec>("water", "fillBelow");
    f.level = 0.6;
    pre.fluids = {f};
    BodySpec b = shape<BodySpec>("block", "box");
    b.box = {{0.2, 0.2, 0.2}, {0.4, 0.3, 0.5}};
    b.density = 500;
    pre.bodies = {b};
    const auto r = buildInitialParticles<3>(pre, water(3), Schemes{}, options());
    EXPECT_EQ(r.nBody, 10u * 5u * 15u);   // lattice-aligned: exact
    EXPECT_EQ(countType(r, ParticleType::body), r.nBody);
    const std::size_t first = r.nWall + r.nFluid;
    for (std::size_t i = first; i < r.particles.size(); ++i) {
        EXPECT_EQ(r.particles.type[i], std::uint8_t(ParticleType::body));
        EXPECT_DOUBLE_EQ(r.particles.mass[i], 500 * 0.02 * 0.02 * 0.02);
        EXPECT_EQ(r.particles.id[i], std::int64_t(i));
    }
    // The fluid misses exactly the body's volume below the level (the body is lattice-aligned).
    EXPECT_EQ(r.nFluid, 50u * 50u * 30u - 10u * 5u * 15u);
}

// Orientation repaired with a note; open, degenerate and self-intersecting meshes, missing
// files, fluid inside a wall and dp <= 0 are InputErrors naming the entry and the file.
TEST_F(SurfaceGeometryTest, badGeometry) {
    const fs::path tri = dir / "constant/triSurface";
    const TriangleSurface c = cube({0.2, 0.2, 0.2}, {0.6, 0.6, 0.6});
    writeAsciiStl(tri / "inward.stl", c, true);
    std::vector<std::string> notes;
    const TriangleSurface back = readSurfaceFile(tri / "inward.stl", {"dict", 3, "walls.o.stl"}, notes);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("reversed"), std::string::npos);
    EXPECT_NEAR(enclosedVolume(back), 0.064, 1e-12);

    auto expectError = [&](const std::string& file, const std::vector<std::string>& parts) {
        try {
            std::vector<std::string> n;
            readSurfaceFile(tri / file, {"dict", 3, "walls.o.stl"}, n);
            FAIL() << "expected InputError for " << file;
        } catch (const InputError& e) {
            const std::string w = e.what();
            EXPECT_NE(w.find("dict:3"), std::string::npos) << w;
            EXPECT_NE(w.find(file), std::string::npos) << w;
            for (const auto& p : parts) EXPECT_NE(w.find(p), std::string::npos) << w;
        }
    };
    TriangleSurface open = c;
    open.triangles.pop_back();
    writeAsciiStl(tri / "open.stl", open);
    expectError("open.stl", {"closed surface", "border edges"});
    TriangleSurface crossing = c;   // a second cube overlapping the first: self-intersecting
    const TriangleSurface c2 = cube({0.4, 0.4, 0.4}, {0.8, 0.8, 0.8});
    const std::uint32_t off = std::uint32_t(crossing.points.size());
    for (const auto& p : c2.points) crossing.points.push_back(p);
    for (auto t : c2.triangles) crossing.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
    writeAsciiStl(tri / "crossing.stl", crossing);
    expectError("crossing.stl", {"self-intersects"});
    expectError("missing.stl", {"not found"});
    std::ofstream(tri / "garbage.stl") << "this is not a surface\n";
    expectError("garbage.stl", {"readable"});

    // Fluid entirely inside a wall solid: no fluid particle -> InputError, nothing built.
    writeAsciiStl(tri / "block.stl", c);
    PreProcessSettings pre;
    pre.dp = 0.05;
    pre.walls = {tankWall({0, 0, 0}, {1, 1, 1})};
    WallSpec w = shape<WallSpec>("block", "stl");
    w.file = "constant/triSurface/block.stl";
    pre.walls.push_back(w);
    FluidSpec f = shape<FluidSpec>("inside", "box");
    f.box = {{0.3, 0.3, 0.3}, {0.5, 0.5, 0.5}};
    pre.fluids = {f};
    EXPECT_THROW(buildInitialParticles<3>(pre, water(3), Schemes{}, options()), InputError);
    pre.dp = 0;
    EXPECT_THROW(buildInitialParticles<3>(pre, water(3), Schemes{}, options()), InputError);
    pre.dp = -0.01;
    EXPECT_THROW(buildInitialParticles<3>(pre, water(3), Schemes{}, options()), InputError);
}

// Case surfaces (interface 4): an open-top tank's inner faces (area without the top, normals
// into the tank), a sphere body tessellated at about dp (volume and outward normals), a 2-D
// tank as clockwise chains and a polygon wall counter-clockwise.
TEST_F(SurfaceGeometryTest, caseSurfaces) {
    PreProcessSettings pre;
    pre.dp = 0.05;
    WallSpec t = tankWall({0, 0, 0}, {2, 1, 0.5});
    t.openFaces = faceZMax;
    pre.walls = {t};
    BodySpec b = shape<BodySpec>("ball", "sphere");
    b.centre = {1, 0.5, 0.25};
    b.radius = 0.2;
    b.density = 800;
    pre.bodies = {b};
    const CaseSurfaces cs = buildCaseSurfaces(pre, 3, dir);
    ASSERT_EQ(cs.walls3.size(), 1u);
    ASSERT_EQ(cs.bodies3.size(), 1u);
    EXPECT_EQ(cs.walls3[0].name, "tank");
    double area = 0;
    std::array<double, 3> centroidNormal{0, 0, 0};
    for (const auto& tr : cs.walls3[0].triangles) {
        const auto& a = cs.walls3[0].points[tr[0]];
        const auto& p = cs.walls3[0].points[tr[1]];
        const auto& q = cs.walls3[0].points[tr[2]];
        const double u[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]}, v[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
        const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        // Into the tank: from the triangle towards the tank's centre.
        const double c[3] = {1 - a[0], 0.5 - a[1], 0.25 - a[2]};
        EXPECT_GT(n[0] * c[0] + n[1] * c[1] + n[2] * c[2], 0);
        for (int k = 0; k < 3; ++k) centroidNormal[k] += 0.5 * n[k];
    }
    EXPECT_NEAR(area, 2 * 1 + 2 * (2 * 0.5) + 2 * (1 * 0.5), 1e-12);   // floor, long and short sides
    EXPECT_NEAR(centroidNormal[2], 2.0, 1e-12);   // only the floor's +z remains (top open)
    // An inscribed latitude-longitude polyhedron with angular steps delta = 2 pi / 26 (edges of
    // about dp = r/4) misses about (3/8) delta^2 = 2.2 % of the sphere's volume.
    const double ball = 4.0 / 3.0 * M_PI * 0.008;
    EXPECT_LT(enclosedVolume(cs.bodies3[0]), ball);
    EXPECT_GT(enclosedVolume(cs.bodies3[0]), 0.97 * ball);
    // The tessellated box of a tank is one connected surface: 2 x 1 x 0.5 at 0.05 has
    // (41 x 21 x 11) - (39 x 19 x 9) distinct grid points on its surface, less the open top's
    // interior points (39 x 19).
    EXPECT_EQ(cs.walls3[0].points.size(), std::size_t(41 * 21 * 11 - 39 * 19 * 9 - 39 * 19));

    PreProcessSettings p2;
    p2.dp = 0.05;
    WallSpec t2 = tankWall({0, 0, 0}, {2, 1, 0});
    p2.walls = {t2};
    WallSpec wedge = shape<WallSpec>("wedge", "polygon");
    wedge.points = {{0.5, 0, 0}, {1.5, 0, 0}, {1.5, 0.3, 0}};
    p2.walls.push_back(wedge);
    const CaseSurfaces c2 = buildCaseSurfaces(p2, 2, dir);
    ASSERT_EQ(c2.walls2.size(), 2u);
    EXPECT_TRUE(c2.walls2[0].closed);
    EXPECT_NEAR(signedArea(c2.walls2[0]), -2.0, 1e-12);   // clockwise: normals into the tank
    EXPECT_NEAR(signedArea(c2.walls2[1]), 0.15, 1e-12);   // counter-clockwise around the wedge
    t2.openFaces = faceYMax;
    p2.walls = {t2};
    const CaseSurfaces c3 = buildCaseSurfaces(p2, 2, dir);
    ASSERT_EQ(c3.walls2.size(), 1u);
    EXPECT_FALSE(c3.walls2[0].closed);
    EXPECT_NEAR(c3.walls2[0].points.front()[1], 1.0, 1e-12);   // starts and ends at the open top
    EXPECT_NEAR(c3.walls2[0].points.back()[1], 1.0, 1e-12);
}

// A 2-D wedge polygon wall and an open polyline wall: wall particles within nLayers dp on the
// solid side, normals from the surface; the fluid stays dp/2 away.
TEST_F(SurfaceGeometryTest, polygonAndPolylineWalls2D) {
    PreProcessSettings pre;
    pre.dp = 0.02;
    pre.walls = {tankWall({0, 0, 0}, {2, 1, 0})};
    WallSpec wedge = shape<WallSpec>("wedge", "polygon");
    wedge.points = {{0.5, 0, 0}, {1.5, 0, 0}, {1.5, 0.3, 0}};   // slope 0.3 over 1 m
    pre.walls.push_back(wedge);
    WallSpec baffle = shape<WallSpec>("baffle", "polyline");
    baffle.points = {{1.8, 0.9, 0}, {1.8, 0.5, 0}};             // solid on the left of travel = +x side
    pre.walls.push_back(baffle);
    FluidSpec f = shape<FluidSpec>("water", "fillBelow");
    f.level = 0.6;
    pre.fluids = {f};
    const auto r = buildInitialParticles<2>(pre, water(2), Schemes{}, options());
    const std::size_t n0 = r.entries[0].count, n1 = r.entries[1].count, n2 = r.entries[2].count;
    ASSERT_GT(n1, 0u);
    ASSERT_GT(n2, 0u);
    const double s = std::hypot(1.0, 0.3);
    const Vec<2> slopeNormal{{-0.3 / s, 1.0 / s}};
    for (std::size_t i = n0; i < n0 + n1; ++i) {
        const auto& x = r.particles.x[i];
        const double below = (0.3 * (x[0] - 0.5) - x[1]) / s;   // depth under the slope
        if (x[0] < 1.5 - 0.1 && x[0] > 0.5 + 0.1 && below < std::min(x[1], 1.5 - x[0])) {
            EXPECT_NEAR(r.boundary.normal[i][0], slopeNormal[0], 1e-9);
            EXPECT_NEAR(r.boundary.normal[i][1], slopeNormal[1], 1e-9);
            EXPECT_NEAR(r.boundary.distance[i], std::max(below, 0.0), 1e-9);   // above the slope: the dp/2 band
        }
        EXPECT_LE(r.boundary.distance[i], r.nLayers * pre.dp + 1e-9);
    }
    for (std::size_t i = n0 + n1; i < n0 + n1 + n2; ++i) {
        const auto& x = r.particles.x[i];
        EXPECT_GT(x[0], 1.8 - pre.dp / 2);
        EXPECT_LE(x[0], 1.8 + r.nLayers * pre.dp + 1e-9);
    }
    for (std::size_t i = r.nWall; i < r.nWall + r.nFluid; ++i) {
        const auto& x = r.particles.x[i];
        const bool underSlope = x[0] > 0.5 && x[0] < 1.5 && x[1] < 0.3 * (x[0] - 0.5) + 0.01 - 1e-9;
        EXPECT_FALSE(underSlope) << x[0] << " " << x[1];
        if (x[1] > 0.5 && x[1] < 0.9) {
            EXPECT_GT(std::abs(x[0] - 1.8), 0.01 - 1e-9);
        }
    }
}

// OBJ (quads, triangulated on reading) and OFF files, and the transforms: a 0.4 x 0.2 x 0.1
// block rotated 90 degrees about z, scaled by 2 and moved is a lattice-aligned
// 0.4 x 0.8 x 0.2 block: count x dp^3 is its volume exactly.
TEST_F(SurfaceGeometryTest, objOffAndTransforms) {
    const fs::path tri = dir / "constant/triSurface";
    {
        std::ofstream obj(tri / "block.obj");
        const double x[2] = {0, 0.4}, y[2] = {0, 0.2}, z[2] = {0, 0.1};
        for (int k = 0; k < 2; ++k)
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 2; ++i) obj << "v " << x[i] << ' ' << y[j] << ' ' << z[k] << "\n";
        // vertex index = 1 + i + 2 j + 4 k; faces counter-clockwise from outside
        obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    }
    FluidSpec f = shape<FluidSpec>("block", "obj");
    f.file = "constant/triSurface/block.obj";
    f.rotateAxis = {0, 0, 1};
    f.rotateAngle = 90;            // (x, y) -> (-y, x): 0.2 wide in x, 0.4 long in y
    f.scale = 2;                   // 0.4 x 0.8 x 0.2, x in [-0.4, 0]
    f.translate = {0.5, 0.1, 0.1};
    const double v = fluidVolume<3>(f, 0.05, options(), {0, 0, 0}, {1, 1, 1});
    EXPECT_NEAR(v, 0.4 * 0.8 * 0.2, 1e-12);

    const TriangleSurface c = cube({0.1, 0.1, 0.1}, {0.5, 0.3, 0.2});
    {
        std::ofstream off(tri / "block.off");
        off.precision(17);
        off << "OFF\n" << c.points.size() << ' ' << c.triangles.size() << " 0\n";
        for (const auto& p : c.points) off << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
        for (const auto& t : c.triangles) off << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << "\n";
    }
    FluidSpec g = shape<FluidSpec>("block", "off");
    g.file = "constant/triSurface/block.off";
    EXPECT_NEAR(fluidVolume<3>(g, 0.05, options(), {0, 0, 0}, {1, 1, 1}), 0.4 * 0.2 * 0.1, 1e-12);
}

// The log's gap warning: fluid between two obstacles 2 dp apart (less than the support
// 2.6 dp of Wendland C2 with h = 1.3 dp) is reported; 4 dp apart it is not.
TEST_F(SurfaceGeometryTest, narrowGapWarns) {
    auto build = [&](double gap) {
        PreProcessSettings pre;
        pre.dp = 0.05;
        pre.walls = {tankWall({0, 0, 0}, {2, 1, 0})};
        WallSpec a = shape<WallSpec>("a", "solidBox"), b = shape<WallSpec>("b", "solidBox");
        a.box = {{0.5, 0, 0}, {0.9, 0.5, 0}};
        b.box = {{0.9 + gap, 0, 0}, {1.5, 0.5, 0}};
        pre.walls.push_back(a);
        pre.walls.push_back(b);
        FluidSpec f = shape<FluidSpec>("water", "fillBelow");
        f.level = 0.4;
        pre.fluids = {f};
        return buildInitialParticles<2>(pre, water(2), Schemes{}, options());
    };
    auto hasGapWarning = [](const InitialParticles<2>& r) {
        for (const auto& w : r.warnings)
            if (w.find("gaps narrower than the kernel support") != std::string::npos) return true;
        return false;
    };
    const auto narrow = build(0.1), wide = build(0.2);
    EXPECT_TRUE(hasGapWarning(narrow));
    EXPECT_FALSE(hasGapWarning(wide));
    // The lattice-aligned 0.4 x 0.5 solid box (8 x 10 points): all but the points deeper than
    // nLayers = 3 dp below every face (the middle 2 columns, rows 3..6 from the floor).
    EXPECT_EQ(narrow.entries[1].count, 8u * 10u - 2u * 4u);
}

// A tilted cylinder (primitive) as a fluid volume: within 1 % of pi r^2 L at dp = r/10; a
// circle body in 2-D: its area, type 2, and the fluid around it kept dp/2 from its surface.
TEST_F(SurfaceGeometryTest, cylinderVolumeAndCircleBody) {
    FluidSpec f = shape<FluidSpec>("pipe", "cylinder");
    f.point1 = {0.2, 0.3, 0.25};
    f.point2 = {0.8, 0.6, 0.75};
    f.radius = 0.2;
    const double L = std::sqrt(0.36 + 0.09 + 0.25), exact = M_PI * 0.04 * L;
    const double v = fluidVolume<3>(f, 0.02, options(), {-0.2, -0.2, -0.2}, {1.2, 1.2, 1.2});
    EXPECT_NEAR(v, exact, 0.01 * exact);

    PreProcessSettings pre;
    pre.dp = 0.01;
    pre.walls = {tankWall({0, 0, 0}, {1, 1, 0})};
    FluidSpec w = shape<FluidSpec>("water", "fillBelow");
    w.level = 0.8;
    pre.fluids = {w};
    BodySpec b = shape<BodySpec>("log", "circle");
    b.centre = {0.503, 0.497, 0};
    b.radius = 0.15;
    b.density = 600;
    pre.bodies = {b};
    const auto r = buildInitialParticles<2>(pre, water(2), Schemes{}, options());
    EXPECT_NEAR(double(r.nBody) * 1e-4, M_PI * 0.0225, 0.01 * M_PI * 0.0225);
    for (std::size_t i = r.nWall; i < r.nWall + r.nFluid; ++i) {
        const double d = norm(r.particles.x[i] - Vec<2>{{0.503, 0.497}}) - 0.15;
        ASSERT_GE(d, 0.005 - 1e-9);
    }
    for (std::size_t i = r.nWall + r.nFluid; i < r.particles.size(); ++i)
        ASSERT_EQ(r.particles.type[i], std::uint8_t(ParticleType::body));
}

// A thick-walled tank from one STL (outer box outward, inner cavity given outward too, i.e.
// wrongly): the reader turns the cavity round, and the wall's particles fill the shell only;
// fluid inside the cavity is allowed and lies dp/2 from its faces.
TEST_F(SurfaceGeometryTest, shellTankFromStl) {
    TriangleSurface shell = cube({-0.2, -0.2, -0.2}, {1.2, 1.2, 1.2});
    const TriangleSurface inner = cube({0, 0, 0}, {1, 1, 1});
    const std::uint32_t off = std::uint32_t(shell.points.size());
    for (const auto& p : inner.points) shell.points.push_back(p);
    for (auto t : inner.triangles) shell.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
    writeAsciiStl(dir / "constant/triSurface/shell.stl", shell);
    std::vector<std::string> notes;
    const TriangleSurface back = readSurfaceFile(dir / "constant/triSurface/shell.stl", {"dict", 3, "walls.t.stl"}, notes);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("some of its components"), std::string::npos) << notes[0];
    EXPECT_NEAR(enclosedVolume(back), 1.4 * 1.4 * 1.4 - 1.0, 1e-9);

    PreProcessSettings pre;
    pre.dp = 0.05;
    WallSpec t = shape<WallSpec>("tank", "stl");
    t.file = "constant/triSurface/shell.stl";
    pre.walls = {t};
    FluidSpec f = shape<FluidSpec>("water", "fillBelow");
    f.level = 0.5;
    pre.fluids = {f};
    const auto r = buildInitialParticles<3>(pre, water(3), Schemes{}, options());
    EXPECT_EQ(r.nFluid, 20u * 20u * 10u);   // the lattice (anchored at -0.2) fits the cavity
    // Every point of the 4-point-thick shell is within 3 dp of one of its two surfaces.
    EXPECT_EQ(r.nWall, std::size_t(28 * 28 * 28 - 20 * 20 * 20));
}
