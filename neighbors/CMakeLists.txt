# Neighbour search: a uniform cell grid and its brute-force oracle; knows nothing of SPH.
add_library(sph_neighbors cell_grid.cpp brute_force.cpp neighbor_count.cpp half_list.cpp)
target_include_directories(sph_neighbors PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_neighbors PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
