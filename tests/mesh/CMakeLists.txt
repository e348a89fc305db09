meniscus_add_test(NAME test_mesh SOURCES test_gmsh_reader.cpp test_mesh_checks.cpp LIBS meniscus_mesh LABELS mesh)
