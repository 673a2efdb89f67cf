// OpenFOAM-style time folders: names, listing, the <case>.pvd collection, purgeWrite and
// atomic (temporary file + rename) writes.

#include "io/TimeFolders.h"

#include "core/InputError.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sph {

namespace {

// Best-effort fsync of a file or folder: a crash right after a rename must not leave an
// empty file under the final name. Failure here is not an error (some file systems refuse).
void syncPath(const fs::path& p, bool directory) {
    int fd = ::open(p.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
    if (fd < 0) return;
    (void)::fsync(fd);
    ::close(fd);
}

std::string quoted(const fs::path& p) {
    // Appended piecewise: "'" + s + "'" trips GCC 12's -Wrestrict false positive (PR 105651).
    std::string s(1, '\'');
    s += p.string();
    s += '\'';
    return s;
}

} // namespace

std::string timeName(double t, int precision) {
    if (precision < 1) precision = 1;
    if (precision > 17) precision = 17;
    // -0 and round-off residue around zero (e.g. 0.1 + 0.2 - 0.3) are the 0 folder.
    if (t == 0.0 || std::abs(t) < 1e-15) return "0";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, t);
    return buf;
}

std::string timeName(double t) { return timeName(t, 6); }

bool parseTimeName(const std::string& name, double& t) {
    if (name.empty()) return false;
    const char* first = name.data();
    const char* last = first + name.size();
    double value = 0;
    // chars_format::general: no leading '+', no whitespace, no hexadecimal.
    auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
    if (ec != std::errc() || ptr != last || !std::isfinite(value)) return false;
    t = value;
    return true;
}

std::vector<TimeFolder> listTimeFolders(const fs::path& caseDir) {
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec))
        throw RunError(quoted(caseDir) + ": case directory does not exist or is not a directory");
    std::vector<TimeFolder> folders;
    fs::directory_iterator it(caseDir, ec), end;
    if (ec) throw RunError(quoted(caseDir) + ": cannot list the case directory: " + ec.message());
    for (; it != end; it.increment(ec)) {
        if (ec) break;
        std::error_code ec2;
        if (!it->is_directory(ec2)) continue;
        double t = 0;
        if (parseTimeName(it->path().filename().string(), t)) folders.push_back({t, it->path()});
    }
    if (ec) throw RunError(quoted(caseDir) + ": cannot list the case directory: " + ec.message());
    std::sort(folders.begin(), folders.end(), [](const TimeFolder& a, const TimeFolder& b) {
        if (a.time != b.time) return a.time < b.time;
        return a.path.filename().string() < b.path.filename().string();
    });
    return folders;
}

fs::path pvdFile(const fs::path& caseDir) {
    std::error_code ec;
    fs::path abs = fs::weakly_canonical(fs::absolute(caseDir, ec), ec);
    if (ec) abs = fs::absolute(caseDir).lexically_normal();
    if (!abs.has_filename()) abs = abs.parent_path();   // trailing separator
    std::string name = abs.filename().string();
    if (name.empty()) name = "case";                     // the root folder: unlikely
    return caseDir / (name + ".pvd");
}

void writePvd(const fs::path& caseDir) {
    std::ostringstream os;
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "  <Collection>\n";
    for (const auto& f : listTimeFolders(caseDir)) {
        std::error_code ec;
        if (!fs::is_regular_file(f.path / "particles.vtp", ec)) continue;
        // The folder's own name is both the time value and the path: it is a plain number,
        // so it needs no XML escaping, and it is exactly what is on disk.
        const std::string name = f.path.filename().string();
        os << "    <DataSet timestep=\"" << name << "\" group=\"\" part=\"0\" file=\"" << name
           << "/particles.vtp\"/>\n";
    }
    os << "  </Collection>\n"
       << "</VTKFile>\n";
    writeTextAtomic(pvdFile(caseDir), os.str());
}

void purgeTimeFolders(const fs::path& caseDir, int keep) {
    if (keep <= 0) return;
    std::vector<TimeFolder> folders;
    for (auto& f : listTimeFolders(caseDir))
        if (f.time != 0.0) folders.push_back(std::move(f));   // never the 0 folder
    if (folders.size() <= static_cast<std::size_t>(keep)) return;
    const std::size_t remove = folders.size() - static_cast<std::size_t>(keep);
    for (std::size_t i = 0; i < remove; ++i) {
        std::error_code ec;
        fs::remove_all(folders[i].path, ec);
        if (ec)
            throw RunError(quoted(folders[i].path) + ": cannot remove old time folder (purgeWrite): " +
                           ec.message());
    }
}

void commitTempFile(const fs::path& tmp, const fs::path& file) {
    syncPath(tmp, false);
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec) {
        std::error_code ignore;
        fs::remove(tmp, ignore);
        throw RunError(quoted(file) + ": cannot rename the temporary file " + quoted(tmp) +
                       " into place: " + ec.message());
    }
    fs::path dir = file.parent_path();
    syncPath(dir.empty() ? fs::path(".") : dir, true);
}

void writeTextAtomic(const fs::path& file, const std::string& text) {
    fs::path tmp = file;
    tmp += ".tmp";
    std::error_code ec;
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw RunError(quoted(file) + ": cannot open " + quoted(tmp) + " for writing");
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.flush();
        if (!out) {
            out.close();
            std::error_code ignore;
            fs::remove(tmp, ignore);
            throw RunError(quoted(file) + ": write failed (disk full?)");
        }
    }
    commitTempFile(tmp, file);
}

} // namespace sph
