// <case>/constant/boundaryParticles.h5 with the HDF5 C API, in the style of io/StateFile.cpp:
// every failure names the file; written to <file>.tmp and renamed.

#include "io/BoundaryParticlesFile.h"

#include "core/InputError.h"
#include "io/TimeFolders.h"

#include <hdf5.h>

#include <string>
#include <system_error>
#include <type_traits>
#include <utility>

namespace fs = std::filesystem;

namespace sph {

namespace {

// The innermost message on HDF5's error stack, or "".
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

// Reads dataset `name` of shape (n) (components == 1) or (n x components) into buf.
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

} // namespace

template <int D>
void writeBoundaryParticles(const fs::path& file, const BoundaryParticleData<D>& data) {
    static_assert(sizeof(Vec<D>) == D * sizeof(double) && std::is_same_v<Real, double>,
                  "normals are stored as D packed doubles");
    silence();
    const Context c{file};
    const std::size_t n = data.id.size();
    if (data.normal.size() != n || data.distance.size() != n)
        throw RunError(file.string() + ": cannot write boundary particles: " + std::to_string(n) +
                       " ids, " + std::to_string(data.normal.size()) + " normals, " +
                       std::to_string(data.distance.size()) + " distances");
    fs::path tmp = file;
    tmp += ".tmp";
    std::error_code ec;
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
    try {
        Handle fapl(c.check(H5Pcreate(H5P_FILE_ACCESS), "cannot create a property list"), H5Pclose);
        c.check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), "cannot set close degree");
        Handle h(c.check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()),
                         "cannot create " + tmp.string()),
                 H5Fclose);
        writeDataset(c, h.get(), "id", H5T_STD_I64LE, H5T_NATIVE_INT64, n, 1, data.id.data());
        writeDataset(c, h.get(), "normal", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, D, data.normal.data());
        writeDataset(c, h.get(), "distance", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 1, data.distance.data());
        const int dimension = D;
        const std::int64_t count = std::int64_t(n);
        writeAttribute(c, h.get(), "dimension", H5T_STD_I32LE, H5T_NATIVE_INT, &dimension);
        writeAttribute(c, h.get(), "nParticles", H5T_STD_I64LE, H5T_NATIVE_INT64, &count);
        c.check(H5Fflush(h.get(), H5F_SCOPE_GLOBAL), "cannot flush the file (disk full?)");
        if (H5Fclose(h.release()) < 0) c.fail("cannot close the file (disk full?)");
    } catch (...) {
        std::error_code ignore;
        fs::remove(tmp, ignore);
        throw;
    }
    commitTempFile(tmp, file);
}

template <int D>
BoundaryParticleData<D> readBoundaryParticles(const fs::path& file) {
    silence();
    const Context c{file};
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        throw RunError(file.string() + ": boundary particle file does not exist (run sphPreProcess)");
    if (H5Fis_hdf5(file.c_str()) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        throw RunError(file.string() + ": not an HDF5 file (truncated or corrupt?)");
    }
    Handle h(c.check(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open the file"), H5Fclose);
    int dimension = 0;
    if (!readAttribute(c, h.get(), "dimension", H5T_NATIVE_INT, &dimension))
        c.fail("missing attribute 'dimension' (not a sphSuite boundary particle file?)");
    if (dimension != D)
        c.fail("the boundary particles are " + std::to_string(dimension) + "-D but a " +
               std::to_string(D) + "-D case is being run (run sphPreProcess again)");
    // The length of "id" gives n (nParticles, when present, must agree).
    hsize_t n = 0;
    {
        if (H5Lexists(h.get(), "id", H5P_DEFAULT) <= 0) c.fail("missing dataset 'id'");
        Handle set(c.check(H5Dopen2(h.get(), "id", H5P_DEFAULT), "cannot open dataset 'id'"), H5Dclose);
        Handle space(c.check(H5Dget_space(set.get()), "cannot read the shape of 'id'"), H5Sclose);
        if (H5Sget_simple_extent_ndims(space.get()) != 1) c.fail("dataset 'id' is not a list");
        H5Sget_simple_extent_dims(space.get(), &n, nullptr);
    }
    std::int64_t stored = -1;
    if (readAttribute(c, h.get(), "nParticles", H5T_NATIVE_INT64, &stored) && stored != std::int64_t(n))
        c.fail("attribute 'nParticles' is " + std::to_string(stored) + " but 'id' holds " +
               std::to_string(n) + " values");
    BoundaryParticleData<D> d;
    d.id.resize(n);
    d.normal.resize(n);
    d.distance.resize(n);
    readDataset(c, h.get(), "id", n, 1, H5T_NATIVE_INT64, H5T_INTEGER, d.id.data());
    readDataset(c, h.get(), "normal", n, D, H5T_NATIVE_DOUBLE, H5T_FLOAT, d.normal.data());
    readDataset(c, h.get(), "distance", n, 1, H5T_NATIVE_DOUBLE, H5T_FLOAT, d.distance.data());
    return d;
}

template void writeBoundaryParticles<2>(const fs::path&, const BoundaryParticleData<2>&);
template void writeBoundaryParticles<3>(const fs::path&, const BoundaryParticleData<3>&);
template BoundaryParticleData<2> readBoundaryParticles<2>(const fs::path&);
template BoundaryParticleData<3> readBoundaryParticles<3>(const fs::path&);

} // namespace sph
