// constant/boundaryElements (HDF5 C API, in the style of io/StateFile.cpp: every failure
// names the file; written to <file>.tmp and renamed) and constant/boundaryElements.vtp.
#include "io/BoundaryElementsFile.h"

#include "core/InputError.h"
#include "io/TimeFolders.h"

#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace sph {

namespace {

constexpr int kFormatVersion = 1;

std::string hdf5Reason() {
    std::string reason;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned n, const H5E_error2_t* err, void* data) -> herr_t {
            if (n == 0 && err && err->desc && *err->desc) *static_cast<std::string*>(data) = err->desc;
            return 0;
        },
        &reason);
    H5Eclear2(H5E_DEFAULT);
    return reason;
}

class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle(hid_t id, Closer close) : id_(id), close_(close) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
    ~Handle() {
        if (id_ >= 0) close_(id_);
    }
    hid_t get() const { return id_; }
    hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }

private:
    hid_t id_;
    Closer close_;
};

struct Context {
    fs::path file;
    [[noreturn]] void fail(const std::string& what) const {
        const std::string reason = hdf5Reason();
        std::string msg = file.string() + ": " + what;
        if (!reason.empty()) msg += " (HDF5: " + reason + ")";
        throw RunError(msg);
    }
    template <class T>
    T check(T result, const std::string& what) const {
        if (result < 0) fail(what);
        return result;
    }
};

void silence() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void writeDataset(const Context& c, hid_t file, const char* name, hid_t fileType, hid_t memType,
                  std::size_t n, int components, const void* buf) {
    hsize_t dims[2] = {hsize_t(n), hsize_t(components)};
    Handle space(c.check(H5Screate_simple(components == 1 ? 1 : 2, dims, nullptr),
                         "cannot create a dataspace"),
                 H5Sclose);
    Handle set(c.check(H5Dcreate2(file, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                  H5P_DEFAULT),
                       std::string("cannot create dataset '") + name + "'"),
               H5Dclose);
    if (n > 0)
        c.check(H5Dwrite(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf),
                std::string("cannot write dataset '") + name + "'");
}

void writeAttribute(const Context& c, hid_t obj, const char* name, hid_t fileType, hid_t memType,
                    const void* value) {
    Handle space(c.check(H5Screate(H5S_SCALAR), "cannot create a dataspace"), H5Sclose);
    Handle attr(c.check(H5Acreate2(obj, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                        std::string("cannot create attribute '") + name + "'"),
                H5Aclose);
    c.check(H5Awrite(attr.get(), memType, value), std::string("cannot write attribute '") + name + "'");
}

Handle stringType(const Context& c) {
    Handle t(c.check(H5Tcopy(H5T_C_S1), "cannot create a string type"), H5Tclose);
    c.check(H5Tset_size(t.get(), H5T_VARIABLE), "cannot create a string type");
    c.check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "cannot create a string type");
    return t;
}

void writeStringList(const Context& c, hid_t obj, const char* name,
                     const std::vector<std::string>& values) {
    std::vector<const char*> ptrs;
    for (const auto& v : values) ptrs.push_back(v.c_str());
    hsize_t n = values.size();
    Handle type = stringType(c);
    // An empty list is a null dataspace (a zero-length simple one is not allowed for attributes).
    Handle space(c.check(n > 0 ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL),
                         "cannot create a dataspace"),
                 H5Sclose);
    Handle attr(c.check(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                        std::string("cannot create attribute '") + name + "'"),
                H5Aclose);
    if (n > 0)
        c.check(H5Awrite(attr.get(), type.get(), ptrs.data()),
                std::string("cannot write attribute '") + name + "'");
}

bool readAttribute(const Context& c, hid_t obj, const char* name, hid_t memType, void* value) {
    const htri_t exists = H5Aexists(obj, name);
    if (exists < 0) c.fail(std::string("cannot query attribute '") + name + "'");
    if (exists == 0) return false;
    Handle attr(c.check(H5Aopen(obj, name, H5P_DEFAULT), std::string("cannot open attribute '") + name + "'"),
                H5Aclose);
    Handle space(c.check(H5Aget_space(attr.get()), "cannot read an attribute's shape"), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1)
        c.fail(std::string("attribute '") + name + "' is not a single value");
    c.check(H5Aread(attr.get(), memType, value), std::string("cannot read attribute '") + name + "'");
    return true;
}

std::vector<std::string> readStringList(const Context& c, hid_t obj, const char* name) {
    std::vector<std::string> out;
    if (H5Aexists(obj, name) <= 0) c.fail(std::string("missing attribute '") + name + "'");
    Handle attr(c.check(H5Aopen(obj, name, H5P_DEFAULT), std::string("cannot open attribute '") + name + "'"),
                H5Aclose);
    Handle ftype(c.check(H5Aget_type(attr.get()), "cannot read an attribute's type"), H5Tclose);
    if (H5Tget_class(ftype.get()) != H5T_STRING || H5Tis_variable_str(ftype.get()) <= 0)
        c.fail(std::string("attribute '") + name + "' is not a list of strings");
    Handle space(c.check(H5Aget_space(attr.get()), "cannot read an attribute's shape"), H5Sclose);
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n <= 0) return out;
    std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
    Handle mtype = stringType(c);
    c.check(H5Aread(attr.get(), mtype.get(), ptrs.data()),
            std::string("cannot read attribute '") + name + "'");
    for (char* p : ptrs) {
        out.emplace_back(p ? p : "");
        if (p) H5free_memory(p);
    }
    return out;
}

void readDataset(const Context& c, hid_t file, const char* name, std::size_t n, int components,
                 hid_t memType, H5T_class_t cls, void* buf) {
    if (H5Lexists(file, name, H5P_DEFAULT) <= 0) c.fail(std::string("missing dataset '") + name + "'");
    Handle set(c.check(H5Dopen2(file, name, H5P_DEFAULT), std::string("cannot open dataset '") + name + "'"),
               H5Dclose);
    Handle space(c.check(H5Dget_space(set.get()), "cannot read a dataset's shape"), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 1};
    if (rank < 1 || rank > 2) c.fail(std::string("dataset '") + name + "' is not a list");
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    const hsize_t cols = rank == 2 ? dims[1] : 1;
    if (dims[0] != n || cols != hsize_t(components))
        c.fail(std::string("dataset '") + name + "' has shape (" + std::to_string(dims[0]) + " x " +
               std::to_string(cols) + "), expected (" + std::to_string(n) + " x " +
               std::to_string(components) + ")");
    Handle type(c.check(H5Dget_type(set.get()), "cannot read a dataset's type"), H5Tclose);
    if (H5Tget_class(type.get()) != cls) c.fail(std::string("dataset '") + name + "' has the wrong type");
    if (n > 0)
        c.check(H5Dread(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf),
                std::string("cannot read dataset '") + name + "'");
}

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
    silence();
    validate(file, e);
    const Context c{file};
    fs::path tmp = file;
    tmp += ".tmp";
    std::error_code ec;
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
    try {
        Handle h(c.check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                         "cannot create " + tmp.string()),
                 H5Fclose);
        const std::size_t n = e.size();
        writeDataset(c, h.get(), "centre", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, D, e.centre.data());
        writeDataset(c, h.get(), "normal", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, D, e.normal.data());
        writeDataset(c, h.get(), "area", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 1, e.area.data());
        writeDataset(c, h.get(), "patch", H5T_STD_I32LE, H5T_NATIVE_INT32, n, 1, e.patch.data());
        writeDataset(c, h.get(), "vertices", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, D * D,
                     e.vertices.data());
        const int dimension = D, version = kFormatVersion;
        const std::int64_t count = std::int64_t(n);
        writeAttribute(c, h.get(), "dimension", H5T_STD_I32LE, H5T_NATIVE_INT, &dimension);
        writeAttribute(c, h.get(), "formatVersion", H5T_STD_I32LE, H5T_NATIVE_INT, &version);
        writeAttribute(c, h.get(), "nElements", H5T_STD_I64LE, H5T_NATIVE_INT64, &count);
        writeStringList(c, h.get(), "patches", e.patches);
        c.check(H5Fflush(h.get(), H5F_SCOPE_GLOBAL), "cannot flush the file (disk full?)");
        if (H5Fclose(h.release()) < 0) c.fail("cannot close the file (disk full?)");
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
    commitTempFile(tmp, file);
}

template <int D>
BoundaryElementSet<D> readBoundaryElements(const fs::path& file) {
    silence();
    const Context c{file};
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw RunError(file.string() + ": boundary elements file does not exist");
    if (H5Fis_hdf5(file.c_str()) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        throw RunError(file.string() + ": not an HDF5 file (truncated or corrupt boundary elements?)");
    }
    Handle h(c.check(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open the file"), H5Fclose);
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
    e.patches = readStringList(c, h.get(), "patches");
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
