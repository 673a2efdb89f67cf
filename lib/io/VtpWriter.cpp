// <time>/particles.vtp: VTK XML PolyData, binary appended, raw (uncompressed), UInt64 block
// headers, little endian - the layout VTK's vtkXMLPolyDataWriter produces, written here
// directly from the particle arrays. Each array is streamed through a small chunk buffer, so
// writing costs no per-particle memory (VTK's writer first copies every field into its own
// arrays: about 100 B per particle at 200k particles in 3-D, more than the solver's own
// state). Points are always 3-D (z = 0 in 2-D) with one vertex cell each, so ParaView draws
// them in its default Surface representation. tests/io/VtpWriterTest.cpp reads the files
// back with VTK's own reader.
#include "io/VtpWriter.h"

#include "core/InputError.h"
#include "io/TimeFolders.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace sph {

namespace {

static_assert(std::numeric_limits<float>::is_iec559 && std::numeric_limits<double>::is_iec559,
              "VTK's Float32/Float64 are IEEE 754");

bool littleEndian() {
    const std::uint16_t one = 1;
    unsigned char b;
    std::memcpy(&b, &one, 1);
    return b == 1;
}

// Double to Float32 for the visual fields; values beyond float range become +-inf rather
// than undefined behaviour.
inline float toFloat(double x) {
    constexpr double big = std::numeric_limits<float>::max();
    if (x > big) return std::numeric_limits<float>::infinity();
    if (x < -big) return -std::numeric_limits<float>::infinity();
    return static_cast<float>(x);
}

struct ArrayDesc {
    const char* name;
    const char* type;        // VTK type name
    int components;
    std::size_t bytesPerValue;
};

// Writes one appended block: UInt64 byte count, then n * components values produced by
// value(i, k), converted to T, through a fixed-size chunk.
template <class T, class Fn>
void writeBlock(std::ofstream& out, std::size_t n, int components, Fn value) {
    const std::uint64_t bytes = std::uint64_t(n) * components * sizeof(T);
    out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    constexpr std::size_t chunk = 8192;
    std::array<T, chunk> buf;
    std::size_t fill = 0;
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < components; ++k) {
            buf[fill++] = value(i, k);
            if (fill == chunk) {
                out.write(reinterpret_cast<const char*>(buf.data()), std::streamsize(fill * sizeof(T)));
                fill = 0;
            }
        }
    out.write(reinterpret_cast<const char*>(buf.data()), std::streamsize(fill * sizeof(T)));
}

} // namespace

template <int D>
void writeParticlesVtp(const fs::path& file, const ParticleSet<D>& particles, const std::vector<Real>& p,
                       const std::vector<VtpPointArray>& extra) {
    const std::size_t n = particles.size();
    const char* field = p.size() != n ? "p" : particles.mismatchedField();
    if (field)
        throw RunError(file.string() + ": cannot write particles: field '" + field +
                       "' does not have one entry per particle (there are " + std::to_string(n) + ")");
    for (const VtpPointArray& e : extra)
        if (e.components < 1 || e.name.empty() || e.values.size() != n * std::size_t(e.components))
            throw RunError(file.string() + ": cannot write particles: point array '" + e.name + "' has " +
                           std::to_string(e.values.size()) + " values, expected " + std::to_string(n) +
                           " x " + std::to_string(e.components));
    if (!littleEndian()) throw RunError(file.string() + ": cannot write particles: big-endian host");

    // The XML header names each array and the offset of its block in the appended data.
    const ArrayDesc pointData[] = {{"U", "Float32", 3, 4},   {"p", "Float32", 1, 4},  {"rho", "Float32", 1, 4},
                                   {"mass", "Float32", 1, 4}, {"h", "Float32", 1, 4},  {"type", "UInt8", 1, 1},
                                   {"id", "Int64", 1, 8},    {"level", "Int8", 1, 1}};
    std::uint64_t offset = 0;
    auto next = [&](const ArrayDesc& a) {
        const std::uint64_t at = offset;
        offset += sizeof(std::uint64_t) + std::uint64_t(n) * a.components * a.bytesPerValue;
        return at;
    };
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "  <PolyData>\n"
        << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << "      <PointData Scalars=\"p\" Vectors=\"U\">\n";
    for (const auto& a : pointData)
        xml << "        <DataArray type=\"" << a.type << "\" Name=\"" << a.name << "\" NumberOfComponents=\""
            << a.components << "\" format=\"appended\" offset=\"" << next(a) << "\"/>\n";
    for (const VtpPointArray& e : extra)
        xml << "        <DataArray type=\"Float32\" Name=\"" << e.name << "\" NumberOfComponents=\""
            << e.components << "\" format=\"appended\" offset=\""
            << next({e.name.c_str(), "Float32", e.components, 4}) << "\"/>\n";
    xml << "      </PointData>\n"
        << "      <Points>\n";
    // Points in double precision: positions of small particles far from the origin need it.
    xml << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" offset=\""
        << next({"Points", "Float64", 3, 8}) << "\"/>\n"
        << "      </Points>\n"
        << "      <Verts>\n";
    // One vertex per point: connectivity 0..n-1 and (end) offsets 1..n.
    xml << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\""
        << next({"connectivity", "Int64", 1, 8}) << "\"/>\n";
    xml << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\""
        << next({"offsets", "Int64", 1, 8}) << "\"/>\n"
        << "      </Verts>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "  <AppendedData encoding=\"raw\">\n   _";

    // particles.vtp -> particles.tmp.vtp beside it, then renamed.
    fs::path tmp = file;
    tmp.replace_filename(file.stem().string() + ".tmp" + file.extension().string());
    std::error_code ec;
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw RunError(file.string() + ": cannot write particles (folder missing or not writable)");
        const std::string head = xml.str();
        out.write(head.data(), std::streamsize(head.size()));
        const auto& P = particles;
        writeBlock<float>(out, n, 3, [&](std::size_t i, int k) { return k < D ? toFloat(P.v[i][k]) : 0.0f; });
        writeBlock<float>(out, n, 1, [&](std::size_t i, int) { return toFloat(p[i]); });
        writeBlock<float>(out, n, 1, [&](std::size_t i, int) { return toFloat(P.rho[i]); });
        writeBlock<float>(out, n, 1, [&](std::size_t i, int) { return toFloat(P.mass[i]); });
        writeBlock<float>(out, n, 1, [&](std::size_t i, int) { return toFloat(P.h[i]); });
        writeBlock<std::uint8_t>(out, n, 1, [&](std::size_t i, int) { return P.type[i]; });
        writeBlock<std::int64_t>(out, n, 1, [&](std::size_t i, int) { return P.id[i]; });
        writeBlock<std::int8_t>(out, n, 1, [&](std::size_t i, int) { return P.level[i]; });
        for (const VtpPointArray& e : extra)
            writeBlock<float>(out, n, e.components, [&](std::size_t i, int k) {
                return toFloat(e.values[i * std::size_t(e.components) + std::size_t(k)]);
            });
        writeBlock<double>(out, n, 3, [&](std::size_t i, int k) { return k < D ? double(P.x[i][k]) : 0.0; });
        writeBlock<std::int64_t>(out, n, 1, [](std::size_t i, int) { return std::int64_t(i); });
        writeBlock<std::int64_t>(out, n, 1, [](std::size_t i, int) { return std::int64_t(i + 1); });
        out << "\n  </AppendedData>\n</VTKFile>\n";
        out.flush();
        if (!out) {
            out.close();
            std::error_code ignore;
            fs::remove(tmp, ignore);
            throw RunError(file.string() + ": cannot write particles (disk full?)");
        }
    }
    commitTempFile(tmp, file);
}

template void writeParticlesVtp<2>(const fs::path&, const ParticleSet<2>&, const std::vector<Real>&,
                                   const std::vector<VtpPointArray>&);
template void writeParticlesVtp<3>(const fs::path&, const ParticleSet<3>&, const std::vector<Real>&,
                                   const std::vector<VtpPointArray>&);

} // namespace sph
