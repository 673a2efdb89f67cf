#pragma once
// The small HDF5 C-API toolkit shared by the suite's HDF5 files (io/StateFile.cpp,
// io/BoundaryParticlesFile.cpp, io/BoundaryElementsFile.cpp): owned identifiers, an error
// context that names the file in every message, checked dataset and attribute I/O, and
// whole-file write to <file>.tmp then rename, so a failed write never leaves a half file.
//
// Only io/*.cpp include this header (hdf5.h stays out of every other include path).

#include "core/InputError.h"

#include <hdf5.h>

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sph::hdf5 {

// Turns off HDF5's own printing to stderr (errors reach the user through RunError).
void silenceErrors();

// The innermost (most specific) message on HDF5's error stack, or ""; clears the stack.
std::string errorReason();

// One HDF5 identifier, closed with its own close function.
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer close) : id_(id), close_(close) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, H5I_INVALID_HID);
            close_ = o.close_;
        }
        return *this;
    }
    ~Handle() { reset(); }
    void reset() {
        if (id_ >= 0 && close_) close_(id_);
        id_ = H5I_INVALID_HID;
    }
    hid_t get() const { return id_; }
    hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }
    bool valid() const { return id_ >= 0; }

private:
    hid_t id_ = H5I_INVALID_HID;
    Closer close_ = nullptr;
};

// Error context: every failure names the file and adds HDF5's own reason when it has one.
struct Context {
    std::filesystem::path file;
    [[noreturn]] void fail(const std::string& what) const;
    // HDF5 calls return a negative hid_t or herr_t on failure.
    template <class T>
    T check(T result, const std::string& what) const {
        if (result < 0) fail(what);
        return result;
    }
};

// ---------------------------------------------------------------- writing

// A dataspace of shape (n) for components == 1, (n x components) otherwise.
Handle makeSpace(const Context& c, std::size_t n, int components);

// A contiguous dataset of n x components values; `buf` may be null when n == 0.
void writeDataset(const Context& c, hid_t parent, const std::string& name, hid_t fileType,
                  hid_t memType, std::size_t n, int components, const void* buf);

void writeScalarAttribute(const Context& c, hid_t obj, const std::string& name, hid_t fileType,
                          hid_t memType, const void* value);

// Variable-length UTF-8 string type.
Handle stringType(const Context& c);

void writeStringAttribute(const Context& c, hid_t obj, const std::string& name,
                          const std::string& value);

// A list of strings as one attribute (an empty list is a null dataspace).
void writeStringListAttribute(const Context& c, hid_t obj, const std::string& name,
                              const std::vector<std::string>& values);

// Creates <file>.tmp (parent folders too), calls `contents` with the open file, flushes,
// closes and renames it over `file`; on any failure the temporary is removed and the old
// `file` is left as it was.
void writeFileAtomically(const std::filesystem::path& file,
                         const std::function<void(const Context&, hid_t)>& contents);

// ---------------------------------------------------------------- reading

// Opens an existing file read-only. `what` names the kind of file in the messages
// ("state file", "boundary particle file"); `missingHint` is appended when it is absent.
Handle openForRead(const Context& c, const std::string& what, const std::string& missingHint = "");

bool hasLink(hid_t parent, const char* name);

// Opens dataset `name` (of rank 1 or 2) and returns its dimensions in `dims`; messages
// call it `shownAs` when given (a full path such as "/extra/name").
Handle openDataset(const Context& c, hid_t parent, const std::string& name,
                   std::vector<hsize_t>& dims, const std::string& shownAs = "");

// Reads `count` values of class `expectedClass` from an open dataset as `memType`.
void readValues(const Context& c, hid_t set, const std::string& name, hid_t memType,
                H5T_class_t expectedClass, std::size_t count, void* buf);

// Reads dataset `name` of shape (n) (components == 1, (n x 1) accepted too) or
// (n x components) into buf, checking shape and class.
void readDataset(const Context& c, hid_t parent, const std::string& name, std::size_t n,
                 int components, hid_t memType, H5T_class_t cls, void* buf);

// Reads a numeric scalar attribute as `memType`; returns false if it does not exist.
bool readAttribute(const Context& c, hid_t obj, const char* name, hid_t memType, void* value);

// A list-of-strings attribute written by writeStringListAttribute; a missing one is an error.
std::vector<std::string> readStringListAttribute(const Context& c, hid_t obj, const char* name);

} // namespace sph::hdf5
