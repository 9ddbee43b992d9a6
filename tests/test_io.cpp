// Unit tests of the output: a VTU frame and the .pvd index read back through VTK.
#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "io/vtu_writer.hpp"

#include <gtest/gtest.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUtilities.h>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace sph;
namespace fs = std::filesystem;

TEST(Output, FrameRoundTripsThroughVtkReader) {
    const fs::path dir = fs::temp_directory_path() / "sph_omp_test_io";
    fs::remove_all(dir);
    ParticleSet ps;
    for (int i = 0; i < 10; ++i)
        ps.add(Vec(0.1 * i, 0.2), Vec(i, -i), 1000.0 + i, 1.0,
               i < 7 ? ParticleType::Fluid : ParticleType::Body);
    for (int i = 0; i < 10; ++i) ps.p[i] = 5.0 * i;
    io::FrameSeries series(dir, "test", io::defaultOutputFields());
    series.write(ps, 0.0);
    series.write(ps, 0.125);

    vtkXMLDataElement* root = vtkXMLUtilities::ReadElementFromFile(series.pvdPath().string().c_str());
    ASSERT_NE(root, nullptr);
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    ASSERT_NE(collection, nullptr);
    ASSERT_EQ(collection->GetNumberOfNestedElements(), 2);
    EXPECT_DOUBLE_EQ(std::stod(collection->GetNestedElement(1)->GetAttribute("timestep")), 0.125);
    const fs::path frame = dir / collection->GetNestedElement(1)->GetAttribute("file");
    root->Delete();

    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(frame.string().c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    ASSERT_EQ(grid->GetNumberOfPoints(), 10);
    EXPECT_EQ(grid->GetNumberOfCells(), 10);
    auto* velocity = vtkFloatArray::SafeDownCast(grid->GetPointData()->GetArray("Velocity"));
    ASSERT_NE(velocity, nullptr);
    EXPECT_EQ(velocity->GetNumberOfComponents(), 3);
    EXPECT_FLOAT_EQ(velocity->GetComponent(3, 0), 3.0f);
    EXPECT_FLOAT_EQ(velocity->GetComponent(3, 2), 0.0f);
    auto* pressure = vtkFloatArray::SafeDownCast(grid->GetPointData()->GetArray("Pressure"));
    ASSERT_NE(pressure, nullptr);
    EXPECT_FLOAT_EQ(pressure->GetValue(4), 20.0f);
    auto* type = vtkIntArray::SafeDownCast(grid->GetPointData()->GetArray("Type"));
    ASSERT_NE(type, nullptr);
    EXPECT_EQ(type->GetValue(8), static_cast<int>(ParticleType::Body));
    ASSERT_NE(grid->GetPointData()->GetArray("Density"), nullptr);
    ASSERT_NE(grid->GetPointData()->GetArray("ID"), nullptr);
    EXPECT_FALSE(fs::exists(frame.string() + ".tmp"));
    fs::remove_all(dir);
}

TEST(Output, CsvRejectsARowOfTheWrongWidth) {
    const fs::path path = fs::temp_directory_path() / "sph_omp_test.csv";
    io::CsvWriter csv(path, {"a", "b"});
    csv.writeRow({1.0, 2.0});
    EXPECT_THROW(csv.writeRow({1.0}), std::logic_error);
    std::ifstream in(path);
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    EXPECT_EQ(header, "a,b");
    EXPECT_EQ(row, "1,2");
}

TEST(Checkpoint, ValuesRoundTripInOrder) {
    const fs::path file = fs::temp_directory_path() / "sph_omp_checkpoint_values.bin";
    io::CheckpointWriter out;
    out.put(std::string("section"));
    out.put(3.25);
    out.put<long>(-7);
    out.put(std::vector<int>{1, 2, 3});
    out.put(std::vector<Vec>{Vec(0.5, -1.5), Vec(2.0, 1e-300)});
    out.put(std::vector<double>{});
    out.save(file);
    io::CheckpointReader in(file);
    in.expect("section");
    EXPECT_EQ(in.get<double>(), 3.25);
    EXPECT_EQ(in.get<long>(), -7);
    std::vector<int> ints;
    in.get(ints);
    EXPECT_EQ(ints, (std::vector<int>{1, 2, 3}));
    std::vector<Vec> vecs;
    in.get(vecs);
    ASSERT_EQ(vecs.size(), 2u);
    EXPECT_EQ(vecs[0], Vec(0.5, -1.5));
    EXPECT_EQ(vecs[1], Vec(2.0, 1e-300));
    std::vector<double> empty{1.0};
    in.get(empty);
    EXPECT_TRUE(empty.empty());
    EXPECT_THROW(in.get<double>(), std::runtime_error); // past the end
}

TEST(Checkpoint, WrongSectionOrForeignFileIsReported) {
    const fs::path file = fs::temp_directory_path() / "sph_omp_checkpoint_foreign.bin";
    io::CheckpointWriter out;
    out.put(std::string("clock"));
    out.save(file);
    io::CheckpointReader in(file);
    try {
        in.expect("position");
        FAIL() << "no error for the wrong section";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("expected 'position', found 'clock'"), std::string::npos)
            << e.what();
    }
    std::ofstream(file) << "time,x\n0,1\n";
    EXPECT_THROW(io::CheckpointReader{file}, std::runtime_error);
}

TEST(Output, CsvResumesWhereTheCheckpointLeftIt) {
    const fs::path file = fs::temp_directory_path() / "sph_omp_csv_resume.csv";
    std::uintmax_t atCheckpoint = 0;
    {
        io::CsvWriter csv(file, {"t", "x"});
        csv.writeRow({0.0, 1.0});
        atCheckpoint = csv.bytes();
        csv.writeRow({1.0, 2.0}); // written after the checkpoint, before the interruption
    }
    {
        io::CsvWriter csv(file, {"t", "x"}, atCheckpoint);
        EXPECT_EQ(csv.bytes(), atCheckpoint);
        csv.writeRow({1.0, 3.0});
    }
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "t,x\n0,1\n1,3\n");
    EXPECT_THROW(io::CsvWriter(file, {"t", "x"}, 1000), std::runtime_error); // shorter than recorded
}

// A fresh run in a used folder removes the earlier run's frames and failure states, not other files.
TEST(Output, FreshSeriesClearsTheEarlierRunsFramesOnly) {
    const fs::path dir = fs::temp_directory_path() / "sph_clear_earlier_run";
    fs::remove_all(dir);
    fs::create_directories(dir / "frames");
    for (const char* name : {"frames/frame_00007.vtu", "failure_step3.vtu", "notes.txt", "frames/mine.vtu"})
        std::ofstream(dir / name) << "x";
    const sph::io::FrameSeries series(dir, "run", {sph::io::OutputField::Velocity});
    series.clearEarlierRun();
    EXPECT_FALSE(fs::exists(dir / "frames/frame_00007.vtu"));
    EXPECT_FALSE(fs::exists(dir / "failure_step3.vtu"));
    EXPECT_TRUE(fs::exists(dir / "notes.txt"));
    EXPECT_TRUE(fs::exists(dir / "frames/mine.vtu"));
}
