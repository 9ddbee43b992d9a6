# Output: VTU frames through VTK with a .pvd time index, CSV series, text files written atomically.
add_library(sph_io vtu_writer.cpp pvd_index.cpp csv_writer.cpp atomic_file.cpp checkpoint.cpp output_lock.cpp
  number_format.cpp csv_reader.cpp)
target_include_directories(sph_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_io PUBLIC sph_solver PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel VTK::CommonMisc)
