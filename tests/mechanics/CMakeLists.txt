meniscus_add_test(NAME test_nodal_kernels SOURCES test_nodal_kernels.cpp LIBS meniscus_solver LABELS unit)
target_include_directories(test_nodal_kernels PRIVATE ${PROJECT_SOURCE_DIR}/tests)
