add_library(meniscus_mesh STATIC facets.cpp gmsh_reader.cpp mesh_checks.cpp mesh_groups.cpp structured_mesh.cpp)
target_include_directories(meniscus_mesh PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_mesh PUBLIC meniscus_core PRIVATE Gmsh::Gmsh fmt::fmt meniscus_warnings)
