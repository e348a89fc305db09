meniscus_add_test(NAME test_mesh SOURCES test_gmsh_reader.cpp test_mesh_checks.cpp test_mesh_fingerprint.cpp test_msh_check.cpp LIBS meniscus_mesh
  LABELS mesh)
