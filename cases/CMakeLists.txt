# Cases: the shared case API, the registry and the simple scenes here; the transom in transom/, the
# program (CLI, run loop, checkpoints, progress) in run/.
add_library(sph_case_api case.cpp geometry.cpp)
target_include_directories(sph_case_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_case_api PUBLIC sph_solver sph_io)

add_subdirectory(transom)

add_library(sph_cases registry.cpp hydrostatic_tank.cpp dam_break.cpp)
target_link_libraries(sph_cases PUBLIC sph_case_api sph_transom)

add_subdirectory(run)
