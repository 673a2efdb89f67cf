// <case>/constant/boundaryParticles.h5 (io/Hdf5File.h: every failure names the file;
// written to <file>.tmp and renamed).

#include "io/BoundaryParticlesFile.h"

#include "core/InputError.h"
#include "io/Hdf5File.h"


#include <string>
#include <type_traits>
#include <vector>

namespace fs = std::filesystem;

namespace sph {

using namespace hdf5;

template <int D>
void writeBoundaryParticles(const fs::path& file, const BoundaryParticleData<D>& data) {
    static_assert(sizeof(Vec<D>) == D * sizeof(double) && std::is_same_v<Real, double>,
                  "normals are stored as D packed doubles");
    const std::size_t n = data.id.size();
    if (data.normal.size() != n || data.distance.size() != n)
        throw RunError(file.string() + ": cannot write boundary particles: " + std::to_string(n) +
                       " ids, " + std::to_string(data.normal.size()) + " normals, " +
                       std::to_string(data.distance.size()) + " distances");
    writeFileAtomically(file, [&](const Context& c, hid_t h) {
        writeDataset(c, h, "id", H5T_STD_I64LE, H5T_NATIVE_INT64, n, 1, data.id.data());
        writeDataset(c, h, "normal", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, D, data.normal.data());
        writeDataset(c, h, "distance", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 1, data.distance.data());
        const int dimension = D;
        const std::int64_t count = std::int64_t(n);
        writeScalarAttribute(c, h, "dimension", H5T_STD_I32LE, H5T_NATIVE_INT, &dimension);
        writeScalarAttribute(c, h, "nParticles", H5T_STD_I64LE, H5T_NATIVE_INT64, &count);
    });
}

template <int D>
BoundaryParticleData<D> readBoundaryParticles(const fs::path& file) {
    const Context c{file};
    Handle h = openForRead(c, "boundary particle file", "run sphPreProcess");
    int dimension = 0;
    if (!readAttribute(c, h.get(), "dimension", H5T_NATIVE_INT, &dimension))
        c.fail("missing attribute 'dimension' (not a sphSuite boundary particle file?)");
    if (dimension != D)
        c.fail("the boundary particles are " + std::to_string(dimension) + "-D but a " +
               std::to_string(D) + "-D case is being run (run sphPreProcess again)");
    // The length of "id" gives n (nParticles, when present, must agree).
    hsize_t n = 0;
    {
        std::vector<hsize_t> dims;
        Handle set = openDataset(c, h.get(), "id", dims);
        if (dims.size() != 1) c.fail("dataset 'id' is not a list");
        n = dims[0];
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
