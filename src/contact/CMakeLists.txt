# Mold contact: rigid mold polylines, penalty contact with Coulomb friction, gap heat transfer.
add_library(meniscus_contact STATIC
  gap_conductance.cpp
  implicit_contact.cpp
  mold_surface.cpp
  mold_contact.cpp)
target_include_directories(meniscus_contact PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_contact PUBLIC meniscus_model meniscus_mesh meniscus_core
                      PRIVATE fmt::fmt meniscus_warnings)
