# Mold contact: rigid mold polylines and depth-dependent mold sections, penalty contact with Coulomb friction,
# gap heat transfer. meniscus_input uses the pure section functions of mold_profile.cpp to check that a mold
# starts outside the strand.
add_library(meniscus_contact STATIC
  gap_conductance.cpp
  implicit_contact.cpp
  mold_profile.cpp
  mold_surface.cpp
  mold_contact.cpp)
target_include_directories(meniscus_contact PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_contact PUBLIC meniscus_model meniscus_mesh meniscus_core
                      PRIVATE fmt::fmt meniscus_warnings)
