# The transom stern: the case, its probe, the wake metrics and the free-surface, face-wetting and
# bottom-contact rules.
add_library(sph_transom transom.cpp transom_probe.cpp free_surface.cpp face_wetting.cpp bottom_contact.cpp
  wake_metrics.cpp)
target_link_libraries(sph_transom PUBLIC sph_case_api)
