// Smoke tests: every registered case runs a few steps and writes a series that VTK reads back.
#include "cases/registry.hpp"
#include "cases/run/run_case.hpp"

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUtilities.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

using namespace sph;
namespace fs = std::filesystem;

class CaseSmoke : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseSmoke, RunsAFewStepsAndWritesAReadableSeries) {
    const cases::CaseInfo* info = cases::findCase(GetParam());
    ASSERT_NE(info, nullptr);
    cases::RunOverrides o;
    o.resolution = info->coarseResolution;
    cases::CaseSetup probe = info->make(o);
    // About 30 steps: dt ~ CFL h / c0.
    const double dt = probe.settings.cfl * probe.settings.h() / probe.settings.eos.c0;
    o.endTime = 30 * dt;
    o.outputInterval = 10 * dt;
    cases::CaseSetup setup = info->make(o);
    const int particles = setup.particles.size();
    const fs::path dir = fs::temp_directory_path() / ("sph_omp_smoke_" + GetParam());
    fs::remove_all(dir);
    std::ostringstream log;
    const cases::RunSummary summary = cases::runCase(setup, dir, log);
    EXPECT_GE(summary.steps, 20);
    EXPECT_TRUE(fs::exists(dir / "config.toml"));
    EXPECT_TRUE(fs::exists(dir / "diagnostics.csv"));

    vtkXMLDataElement* root =
        vtkXMLUtilities::ReadElementFromFile((dir / (GetParam() + ".pvd")).string().c_str());
    ASSERT_NE(root, nullptr);
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    ASSERT_NE(collection, nullptr);
    const int frames = collection->GetNumberOfNestedElements();
    EXPECT_EQ(frames, summary.frames);
    EXPECT_GE(frames, 3);
    double previous = -1.0;
    for (int k = 0; k < frames; ++k) {
        vtkXMLDataElement* ds = collection->GetNestedElement(k);
        const double t = std::stod(ds->GetAttribute("timestep"));
        EXPECT_GT(t, previous);
        previous = t;
        vtkNew<vtkXMLUnstructuredGridReader> reader;
        reader->SetFileName((dir / ds->GetAttribute("file")).string().c_str());
        reader->Update();
        vtkUnstructuredGrid* grid = reader->GetOutput();
        ASSERT_EQ(grid->GetNumberOfPoints(), particles) << "frame " << k;
        std::vector<std::string> names;
        for (io::OutputField f : setup.outputFields) names.push_back(io::fieldName(f));
        for (const io::ExtraField& e : setup.extraFields) names.push_back(e.name);
        EXPECT_EQ(grid->GetPointData()->GetNumberOfArrays(), static_cast<int>(names.size()));
        for (const std::string& name : names) {
            vtkDataArray* array = grid->GetPointData()->GetArray(name.c_str());
            ASSERT_NE(array, nullptr) << name;
            EXPECT_EQ(array->GetNumberOfTuples(), particles) << name;
        }
        EXPECT_EQ(grid->GetPointData()->GetArray("Velocity")->GetNumberOfComponents(), 3);
    }
    EXPECT_NEAR(previous, summary.simulatedTime, 1e-12);
    root->Delete();

    // Where the time went: one rates pass a step with Verlet (the default), two with the
    // predictor-corrector, and shares of the process's time that neither overlap
    // nor leave a gap (each phase timed once; "the rest" the remainder), so they add up to 100% within
    // the printing: each of the line's twelve shares is printed to 0.05% or, below 0.05%, left out.
    const int passes = setup.settings.integrator == Integrator::Verlet ? 1 : 2;
    EXPECT_EQ(summary.profile.rateEvaluations, passes * summary.steps);
    EXPECT_GT(summary.profile.rates, 0.0);
    EXPECT_LE(summary.profile.total() + summary.monitorSeconds + summary.processOutputSeconds,
              summary.processSeconds);
    const std::string text = log.str();
    const auto at = text.find("time (this process's ");
    ASSERT_NE(at, std::string::npos) << text;
    std::istringstream line(
        text.substr(text.find(':', at) + 1, text.find('\n', at) - text.find(':', at) - 1));
    double sum = 0.0;
    int shares = 0;
    for (std::string item; std::getline(line, item, ',');) {
        const auto percent = item.rfind('%');
        ASSERT_NE(percent, std::string::npos) << item;
        sum += std::stod(item.substr(item.rfind(' ', percent) + 1));
        ++shares;
    }
    EXPECT_GE(shares, 3);
    EXPECT_NEAR(sum, 100.0, 0.05 * 12 + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(AllCases, CaseSmoke, ::testing::ValuesIn([] {
                             std::vector<std::string> names;
                             for (const auto& c : cases::registeredCases()) names.push_back(c.name);
                             return names;
                         }()));

// A run far above the CFL limit is stopped by the health monitor with one line naming the cause; the
// series written before stays readable, ends with the last good state (the failing step's start), and
// the failing state is kept. With either integrator (Verlet keeps the step's start too).
class UnstableRun : public ::testing::TestWithParam<Integrator> {};

TEST_P(UnstableRun, IsStoppedWithTheCauseAndLeavesAReadableSeries) {
    cases::RunOverrides o;
    o.resolution = 10;
    o.cfl = 3.0;
    o.integrator = GetParam();
    o.endTime = 0.5;
    cases::CaseSetup setup = cases::findCase("dam_break")->make(o);
    const int particles = setup.particles.size();
    // One folder per integrator: ctest -j2 runs the two instances at once.
    const fs::path dir = fs::temp_directory_path() / ("sph_omp_smoke_unstable_" + toString(GetParam()));
    fs::remove_all(dir);
    std::ostringstream log;
    std::string message;
    try {
        cases::runCase(setup, dir, log);
    } catch (const std::runtime_error& e) {
        message = e.what();
    }
    EXPECT_NE(message.find("stopped by the health monitor"), std::string::npos) << message;
    EXPECT_NE(message.find("CFL too large"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;

    vtkXMLDataElement* root = vtkXMLUtilities::ReadElementFromFile((dir / "dam_break.pvd").string().c_str());
    ASSERT_NE(root, nullptr);
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    ASSERT_NE(collection, nullptr);
    const int frames = collection->GetNumberOfNestedElements();
    EXPECT_GE(frames, 2); // the initial frame and the last good state
    std::vector<double> widths;
    for (int k = 0; k < frames; ++k) {
        vtkNew<vtkXMLUnstructuredGridReader> reader;
        reader->SetFileName((dir / collection->GetNestedElement(k)->GetAttribute("file")).string().c_str());
        reader->Update();
        EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), particles) << "frame " << k;
        double bounds[6];
        reader->GetOutput()->GetBounds(bounds);
        widths.push_back(bounds[1] - bounds[0]);
    }
    ASSERT_GE(widths.size(), 2u);
    // The tank's walls do not move: a state read from anything but the step's start (zeros, or the
    // blown-up particles) spans another width.
    EXPECT_EQ(widths.back(), widths.front()) << "the last good state spans the walls as the first frame";
    root->Delete();
    int failureFrames = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().filename().string().rfind("failure_step", 0) != 0) continue;
        ++failureFrames;
        vtkNew<vtkXMLUnstructuredGridReader> reader;
        reader->SetFileName(entry.path().string().c_str());
        reader->Update();
        EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), particles);
    }
    EXPECT_EQ(failureFrames, 1);
}

INSTANTIATE_TEST_SUITE_P(EveryIntegrator, UnstableRun,
                         ::testing::Values(Integrator::PredictorCorrector, Integrator::Verlet),
                         [](const auto& info) {
                             return info.param == Integrator::Verlet ? "Verlet" : "PredictorCorrector";
                         });
