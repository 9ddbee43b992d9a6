// Unit tests of the output: a VTU frame and the .pvd index read back through VTK.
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
