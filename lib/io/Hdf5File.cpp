#include "io/Hdf5File.h"

#include "io/TimeFolders.h"

#include <system_error>

namespace fs = std::filesystem;

namespace sph::hdf5 {

void silenceErrors() {
    static const bool done = [] {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        return true;
    }();
    (void)done;
}

std::string errorReason() {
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

void Context::fail(const std::string& what) const {
    const std::string reason = errorReason();
    std::string msg = file.string() + ": " + what;
    if (!reason.empty()) msg += " (HDF5: " + reason + ")";
    throw RunError(msg);
}

// ---------------------------------------------------------------- writing

Handle makeSpace(const Context& c, std::size_t n, int components) {
    hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(components)};
    return Handle(c.check(H5Screate_simple(components == 1 ? 1 : 2, dims, nullptr),
                          "cannot create a dataspace"),
                  H5Sclose);
}

void writeDataset(const Context& c, hid_t parent, const std::string& name, hid_t fileType,
                  hid_t memType, std::size_t n, int components, const void* buf) {
    Handle space = makeSpace(c, n, components);
    Handle set(c.check(H5Dcreate2(parent, name.c_str(), fileType, space.get(), H5P_DEFAULT,
                                  H5P_DEFAULT, H5P_DEFAULT),
                       "cannot create dataset '" + name + "'"),
               H5Dclose);
    if (n > 0)
        c.check(H5Dwrite(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf),
                "cannot write dataset '" + name + "'");
}

void writeScalarAttribute(const Context& c, hid_t obj, const std::string& name, hid_t fileType,
                          hid_t memType, const void* value) {
    Handle space(c.check(H5Screate(H5S_SCALAR), "cannot create a dataspace"), H5Sclose);
    Handle attr(c.check(H5Acreate2(obj, name.c_str(), fileType, space.get(), H5P_DEFAULT,
                                   H5P_DEFAULT),
                        "cannot create attribute '" + name + "'"),
                H5Aclose);
    c.check(H5Awrite(attr.get(), memType, value), "cannot write attribute '" + name + "'");
}

Handle stringType(const Context& c) {
    Handle t(c.check(H5Tcopy(H5T_C_S1), "cannot create a string type"), H5Tclose);
    c.check(H5Tset_size(t.get(), H5T_VARIABLE), "cannot create a string type");
    c.check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "cannot create a string type");
    return t;
}

void writeStringAttribute(const Context& c, hid_t obj, const std::string& name,
                          const std::string& value) {
    Handle type = stringType(c);
    const char* ptr = value.c_str();
    writeScalarAttribute(c, obj, name, type.get(), type.get(), &ptr);
}

void writeStringListAttribute(const Context& c, hid_t obj, const std::string& name,
                              const std::vector<std::string>& values) {
    std::vector<const char*> ptrs;
    for (const auto& v : values) ptrs.push_back(v.c_str());
    hsize_t n = values.size();
    Handle type = stringType(c);
    // A zero-length simple dataspace is not allowed for attributes: an empty list is null.
    Handle space(c.check(n > 0 ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL),
                         "cannot create a dataspace"),
                 H5Sclose);
    Handle attr(c.check(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                   H5P_DEFAULT),
                        "cannot create attribute '" + name + "'"),
                H5Aclose);
    if (n > 0)
        c.check(H5Awrite(attr.get(), type.get(), ptrs.data()), "cannot write attribute '" + name + "'");
}

void writeFileAtomically(const fs::path& file,
                         const std::function<void(const Context&, hid_t)>& contents) {
    silenceErrors();
    const Context c{file};
    fs::path tmp = file;
    tmp += ".tmp";
    std::error_code ec;
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
    try {
        // Strong close: every object is closed with the file, so the rename sees it complete.
        Handle fapl(c.check(H5Pcreate(H5P_FILE_ACCESS), "cannot create a property list"), H5Pclose);
        c.check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), "cannot set close degree");
        Handle h(c.check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()),
                         "cannot create " + tmp.string()),
                 H5Fclose);
        contents(c, h.get());
        c.check(H5Fflush(h.get(), H5F_SCOPE_GLOBAL), "cannot flush the file (disk full?)");
        if (H5Fclose(h.release()) < 0) c.fail("cannot close the file (disk full?)");
    } catch (...) {
        std::error_code ignore;
        fs::remove(tmp, ignore);
        throw;
    }
    commitTempFile(tmp, file);
}

// ---------------------------------------------------------------- reading

Handle openForRead(const Context& c, const std::string& what, const std::string& missingHint) {
    silenceErrors();
    std::error_code ec;
    if (!fs::exists(c.file, ec))
        throw RunError(c.file.string() + ": " + what + " does not exist" +
                       (missingHint.empty() ? "" : " (" + missingHint + ")"));
    if (!fs::is_regular_file(c.file, ec))
        throw RunError(c.file.string() + ": " + what + " is not a regular file");
    if (H5Fis_hdf5(c.file.c_str()) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        throw RunError(c.file.string() + ": not an HDF5 file (truncated or corrupt " + what + "?)");
    }
    Handle fapl(c.check(H5Pcreate(H5P_FILE_ACCESS), "cannot create a property list"), H5Pclose);
    H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
    return Handle(c.check(H5Fopen(c.file.c_str(), H5F_ACC_RDONLY, fapl.get()),
                          "cannot open the " + what + " (corrupt or truncated?)"),
                  H5Fclose);
}

bool hasLink(hid_t parent, const char* name) { return H5Lexists(parent, name, H5P_DEFAULT) > 0; }

Handle openDataset(const Context& c, hid_t parent, const std::string& name,
                   std::vector<hsize_t>& dims, const std::string& shownAs) {
    const std::string& path = shownAs.empty() ? name : shownAs;
    if (!hasLink(parent, name.c_str())) c.fail("missing dataset '" + path + "'");
    Handle set(c.check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "cannot open dataset '" + path + "'"),
               H5Dclose);
    Handle space(c.check(H5Dget_space(set.get()), "cannot read the shape of '" + path + "'"), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 1 || rank > 2)
        c.fail("dataset '" + path + "' has rank " + std::to_string(rank) + ", expected 1 or 2");
    dims.assign(static_cast<std::size_t>(rank), 0);
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    return set;
}

void readValues(const Context& c, hid_t set, const std::string& name, hid_t memType,
                H5T_class_t expectedClass, std::size_t count, void* buf) {
    Handle ftype(c.check(H5Dget_type(set), "cannot read the type of '" + name + "'"), H5Tclose);
    if (H5Tget_class(ftype.get()) != expectedClass)
        c.fail("dataset '" + name + "' has the wrong type (expected " +
               (expectedClass == H5T_FLOAT ? "floating-point" : "integer") + " values)");
    if (count == 0) return;
    c.check(H5Dread(set, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf), "cannot read dataset '" + name + "'");
}

void readDataset(const Context& c, hid_t parent, const std::string& name, std::size_t n,
                 int components, hid_t memType, H5T_class_t cls, void* buf) {
    std::vector<hsize_t> dims;
    Handle set = openDataset(c, parent, name, dims);
    const hsize_t cols = dims.size() == 2 ? dims[1] : 1;
    if (dims[0] != n || cols != static_cast<hsize_t>(components))
        c.fail("dataset '" + name + "' has shape (" + std::to_string(dims[0]) + " x " +
               std::to_string(cols) + "), expected (" + std::to_string(n) + " x " +
               std::to_string(components) + ")");
    readValues(c, set.get(), name, memType, cls, n * static_cast<std::size_t>(components), buf);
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
    Handle ftype(c.check(H5Aget_type(attr.get()), "cannot read an attribute's type"), H5Tclose);
    const H5T_class_t cls = H5Tget_class(ftype.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT)
        c.fail(std::string("attribute '") + name + "' is not a number");
    c.check(H5Aread(attr.get(), memType, value), std::string("cannot read attribute '") + name + "'");
    return true;
}

std::vector<std::string> readStringListAttribute(const Context& c, hid_t obj, const char* name) {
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
    c.check(H5Aread(attr.get(), mtype.get(), ptrs.data()), std::string("cannot read attribute '") + name + "'");
    for (char* p : ptrs) {
        out.emplace_back(p ? p : "");
        if (p) H5free_memory(p);
    }
    return out;
}

} // namespace sph::hdf5
