# Wheel/rail contact. rw_contact_search: the one Embree source file (candidate
# search). rw_contact: the numeric contact forces (penalty, Coulomb friction,
# search scheduling, outputs) and the Hertz reference solution; no Embree headers.
add_library(rw_contact_search contact_search.cpp)
target_include_directories(rw_contact_search PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_contact_search PRIVATE railweld_flags embree OpenMP::OpenMP_CXX)

add_library(rw_contact
  contact_interface.cpp
  contact_state_io.cpp
  contact_surface.cpp
  hertz.cpp
  surface_topology.cpp
)
target_include_directories(rw_contact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_contact PUBLIC rw_kernels rw_contact_search PRIVATE railweld_flags OpenMP::OpenMP_CXX)
