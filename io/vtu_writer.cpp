// VTU output through vtkXMLUnstructuredGridWriter: appended raw binary, UInt64 headers.
#include "io/vtu_writer.hpp"

#include "io/atomic_file.hpp"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkErrorCode.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <stdexcept>

namespace sph::io {
namespace {

// VTK's unstructured-grid writer, writing to a stream of ours (VTK 9.1 keeps its stream protected).
class StreamWriter : public vtkXMLUnstructuredGridWriter {
  public:
    static StreamWriter* New();
    void writeTo(std::ostream* out) { this->Stream = out; }
    vtkTypeMacro(StreamWriter, vtkXMLUnstructuredGridWriter)
};
vtkStandardNewMacro(StreamWriter);

// The k-th frame's file, relative to the output folder.
std::string frameFile(int k) {
    char file[64];
    std::snprintf(file, sizeof file, "frames/frame_%05d.vtu", k);
    return file;
}

template <class Array, class Get>
void addPointArray(vtkUnstructuredGrid* grid, const char* name, int components, vtkIdType n, Get get) {
    vtkNew<Array> array;
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(n);
    auto* data = array->GetPointer(0);
    for (vtkIdType a = 0; a < n; ++a) get(a, data + a * components);
    grid->GetPointData()->AddArray(array);
}

void addField(vtkUnstructuredGrid* grid, const ParticleSet& ps, OutputField f) {
    const vtkIdType n = ps.size();
    const std::string name = fieldName(f);
    switch (f) {
    case OutputField::Velocity:
        addPointArray<vtkFloatArray>(grid, name.c_str(), 3, n, [&](vtkIdType a, float* out) {
            out[0] = static_cast<float>(ps.v[a].x());
            out[1] = static_cast<float>(ps.v[a].y());
            out[2] = 0.0f;
        });
        break;
    case OutputField::Pressure:
        addPointArray<vtkFloatArray>(grid, name.c_str(), 1, n,
                                     [&](vtkIdType a, float* out) { *out = static_cast<float>(ps.p[a]); });
        break;
    case OutputField::Density:
        addPointArray<vtkFloatArray>(grid, name.c_str(), 1, n,
                                     [&](vtkIdType a, float* out) { *out = static_cast<float>(ps.rho[a]); });
        break;
    case OutputField::Type:
        addPointArray<vtkIntArray>(grid, name.c_str(), 1, n,
                                   [&](vtkIdType a, int* out) { *out = static_cast<int>(ps.type[a]); });
        break;
    case OutputField::Id:
        addPointArray<vtkIntArray>(grid, name.c_str(), 1, n, [&](vtkIdType a, int* out) { *out = ps.id[a]; });
        break;
    }
}

} // namespace

std::vector<OutputField> defaultOutputFields() {
    return {OutputField::Velocity, OutputField::Pressure, OutputField::Density, OutputField::Type,
            OutputField::Id};
}

std::string fieldName(OutputField f) {
    switch (f) {
    case OutputField::Velocity:
        return "Velocity";
    case OutputField::Pressure:
        return "Pressure";
    case OutputField::Density:
        return "Density";
    case OutputField::Type:
        return "Type";
    case OutputField::Id:
        return "ID";
    }
    return "?";
}

void writeVtu(const std::filesystem::path& path, const ParticleSet& ps,
              const std::vector<OutputField>& fields, const std::vector<ExtraField>& extras, double t) {
    const vtkIdType n = ps.size();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(n);
    auto* xyz = static_cast<float*>(points->GetVoidPointer(0));
    for (vtkIdType a = 0; a < n; ++a) {
        xyz[3 * a] = static_cast<float>(ps.r[a].x());
        xyz[3 * a + 1] = static_cast<float>(ps.r[a].y());
        xyz[3 * a + 2] = 0.0f;
    }
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfValues(n + 1);
    connectivity->SetNumberOfValues(n);
    for (vtkIdType a = 0; a <= n; ++a) offsets->SetValue(a, a);
    for (vtkIdType a = 0; a < n; ++a) connectivity->SetValue(a, a);
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);

    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    grid->SetCells(VTK_VERTEX, cells);
    for (OutputField f : fields) addField(grid, ps, f);
    for (const ExtraField& e : extras) {
        vtkNew<vtkFloatArray> array;
        array->SetName(e.name.c_str());
        array->SetNumberOfTuples(n);
        e.fill(ps, t, array->GetPointer(0));
        grid->GetPointData()->AddArray(array);
    }

    // VTK writes through writeFileAtomically's stream, which checks every write (VTK's own file stream
    // missed a full disk and left a truncated frame) and leaves no partial file; the frame is never
    // held in memory whole (a string of it, and VTK's copy, cost 1.7 times the particles' own fields).
    vtkNew<StreamWriter> writer;
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    writer->SetHeaderTypeToUInt64();
    writeFileAtomically(path, [&](std::ostream& out) {
        writer->writeTo(&out);
        // A failure is reported once, by the exception below, not also by VTK's own multi-line log.
        const int warnings = vtkObject::GetGlobalWarningDisplay();
        vtkObject::GlobalWarningDisplayOff();
        const int written = writer->Write();
        vtkObject::SetGlobalWarningDisplay(warnings);
        if (written == 1) return true;
        if (!out.good()) return false; // the file's write failed: writeFileAtomically names the cause
        throw std::runtime_error("cannot write " + path.string() + ": VTK error " +
                                 vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()));
    });
}

FrameSeries::FrameSeries(const std::filesystem::path& outputDir, const std::string& name,
                         std::vector<OutputField> fields, std::vector<ExtraField> extras)
    : dir_(outputDir), fields_(std::move(fields)), extras_(std::move(extras)),
      pvd_(outputDir / (name + ".pvd")) {
    std::filesystem::create_directories(dir_ / "frames");
}

std::filesystem::path FrameSeries::write(const ParticleSet& ps, double t) {
    const std::string file = frameFile(frames_);
    const std::filesystem::path path = dir_ / file;
    writeVtu(path, ps, fields_, extras_, t);
    pvd_.addFrame(t, file);
    ++frames_;
    return path;
}

std::vector<double> FrameSeries::frameTimes() const {
    std::vector<double> times;
    for (const PvdIndex::Entry& e : pvd_.entries()) times.push_back(e.time);
    return times;
}

void FrameSeries::clearEarlierRun() const {
    const auto startsWith = [](const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; };
    std::vector<std::filesystem::path> stale;
    for (const auto& e : std::filesystem::directory_iterator(dir_ / "frames")) {
        const std::string name = e.path().filename().string();
        if (startsWith(name, "frame_") && e.path().extension() == ".vtu") stale.push_back(e.path());
    }
    for (const auto& e : std::filesystem::directory_iterator(dir_)) {
        const std::string name = e.path().filename().string();
        if (startsWith(name, "failure_step") && e.path().extension() == ".vtu") stale.push_back(e.path());
    }
    for (const auto& p : stale) std::filesystem::remove(p);
}

void FrameSeries::resume(const std::vector<double>& times) {
    std::vector<PvdIndex::Entry> entries;
    for (size_t k = 0; k < times.size(); ++k) entries.push_back({times[k], frameFile(static_cast<int>(k))});
    pvd_.restore(std::move(entries));
    frames_ = static_cast<int>(times.size());
}

} // namespace sph::io
