# The transom stern: the case, its probe, the wake metrics and the free-surface, face-wetting,
# bottom-contact and bottom-pressure rules.
add_library(sph_transom transom.cpp transom_layout.cpp transom_probe.cpp free_surface.cpp face_wetting.cpp bottom_contact.cpp
  bottom_pressure.cpp wake_metrics.cpp window_statistics.cpp rewindow.cpp upstream_state.cpp)
target_link_libraries(sph_transom PUBLIC sph_case_api)

# The wake statistics of a finished run over other windows (the developed-wake study).
add_executable(sph_transom_window window_main.cpp)
target_link_libraries(sph_transom_window PRIVATE sph_transom CLI11::CLI11)
set_target_properties(sph_transom_window PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
