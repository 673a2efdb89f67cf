// <time>/particles.vtp with VTK's XML PolyData writer (binary, appended, uncompressed).
// Points are always 3-D (z = 0 in 2-D) with one vertex cell each, so ParaView draws them in
// its default Surface representation.

#include "io/VtpWriter.h"

#include "core/InputError.h"
#include "io/TimeFolders.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkTypeInt8Array.h>
#include <vtkTypeUInt8Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <limits>
#include <string>
#include <system_error>

namespace fs = std::filesystem;

namespace sph {

namespace {

// Collects VTK's error messages instead of letting them go to stderr.
class ErrorCatcher : public vtkCommand {
public:
    static ErrorCatcher* New() { return new ErrorCatcher; }
    void Execute(vtkObject*, unsigned long, void* callData) override {
        if (callData && message.empty()) message = static_cast<const char*>(callData);
    }
    std::string message;
};

// Double to Float32 for the visual fields; values beyond float range become +-inf rather
// than undefined behaviour.
inline float toFloat(double x) {
    constexpr double big = std::numeric_limits<float>::max();
    if (x > big) return std::numeric_limits<float>::infinity();
    if (x < -big) return -std::numeric_limits<float>::infinity();
    return static_cast<float>(x);
}

void addScalar(vtkPointData* pd, const char* name, const std::vector<Real>& values) {
    vtkNew<vtkFloatArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(1);
    a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    float* out = a->GetPointer(0);
    for (std::size_t i = 0; i < values.size(); ++i) out[i] = toFloat(values[i]);
    pd->AddArray(a);
}

} // namespace

template <int D>
void writeParticlesVtp(const fs::path& file, const ParticleSet<D>& particles,
                       const std::vector<Real>& p) {
    const std::size_t n = particles.size();
    auto same = [&](std::size_t m, const char* field) {
        if (m != n)
            throw RunError(file.string() + ": cannot write particles: field '" + field +
                           "' has " + std::to_string(m) + " entries but there are " +
                           std::to_string(n) + " particles");
    };
    same(particles.v.size(), "v");
    same(particles.rho.size(), "rho");
    same(particles.mass.size(), "mass");
    same(particles.h.size(), "h");
    same(particles.type.size(), "type");
    same(particles.id.size(), "id");
    same(particles.level.size(), "level");
    same(p.size(), "p");

    const vtkIdType nv = static_cast<vtkIdType>(n);

    // Points in double precision: positions of small particles far from the origin need it.
    vtkNew<vtkDoubleArray> xyz;
    xyz->SetNumberOfComponents(3);
    xyz->SetNumberOfTuples(nv);
    double* px = xyz->GetPointer(0);
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) px[3 * i + k] = k < D ? particles.x[i][k] : 0.0;
    }
    vtkNew<vtkPoints> points;
    points->SetData(xyz);

    // One vertex per point: offsets 0..n, connectivity 0..n-1.
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfTuples(nv + 1);
    connectivity->SetNumberOfTuples(nv);
    for (vtkIdType i = 0; i < nv; ++i) {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(nv, nv);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);

    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetVerts(verts);
    vtkPointData* pd = poly->GetPointData();

    {
        vtkNew<vtkFloatArray> u;
        u->SetName("U");
        u->SetNumberOfComponents(3);
        u->SetNumberOfTuples(nv);
        float* out = u->GetPointer(0);
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k)
                out[3 * i + k] = k < D ? toFloat(particles.v[i][k]) : 0.0f;
        pd->AddArray(u);
    }
    addScalar(pd, "p", p);
    addScalar(pd, "rho", particles.rho);
    addScalar(pd, "mass", particles.mass);
    addScalar(pd, "h", particles.h);
    {
        vtkNew<vtkTypeUInt8Array> a;
        a->SetName("type");
        a->SetNumberOfTuples(nv);
        for (vtkIdType i = 0; i < nv; ++i) a->SetValue(i, particles.type[static_cast<std::size_t>(i)]);
        pd->AddArray(a);
    }
    {
        vtkNew<vtkTypeInt64Array> a;
        a->SetName("id");
        a->SetNumberOfTuples(nv);
        for (vtkIdType i = 0; i < nv; ++i) a->SetValue(i, particles.id[static_cast<std::size_t>(i)]);
        pd->AddArray(a);
    }
    {
        vtkNew<vtkTypeInt8Array> a;
        a->SetName("level");
        a->SetNumberOfTuples(nv);
        for (vtkIdType i = 0; i < nv; ++i)
            a->SetValue(i, particles.level[static_cast<std::size_t>(i)]);
        pd->AddArray(a);
    }
    pd->SetActiveScalars("p");
    pd->SetActiveVectors("U");

    // particles.vtp -> particles.tmp.vtp beside it.
    fs::path tmp = file;
    tmp.replace_filename(file.stem().string() + ".tmp" + file.extension().string());
    std::error_code ec;
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);

    vtkNew<ErrorCatcher> catcher;
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->AddObserver(vtkCommand::ErrorEvent, catcher);
    writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, catcher);
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();   // raw binary, not base64
    writer->SetCompressorTypeToNone();
    writer->SetHeaderTypeToUInt64();   // arrays beyond 4 GiB
    writer->SetByteOrderToLittleEndian();
    const int ok = writer->Write();
    if (!ok || writer->GetErrorCode() != 0) {
        std::error_code ignore;
        fs::remove(tmp, ignore);
        // VTK's message is "ERROR: In <source>, line N\n<class> (<address>): <what>\n":
        // keep <what>.
        std::string why = catcher->message;
        while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
        if (auto nl = why.rfind('\n'); nl != std::string::npos) why = why.substr(nl + 1);
        if (auto colon = why.find("): "); colon != std::string::npos) why = why.substr(colon + 3);
        throw RunError(file.string() + ": cannot write particles" +
                       (why.empty() ? std::string(" (disk full or folder not writable?)")
                                    : ": " + why));
    }
    commitTempFile(tmp, file);
}

template void writeParticlesVtp<2>(const fs::path&, const ParticleSet<2>&, const std::vector<Real>&);
template void writeParticlesVtp<3>(const fs::path&, const ParticleSet<3>&, const std::vector<Real>&);

} // namespace sph
