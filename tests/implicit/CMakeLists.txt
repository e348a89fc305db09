# The implicit building blocks: mechanics residual/tangent against the explicit force and finite differences,
# sparse assembly and the direct solvers, global Newton on plastic patches, the backward-Euler enthalpy Newton.
foreach(t IN ITEMS mechanics_implicit sparse_matrix newton thermal_implicit equilibrium)
  meniscus_add_test(NAME test_${t} SOURCES test_${t}.cpp LIBS meniscus_implicit meniscus_solver meniscus_input LABELS implicit)
  target_include_directories(test_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
target_link_libraries(test_thermal_implicit PRIVATE GSL::gsl)
