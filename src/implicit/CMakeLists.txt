# The implicit building blocks over the solver's Model: sparse assembly, direct solvers, global Newton, the
# quasi-static mechanics residual/tangent and the backward-Euler enthalpy Newton.
add_library(meniscus_implicit STATIC
  sparse_matrix.cpp
  linear_solver.cpp
  mechanics_implicit.cpp
  thermal_implicit.cpp
  equilibrium.cpp)
target_include_directories(meniscus_implicit PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_implicit PUBLIC meniscus_contact meniscus_mechanics meniscus_thermal meniscus_model meniscus_element meniscus_material meniscus_core
                      Eigen3::Eigen PRIVATE SuiteSparse::SuiteSparse meniscus_warnings)
