# The CTest suite: unit (fast), smoke (every case runs and writes readable output), validation (slow).
include(GoogleTest)

# With ctest -j2 two tests share the two cores: unit and smoke tests wait passively (no OpenMP
# spinning against each other), validation runs take one thread each.
function(sph_test name label env)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sph_run GTest::gtest GTest::gtest_main VTK::IOXML VTK::CommonCore
                        VTK::CommonDataModel)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT ${env} DISCOVERY_TIMEOUT 60)
endfunction()

sph_test(unit_tests unit OMP_WAIT_POLICY=PASSIVE
  test_kernel.cpp test_cell_grid.cpp test_particles.cpp test_rates.cpp test_mls_filter.cpp
  test_integrator.cpp test_boundary_motion.cpp test_threads.cpp test_io.cpp
  test_wake_metrics.cpp test_transom_setup.cpp test_transom_body.cpp test_flow_rules.cpp test_wall_pressure.cpp test_health.cpp test_progress.cpp
  test_particle_shifting.cpp test_wall_slip.cpp test_wall_slip_tank.cpp test_density_diffusion.cpp test_tension_control.cpp test_output_safety.cpp test_half_list.cpp test_rates_symmetric.cpp test_open_channel.cpp test_stream_hold.cpp)
sph_test(smoke_tests smoke OMP_WAIT_POLICY=PASSIVE test_smoke.cpp test_checkpoint.cpp test_rewindow.cpp)
sph_test(validation_tests validation OMP_NUM_THREADS=1 test_validation.cpp test_transom_suite.cpp)
sph_test(stability_tests stability OMP_NUM_THREADS=1 test_stability.cpp)

# The transom validation at the default T/dx = 3 runs Fn_T = 2 and 2.5 side by side for about 20
# minutes on 2 cores (the suite's own runs them at T/dx = 2, test_transom_suite.cpp): longer
# than the suite's budget, so it is built only on request (-DSPH_LONG_VALIDATION=ON) and labelled
# validation_long; scripts/run_long_validation.sh builds and runs it.
option(SPH_LONG_VALIDATION "Build the long transom validation test" OFF)
if(SPH_LONG_VALIDATION)
  sph_test(transom_validation_tests validation_long OMP_NUM_THREADS=1 test_transom_validation.cpp)
endif()

add_test(NAME cli_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors.sh $<TARGET_FILE:sph_omp>)
set_tests_properties(cli_errors PROPERTIES LABELS smoke)

add_test(NAME paraview_render COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_check.sh $<TARGET_FILE:sph_omp>)
set_tests_properties(paraview_render PROPERTIES LABELS smoke SKIP_RETURN_CODE 77 TIMEOUT 600)

# Error against run time, quick mode: every error falls as the resolution rises (VALIDATION.md section 6).
add_test(NAME error_vs_runtime_quick
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/error_vs_runtime.sh --quick --exe $<TARGET_FILE:sph_omp>
                 ${CMAKE_CURRENT_BINARY_DIR}/error_vs_runtime_quick)
set_tests_properties(error_vs_runtime_quick PROPERTIES LABELS convergence ENVIRONMENT OMP_NUM_THREADS=1)

# The benchmark's quick mode runs and writes a complete CSV (no timing is asserted).
add_test(NAME benchmark_quick COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_check.sh $<TARGET_FILE:sph_benchmark>
                                      ${CMAKE_CURRENT_BINARY_DIR}/benchmark_quick)
set_tests_properties(benchmark_quick PROPERTIES LABELS smoke)

# The convergence table's grid convergence index against series whose order and limit are known.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME convergence_gci COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/convergence_check.py)
set_tests_properties(convergence_gci PROPERTIES LABELS unit)

# The face's water against the first crest a lag later, on a run whose relation is built in.
add_test(NAME face_crest_lag COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/face_crest_lag_check.py)
set_tests_properties(face_crest_lag PROPERTIES LABELS unit)
