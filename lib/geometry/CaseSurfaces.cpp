#include "geometry/CaseSurfaces.h"

#include "geometry/ShapeGeometry.h"
#include "geometry/Tessellation.h"

#include <stdexcept>

namespace sph::geometry {

namespace {

template <int D>
void collect(const ShapeSpec& s, const std::string& name, const std::string& key, int line, Real dp,
             const std::filesystem::path& caseDir, std::vector<TriangleSurface>& out3,
             std::vector<Polyline2D>& out2, std::vector<std::string>& notes) {
    const EntryContext where{(caseDir / "system" / "preProcessDict").string(), line, key};
    ShapeGeometry<D> g = buildShape<D>(s, dp, caseDir, where, false);
    for (auto& t : g.surfaces) {
        t.name = name;
        out3.push_back(std::move(t));
    }
    for (auto& l : g.lines) {
        l.name = name;
        out2.push_back(std::move(l));
    }
    notes.insert(notes.end(), g.notes.begin(), g.notes.end());
}

} // namespace

CaseSurfaces buildCaseSurfaces(const PreProcessSettings& pre, int dimension, const std::filesystem::path& caseDir) {
    if (dimension != 2 && dimension != 3) throw std::invalid_argument("buildCaseSurfaces: dimension 2 or 3");
    CaseSurfaces cs;
    const Real dp = pre.dp;
    for (const WallSpec& w : pre.walls) {
        if (w.kind == "box") {   // a tank: inner faces, normals into the tank
            if (dimension == 3) {
                TriangleSurface t = tessellateBox({w.box.min[0], w.box.min[1], w.box.min[2]},
                                                  {w.box.max[0], w.box.max[1], w.box.max[2]}, dp, true,
                                                  w.openFaces, w.name);
                cs.walls3.push_back(std::move(t));
            } else {
                for (auto& l : tessellateRectangle({w.box.min[0], w.box.min[1]}, {w.box.max[0], w.box.max[1]}, dp,
                                                   true, w.openFaces, w.name))
                    cs.walls2.push_back(std::move(l));
            }
            continue;
        }
        const std::string key = "walls." + w.name + "." + w.kind;
        if (dimension == 3) collect<3>(w, w.name, key, w.line, dp, caseDir, cs.walls3, cs.walls2, cs.notes);
        else collect<2>(w, w.name, key, w.line, dp, caseDir, cs.walls3, cs.walls2, cs.notes);
    }
    for (const BodySpec& b : pre.bodies) {
        const std::string key = "bodies." + b.name + "." + b.kind;
        if (dimension == 3) collect<3>(b, b.name, key, b.line, dp, caseDir, cs.bodies3, cs.bodies2, cs.notes);
        else collect<2>(b, b.name, key, b.line, dp, caseDir, cs.bodies3, cs.bodies2, cs.notes);
    }
    return cs;
}

} // namespace sph::geometry
