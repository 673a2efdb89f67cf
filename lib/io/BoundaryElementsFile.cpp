// constant/boundaryElements (HDF5 through io/Hdf5File.h: every failure names the file;
// written to <file>.tmp and renamed) and constant/boundaryElements.vtp.
#include "io/BoundaryElementsFile.h"

#include "core/InputError.h"
#include "io/Hdf5File.h"
#include "io/TimeFolders.h"

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace fs = std::filesystem;

namespace sph {

using namespace hdf5;

namespace {

constexpr int kFormatVersion = 1;

template <int D>
void validate(const fs::path& file, const BoundaryElementSet<D>& e) {
    const std::size_t n = e.size();
    if (e.normal.size() != n || e.area.size() != n || e.patch.size() != n || e.vertices.size() != n)
        throw RunError(file.string() + ": cannot write boundary elements: centre, normal, area, "
                                       "patch and vertices differ in length");
    for (std::int32_t p : e.patch)
        if (p < 0 || std::size_t(p) >= e.patches.size())
            throw RunError(file.string() + ": cannot write boundary elements: patch index " +
                           std::to_string(p) + " outside the " + std::to_string(e.patches.size()) +
                           " patch names");
}

} // namespace

template <int D>
void writeBoundaryElements(const fs::path& file, const BoundaryElementSet<D>& e) {
    static_assert(sizeof(Vec<D>) == D * sizeof(double) && std::is_same_v<Real, double>,
                  "vectors are stored as D packed doubles");
    static_assert(sizeof(std::array<Vec<D>, D>) == D * D * sizeof(double), "packed corners");
    validate(file, e);
    writeFileAtomically(file, [&](const Context& c, hid_t h) {
        const std::size_t n = e.size();
        writeDataset(c, h, "centre", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, D, e.centre.data());
        writeDataset(c, h, "normal", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, D, e.normal.data());
        writeDataset(c, h, "area", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 1, e.area.data());
        writeDataset(c, h, "patch", H5T_STD_I32LE, H5T_NATIVE_INT32, n, 1, e.patch.data());
        writeDataset(c, h, "vertices", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, D * D, e.vertices.data());
        const int dimension = D, version = kFormatVersion;
        const std::int64_t count = std::int64_t(n);
        writeScalarAttribute(c, h, "dimension", H5T_STD_I32LE, H5T_NATIVE_INT, &dimension);
        writeScalarAttribute(c, h, "formatVersion", H5T_STD_I32LE, H5T_NATIVE_INT, &version);
        writeScalarAttribute(c, h, "nElements", H5T_STD_I64LE, H5T_NATIVE_INT64, &count);
        writeStringListAttribute(c, h, "patches", e.patches);
    });
}

template <int D>
BoundaryElementSet<D> readBoundaryElements(const fs::path& file) {
    const Context c{file};
    Handle h = openForRead(c, "boundary elements file", "run sphPreProcess");
    int dimension = 0;
    if (!readAttribute(c, h.get(), "dimension", H5T_NATIVE_INT, &dimension))
        c.fail("missing attribute 'dimension' (not a sphSuite boundary elements file?)");
    if (dimension != D)
        c.fail("holds " + std::to_string(dimension) + "-D boundary elements, the case is " +
               std::to_string(D) + "-D");
    std::int64_t count = -1;
    if (!readAttribute(c, h.get(), "nElements", H5T_NATIVE_INT64, &count) || count < 0)
        c.fail("missing or negative attribute 'nElements'");
    const std::size_t n = std::size_t(count);
    BoundaryElementSet<D> e;
    e.centre.resize(n);
    e.normal.resize(n);
    e.area.resize(n);
    e.patch.resize(n);
    e.vertices.resize(n);
    readDataset(c, h.get(), "centre", n, D, H5T_NATIVE_DOUBLE, H5T_FLOAT, e.centre.data());
    readDataset(c, h.get(), "normal", n, D, H5T_NATIVE_DOUBLE, H5T_FLOAT, e.normal.data());
    readDataset(c, h.get(), "area", n, 1, H5T_NATIVE_DOUBLE, H5T_FLOAT, e.area.data());
    readDataset(c, h.get(), "patch", n, 1, H5T_NATIVE_INT32, H5T_INTEGER, e.patch.data());
    readDataset(c, h.get(), "vertices", n, D * D, H5T_NATIVE_DOUBLE, H5T_FLOAT, e.vertices.data());
    e.patches = readStringListAttribute(c, h.get(), "patches");
    for (std::int32_t p : e.patch)
        if (p < 0 || std::size_t(p) >= e.patches.size())
            c.fail("patch index " + std::to_string(p) + " outside the " +
                   std::to_string(e.patches.size()) + " names of attribute 'patches'");
    return e;
}

// Binary appended (raw) VTP, UInt64 block headers, little endian: the layout VTK's own
// XML writer produces (as io/VtpWriter.cpp). Each element carries its own D points.
template <int D>
void writeBoundaryElementsVtp(const fs::path& file, const BoundaryElementSet<D>& e) {
    validate(file, e);
    {
        const std::uint16_t one = 1;
        unsigned char b;
        std::memcpy(&b, &one, 1);
        if (b != 1) throw RunError(file.string() + ": cannot write boundary elements: big-endian host");
    }
    const std::size_t n = e.size(), np = n * D;
    std::string data;   // the appended blocks
    std::ostringstream xml;
    auto block = [&](const char* type, const char* name, int components, auto fill) {
        const std::size_t at = data.size();
        xml << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
            << components << "\" format=\"appended\" offset=\"" << at << "\"/>\n";
        const std::size_t before = data.size();
        data.resize(before + sizeof(std::uint64_t));
        fill();
        const std::uint64_t bytes = data.size() - before - sizeof(std::uint64_t);
        std::memcpy(&data[before], &bytes, sizeof bytes);
    };
    auto put = [&](auto v) { data.append(reinterpret_cast<const char*>(&v), sizeof v); };
    auto put3 = [&](const Vec<D>& v, auto cast) {
        put(cast(v[0]));
        put(cast(v[1]));
        put(cast(D == 3 ? v[D - 1] : 0.0));
    };
    auto f32 = [](double x) { return static_cast<float>(x); };
    xml << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
           "<PolyData>\n<Piece NumberOfPoints=\"" << np << "\" NumberOfVerts=\"0\" NumberOfLines=\""
        << (D == 2 ? n : 0) << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << (D == 3 ? n : 0) << "\">\n";
    // Visualisation copy: single precision (the HDF5 file holds the doubles), cell arrays
    // only (ParaView: Cell Centers, then Glyph on "normal"): about 56 bytes per element.
    xml << "<CellData Normals=\"normal\" Scalars=\"area\">\n";
    block("Float32", "normal", 3, [&] {
        for (std::size_t i = 0; i < n; ++i) put3(e.normal[i], f32);
    });
    block("Float32", "area", 1, [&] {
        for (std::size_t i = 0; i < n; ++i) put(f32(e.area[i]));
    });
    block("Int32", "patch", 1, [&] {
        for (std::size_t i = 0; i < n; ++i) put(std::int32_t(e.patch[i]));
    });
    xml << "</CellData>\n<Points>\n";
    block("Float32", "Points", 3, [&] {
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < D; ++k) put3(e.vertices[i][k], f32);
    });
    xml << "</Points>\n" << (D == 2 ? "<Lines>\n" : "<Polys>\n");
    if (np < (std::size_t(1) << 31)) {
        block("Int32", "connectivity", 1, [&] {
            for (std::size_t i = 0; i < np; ++i) put(std::int32_t(i));
        });
        block("Int32", "offsets", 1, [&] {
            for (std::size_t i = 1; i <= n; ++i) put(std::int32_t(i * D));
        });
    } else {
        block("Int64", "connectivity", 1, [&] {
            for (std::size_t i = 0; i < np; ++i) put(std::int64_t(i));
        });
        block("Int64", "offsets", 1, [&] {
            for (std::size_t i = 1; i <= n; ++i) put(std::int64_t(i * D));
        });
    }
    xml << (D == 2 ? "</Lines>\n" : "</Polys>\n")
        << "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
    std::string text = xml.str();
    text += data;
    text += "\n</AppendedData>\n</VTKFile>\n";
    writeTextAtomic(file, text);
}

template void writeBoundaryElements<2>(const fs::path&, const BoundaryElementSet<2>&);
template void writeBoundaryElements<3>(const fs::path&, const BoundaryElementSet<3>&);
template void writeBoundaryElementsVtp<2>(const fs::path&, const BoundaryElementSet<2>&);
template void writeBoundaryElementsVtp<3>(const fs::path&, const BoundaryElementSet<3>&);
template BoundaryElementSet<2> readBoundaryElements<2>(const fs::path&);
template BoundaryElementSet<3> readBoundaryElements<3>(const fs::path&);

} // namespace sph
