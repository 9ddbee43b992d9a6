# The program: the run loop, checkpoints, progress, and the sph_omp executable (its CLI).
add_library(sph_run run_case.cpp run_checkpoint.cpp progress.cpp closest_name.cpp)
target_link_libraries(sph_run PUBLIC sph_cases)

add_executable(sph_omp main.cpp)
target_link_libraries(sph_omp PRIVATE sph_run CLI11::CLI11)
set_target_properties(sph_omp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
