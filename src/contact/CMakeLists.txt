# Mold contact: rigid mold polylines, penalty contact with Coulomb friction, gap heat transfer.
# It reads and writes the solver's Model arrays (a header-only struct) and calls no solver function, so
# meniscus_solver can link it without a cycle.
add_library(meniscus_contact STATIC
  gap_conductance.cpp
  mold_surface.cpp
  mold_contact.cpp
  mold_placement.cpp)
target_include_directories(meniscus_contact PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_contact PUBLIC meniscus_core
                      PRIVATE fmt::fmt meniscus_warnings)
