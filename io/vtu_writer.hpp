// VTU frames of the particles, written through VTK as appended raw binary with vertex cells.
#pragma once

#include "io/pvd_index.hpp"
#include "solver/particles.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sph::io {

// The point fields a frame can hold (float32, except Type and ID which are int32).
enum class OutputField { Velocity, Pressure, Density, Type, Id };

// A float32 scalar field a case adds to its frames (e.g. the body-frame coordinate): fill(ps, t, out)
// writes one value per particle.
struct ExtraField {
    std::string name;
    std::function<void(const ParticleSet&, double, float*)> fill;
};

// The fields every frame carries unless the case asks for fewer.
std::vector<OutputField> defaultOutputFields();
std::string fieldName(OutputField f);

// Writes frames/frame_NNNNN.vtu under the output folder and keeps <name>.pvd up to date.
class FrameSeries {
  public:
    FrameSeries(const std::filesystem::path& outputDir, const std::string& name,
                std::vector<OutputField> fields, std::vector<ExtraField> extras = {});
    // Writes one frame of ps at simulated time t [s]; returns the frame's path.
    std::filesystem::path write(const ParticleSet& ps, double t);
    const std::filesystem::path& pvdPath() const { return pvd_.path(); }
    int framesWritten() const { return frames_; }
    // The times of the frames written so far [s], and the series cut back to the given frames (a
    // resumed run rewrites the frames after them).
    std::vector<double> frameTimes() const;
    void resume(const std::vector<double>& times);
    // Removes the frames (frames/frame_*.vtu) and failure states (failure_step*.vtu) that an earlier
    // run left in the output folder, so that a fresh run's folder holds only its own; other files stay.
    void clearEarlierRun() const;

  private:
    std::filesystem::path dir_;
    std::vector<OutputField> fields_;
    std::vector<ExtraField> extras_;
    PvdIndex pvd_;
    int frames_ = 0;
};

// Writes one VTU file (through a temporary and a rename) with the given fields at time t [s].
void writeVtu(const std::filesystem::path& path, const ParticleSet& ps,
              const std::vector<OutputField>& fields, const std::vector<ExtraField>& extras = {},
              double t = 0.0);

} // namespace sph::io
