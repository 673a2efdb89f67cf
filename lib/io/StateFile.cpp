// <time>/state.h5 with the HDF5 C API.
//
// Layout (docs/output-formats.md):
//   /x  (n x D) /v (n x D) /rho /mass /h  IEEE 64-bit little-endian doubles
//   /type uint8   /id int64   /level int8
//   /extra/<name>  (n) or (n x components) doubles, attribute "components"
//   root attributes: formatVersion, time, step, deltaT, dimension, nParticles, and every
//   StateInfo scalar (double) and string (variable-length UTF-8) under its own name.

#include "io/StateFile.h"

#include "core/InputError.h"
#include "io/Hdf5File.h"

#include <algorithm>
#include <cstring>
#include <set>
#include <utility>

namespace fs = std::filesystem;

namespace sph {

using namespace hdf5;

namespace {

constexpr int kFormatVersion = 1;

const std::set<std::string>& reservedAttributes() {
    static const std::set<std::string> names = {"formatVersion", "time",      "step",
                                                "deltaT",        "dimension", "nParticles"};
    return names;
}

// ---------------------------------------------------------------- writing

// An extra array: a dataset that also records its number of components.
void writeExtraDataset(const Context& c, hid_t group, const std::string& name, std::size_t n,
                       int components, const double* buf) {
    writeDataset(c, group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, components, buf);
    Handle set(c.check(H5Dopen2(group, name.c_str(), H5P_DEFAULT), "cannot reopen dataset '" + name + "'"),
               H5Dclose);
    const int value = components;
    writeScalarAttribute(c, set.get(), "components", H5T_STD_I32LE, H5T_NATIVE_INT, &value);
}

void checkName(const Context& c, const std::string& name, const char* what) {
    if (name.empty() || name == "." || name.find('/') != std::string::npos)
        throw RunError(c.file.string() + ": invalid " + what + " name '" + name +
                       "' (must be non-empty and contain no '/')");
}

template <int D>
void writeContents(const Context& c, hid_t file, const ParticleSet<D>& ps, const StateInfo& info,
                   const std::vector<ExtraArray>& extras) {
    static_assert(sizeof(Vec<D>) == D * sizeof(double), "Vec<D> must be D packed doubles");
    static_assert(std::is_same_v<Real, double>, "state files store Real as double");
    const std::size_t n = ps.size();

    writeDataset(c, file, "x", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, D, ps.x.data());
    writeDataset(c, file, "v", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, D, ps.v.data());
    writeDataset(c, file, "rho", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 1, ps.rho.data());
    writeDataset(c, file, "mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 1, ps.mass.data());
    writeDataset(c, file, "h", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 1, ps.h.data());
    writeDataset(c, file, "type", H5T_STD_U8LE, H5T_NATIVE_UINT8, n, 1, ps.type.data());
    writeDataset(c, file, "id", H5T_STD_I64LE, H5T_NATIVE_INT64, n, 1, ps.id.data());
    writeDataset(c, file, "level", H5T_STD_I8LE, H5T_NATIVE_INT8, n, 1, ps.level.data());

    // Extras, in a group that remembers the order they were written in.
    Handle gcpl(c.check(H5Pcreate(H5P_GROUP_CREATE), "cannot create a property list"), H5Pclose);
    c.check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
            "cannot set link creation order");
    Handle group(c.check(H5Gcreate2(file, "extra", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                         "cannot create group '/extra'"),
                 H5Gclose);
    for (const auto& e : extras)
        writeExtraDataset(c, group.get(), e.name, n, e.components, e.data.data());

    const std::int64_t nParticles = static_cast<std::int64_t>(n);
    const int dimension = D;
    const int version = kFormatVersion;
    writeScalarAttribute(c, file, "formatVersion", H5T_STD_I32LE, H5T_NATIVE_INT, &version);
    writeScalarAttribute(c, file, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &info.time);
    writeScalarAttribute(c, file, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &info.step);
    writeScalarAttribute(c, file, "deltaT", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &info.deltaT);
    writeScalarAttribute(c, file, "dimension", H5T_STD_I32LE, H5T_NATIVE_INT, &dimension);
    writeScalarAttribute(c, file, "nParticles", H5T_STD_I64LE, H5T_NATIVE_INT64, &nParticles);
    for (const auto& [name, value] : info.scalars)
        writeScalarAttribute(c, file, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
    for (const auto& [name, value] : info.strings) writeStringAttribute(c, file, name, value);
}

template <int D>
void validateForWrite(const Context& c, const ParticleSet<D>& ps, const StateInfo& info,
                      const std::vector<ExtraArray>& extras) {
    const std::size_t n = ps.size();
    if (const char* field = ps.mismatchedField())
        throw RunError(c.file.string() + ": cannot write state: field '" + field +
                       "' does not have one entry per particle (x has " + std::to_string(n) + ")");
    if (info.dimension != 0 && info.dimension != D)
        throw RunError(c.file.string() + ": cannot write state: StateInfo.dimension is " +
                       std::to_string(info.dimension) + " but the particles are " +
                       std::to_string(D) + "-D");

    std::set<std::string> seen;
    for (const auto& e : extras) {
        checkName(c, e.name, "extra array");
        if (!seen.insert(e.name).second)
            throw RunError(c.file.string() + ": extra array '" + e.name + "' given twice");
        if (e.components < 1)
            throw RunError(c.file.string() + ": extra array '" + e.name +
                           "' has components < 1");
        if (e.data.size() != n * static_cast<std::size_t>(e.components))
            throw RunError(c.file.string() + ": extra array '" + e.name + "' has " +
                           std::to_string(e.data.size()) + " values, expected " +
                           std::to_string(n) + " particles x " + std::to_string(e.components) +
                           " components");
    }
    std::set<std::string> attrs;
    auto attribute = [&](const std::string& name, const char* what) {
        checkName(c, name, what);
        if (reservedAttributes().count(name))
            throw RunError(c.file.string() + ": " + what + " name '" + name +
                           "' is reserved for the state file's own attributes");
        if (!attrs.insert(name).second)
            throw RunError(c.file.string() + ": '" + name +
                           "' is both a StateInfo scalar and a StateInfo string");
    };
    for (const auto& kv : info.scalars) attribute(kv.first, "StateInfo scalar");
    for (const auto& kv : info.strings) attribute(kv.first, "StateInfo string");
}

// ---------------------------------------------------------------- reading

// A particle field: shape (n) for components == 1, (n x components) otherwise.
template <class T>
void readField(const Context& c, hid_t file, const std::string& name, std::size_t n,
               int components, hid_t memType, H5T_class_t cls, T* buf) {
    std::vector<hsize_t> dims;
    Handle set = openDataset(c, file, name, dims);
    const bool shapeOk = components == 1 ? (dims.size() == 1 && dims[0] == n) ||
                                               (dims.size() == 2 && dims[0] == n && dims[1] == 1)
                                         : (dims.size() == 2 && dims[0] == n &&
                                            dims[1] == static_cast<hsize_t>(components));
    if (!shapeOk) {
        std::string shape = std::to_string(dims[0]);
        if (dims.size() == 2) shape += " x " + std::to_string(dims[1]);
        std::string expected = std::to_string(n);
        if (components != 1) expected += " x " + std::to_string(components);
        std::string msg = "dataset '" + name + "' has shape (" + shape + "), expected (" +
                          expected + ")";
        if (dims[0] != n) msg += ": attribute 'nParticles' is " + std::to_string(n);
        if (components != 1 && dims.size() == 2 && dims[0] == n)
            msg += ": the file holds " + std::to_string(dims[1]) + "-D vectors, not " +
                   std::to_string(components) + "-D";
        c.fail(msg);
    }
    readValues(c, set.get(), name, memType, cls, n * static_cast<std::size_t>(components), buf);
}

void requireAttribute(const Context& c, hid_t obj, const char* name, hid_t memType, void* value) {
    if (!readAttribute(c, obj, name, memType, value))
        c.fail(std::string("missing attribute '") + name + "' (not a sphSuite state file?)");
}

std::string readStringAttribute(const Context& c, hid_t attr, hid_t ftype,
                                const std::string& name) {
    Handle space(c.check(H5Aget_space(attr), "cannot read an attribute's shape"), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1)
        c.fail("attribute '" + name + "' is not a single string");
    if (H5Tis_variable_str(ftype) > 0) {
        Handle mtype(c.check(H5Tcopy(H5T_C_S1), "cannot create a string type"), H5Tclose);
        H5Tset_size(mtype.get(), H5T_VARIABLE);
        H5Tset_cset(mtype.get(), H5Tget_cset(ftype));
        char* ptr = nullptr;
        c.check(H5Aread(attr, mtype.get(), &ptr), ("cannot read attribute '" + name + "'"));
        std::string s = ptr ? ptr : "";
        if (ptr) H5free_memory(ptr);
        return s;
    }
    std::size_t size = H5Tget_size(ftype);
    Handle mtype(c.check(H5Tcopy(H5T_C_S1), "cannot create a string type"), H5Tclose);
    H5Tset_size(mtype.get(), size + 1);
    H5Tset_strpad(mtype.get(), H5T_STR_NULLTERM);
    H5Tset_cset(mtype.get(), H5Tget_cset(ftype));
    std::vector<char> buf(size + 1, '\0');
    c.check(H5Aread(attr, mtype.get(), buf.data()),
            ("cannot read attribute '" + name + "'"));
    return std::string(buf.data(), strnlen(buf.data(), buf.size()));
}

void readInfoEntries(const Context& c, hid_t file, StateInfo& info) {
    H5O_info_t oinfo;
#if H5_VERSION_GE(1, 12, 0)
    c.check(H5Oget_info3(file, &oinfo, H5O_INFO_NUM_ATTRS), "cannot inspect the root group");
#else
    c.check(H5Oget_info2(file, &oinfo, H5O_INFO_NUM_ATTRS), "cannot inspect the root group");
#endif
    for (hsize_t i = 0; i < oinfo.num_attrs; ++i) {
        Handle attr(c.check(H5Aopen_by_idx(file, ".", H5_INDEX_NAME, H5_ITER_INC, i, H5P_DEFAULT,
                                           H5P_DEFAULT),
                            "cannot open a root attribute"),
                    H5Aclose);
        ssize_t len = H5Aget_name(attr.get(), 0, nullptr);
        if (len < 0) c.fail("cannot read an attribute name");
        std::string name(static_cast<std::size_t>(len) + 1, '\0');
        H5Aget_name(attr.get(), name.size(), name.data());
        name.resize(static_cast<std::size_t>(len));
        if (reservedAttributes().count(name)) continue;
        Handle ftype(c.check(H5Aget_type(attr.get()), "cannot read an attribute's type"), H5Tclose);
        H5T_class_t cls = H5Tget_class(ftype.get());
        if (cls == H5T_FLOAT || cls == H5T_INTEGER) {
            double value = 0;
            readAttribute(c, file, name.c_str(), H5T_NATIVE_DOUBLE, &value);
            info.scalars[name] = value;
        } else if (cls == H5T_STRING) {
            info.strings[name] = readStringAttribute(c, attr.get(), ftype.get(), name);
        } // other attribute kinds (arrays, compounds) written by other tools are ignored
    }
}

void readExtras(const Context& c, hid_t file, std::size_t n, std::vector<ExtraArray>& extras) {
    extras.clear();
    if (!hasLink(file, "extra")) return;
    Handle group(c.check(H5Gopen2(file, "extra", H5P_DEFAULT), "cannot open group '/extra'"),
                 H5Gclose);
    H5G_info_t ginfo;
    c.check(H5Gget_info(group.get(), &ginfo), "cannot inspect group '/extra'");

    // Creation order if the group tracks it (files written here do), else name order.
    H5_index_t index = H5_INDEX_CRT_ORDER;
    {
        Handle gcpl(H5Gget_create_plist(group.get()), H5Pclose);
        unsigned flags = 0;
        if (!gcpl.valid() || H5Pget_link_creation_order(gcpl.get(), &flags) < 0 ||
            !(flags & H5P_CRT_ORDER_INDEXED))
            index = H5_INDEX_NAME;
        H5Eclear2(H5E_DEFAULT);
    }
    for (hsize_t i = 0; i < ginfo.nlinks; ++i) {
        ssize_t len = H5Lget_name_by_idx(group.get(), ".", index, H5_ITER_INC, i, nullptr, 0,
                                         H5P_DEFAULT);
        if (len < 0) c.fail("cannot read a name in group '/extra'");
        std::string name(static_cast<std::size_t>(len) + 1, '\0');
        H5Lget_name_by_idx(group.get(), ".", index, H5_ITER_INC, i, name.data(), name.size(),
                           H5P_DEFAULT);
        name.resize(static_cast<std::size_t>(len));
        const std::string path = "/extra/" + name;

        std::vector<hsize_t> dims;
        Handle set = openDataset(c, group.get(), name, dims, path);
        if (dims[0] != n)
            c.fail("dataset '" + path + "' has " + std::to_string(dims[0]) +
                   " rows, expected one per particle (" + std::to_string(n) + ")");
        int components = dims.size() == 2 ? static_cast<int>(dims[1]) : 1;
        if (components < 1) c.fail("dataset '" + path + "' has no components");
        int stored = 0;
        if (readAttribute(c, set.get(), "components", H5T_NATIVE_INT, &stored) &&
            stored != components)
            c.fail("dataset '" + path + "' says it has " + std::to_string(stored) +
                   " components but its shape has " + std::to_string(components));
        ExtraArray e;
        e.name = name;
        e.components = components;
        e.data.resize(n * static_cast<std::size_t>(components));
        readValues(c, set.get(), path, H5T_NATIVE_DOUBLE, H5T_FLOAT, e.data.size(),
                   e.data.data());
        extras.push_back(std::move(e));
    }
}

Handle openForRead(const Context& c) { return hdf5::openForRead(c, "state file"); }

} // namespace

template <int D>
void writeStateFile(const fs::path& file, const ParticleSet<D>& particles, const StateInfo& info,
                    const std::vector<ExtraArray>& extras) {
    validateForWrite(Context{file}, particles, info, extras);
    writeFileAtomically(file, [&](const Context& c, hid_t h) { writeContents(c, h, particles, info, extras); });
}

template <int D>
void readStateFile(const fs::path& file, ParticleSet<D>& particles, StateInfo& info,
                   std::vector<ExtraArray>* extras) {
    Context c{file};
    Handle h = openForRead(c);
    const hid_t f = h.get();

    int version = kFormatVersion;
    readAttribute(c, f, "formatVersion", H5T_NATIVE_INT, &version);
    if (version > kFormatVersion)
        c.fail("state file format version " + std::to_string(version) +
               " is newer than this program reads (" + std::to_string(kFormatVersion) + ")");
    int dimension = 0;
    requireAttribute(c, f, "dimension", H5T_NATIVE_INT, &dimension);
    if (dimension != D)
        c.fail("the state is " + std::to_string(dimension) + "-D but a " + std::to_string(D) +
               "-D case is being run (check 'dimension' in constant/physicalProperties)");
    std::int64_t nParticles = -1;
    requireAttribute(c, f, "nParticles", H5T_NATIVE_INT64, &nParticles);
    if (nParticles < 0) c.fail("attribute 'nParticles' is negative");
    StateInfo in;
    in.dimension = dimension;
    requireAttribute(c, f, "time", H5T_NATIVE_DOUBLE, &in.time);
    requireAttribute(c, f, "step", H5T_NATIVE_INT64, &in.step);
    requireAttribute(c, f, "deltaT", H5T_NATIVE_DOUBLE, &in.deltaT);
    readInfoEntries(c, f, in);

    const std::size_t n = static_cast<std::size_t>(nParticles);
    ParticleSet<D> ps;
    ps.resize(n);
    readField(c, f, "x", n, D, H5T_NATIVE_DOUBLE, H5T_FLOAT, ps.x.data());
    readField(c, f, "v", n, D, H5T_NATIVE_DOUBLE, H5T_FLOAT, ps.v.data());
    readField(c, f, "rho", n, 1, H5T_NATIVE_DOUBLE, H5T_FLOAT, ps.rho.data());
    readField(c, f, "mass", n, 1, H5T_NATIVE_DOUBLE, H5T_FLOAT, ps.mass.data());
    readField(c, f, "h", n, 1, H5T_NATIVE_DOUBLE, H5T_FLOAT, ps.h.data());
    readField(c, f, "type", n, 1, H5T_NATIVE_UINT8, H5T_INTEGER, ps.type.data());
    readField(c, f, "id", n, 1, H5T_NATIVE_INT64, H5T_INTEGER, ps.id.data());
    readField(c, f, "level", n, 1, H5T_NATIVE_INT8, H5T_INTEGER, ps.level.data());
    for (std::size_t i = 0; i < n; ++i)
        if (ps.type[i] > static_cast<std::uint8_t>(ParticleType::body))
            c.fail("dataset 'type' holds " + std::to_string(int(ps.type[i])) + " at particle " +
                   std::to_string(i) + " (expected 0 fluid, 1 wall or 2 body)");

    std::vector<ExtraArray> ex;
    if (extras) readExtras(c, f, n, ex);

    // Only now, with everything read and checked, replace the caller's data.
    particles = std::move(ps);
    info = std::move(in);
    if (extras) *extras = std::move(ex);
}

int stateFileDimension(const fs::path& file) {
    Context c{file};
    Handle h = openForRead(c);
    int dimension = 0;
    requireAttribute(c, h.get(), "dimension", H5T_NATIVE_INT, &dimension);
    if (dimension != 2 && dimension != 3)
        c.fail("attribute 'dimension' is " + std::to_string(dimension) + ", expected 2 or 3");
    return dimension;
}

template void writeStateFile<2>(const fs::path&, const ParticleSet<2>&, const StateInfo&,
                                const std::vector<ExtraArray>&);
template void writeStateFile<3>(const fs::path&, const ParticleSet<3>&, const StateInfo&,
                                const std::vector<ExtraArray>&);
template void readStateFile<2>(const fs::path&, ParticleSet<2>&, StateInfo&,
                               std::vector<ExtraArray>*);
template void readStateFile<3>(const fs::path&, ParticleSet<3>&, StateInfo&,
                               std::vector<ExtraArray>*);

} // namespace sph
