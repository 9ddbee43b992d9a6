# The SPH solver: particles, kernel, equation of state, one file per physics term, the step.
add_library(sph_solver
  particles.cpp equation_of_state.cpp scheme.cpp scheme_viscous.cpp scheme_viscous_walls.cpp scheme_inviscid.cpp
  mls_filter.cpp time_step.cpp
  boundary_motion.cpp open_channel.cpp stream_hold.cpp wall_pressure.cpp particle_shifting.cpp tension_control.cpp diagnostics.cpp health.cpp simulation.cpp)
target_include_directories(sph_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_solver PUBLIC sph_neighbors Eigen3::Eigen OpenMP::OpenMP_CXX)
