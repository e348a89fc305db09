add_library(meniscus_material STATIC
  elastic_plastic.cpp
  kozlowski.cpp
  phase_fractions.cpp
  point_driver.cpp
  steel.cpp
  steel_properties.cpp
  tangent.cpp
  zhu_delta_ferrite.cpp
  steel_solidification.cpp
  steel_grades.cpp)
target_include_directories(meniscus_material PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_material PUBLIC meniscus_core fmt::fmt PRIVATE meniscus_warnings)
