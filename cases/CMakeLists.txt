# Cases, their registry, the run loop, and the sph_omp executable.
add_library(sph_cases case.cpp geometry.cpp registry.cpp hydrostatic_tank.cpp dam_break.cpp
  transom.cpp transom_probe.cpp free_surface.cpp face_wetting.cpp bottom_contact.cpp wake_metrics.cpp run_case.cpp
  run_checkpoint.cpp progress.cpp)
target_include_directories(sph_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_cases PUBLIC sph_solver sph_io)

add_executable(sph_omp main.cpp)
target_link_libraries(sph_omp PRIVATE sph_cases CLI11::CLI11)
set_target_properties(sph_omp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
