# The state both integrators work on: Model, its blocks and cell subsets (below the kernels).
add_library(meniscus_model STATIC model.cpp cell_subset.cpp)
target_include_directories(meniscus_model PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_model PUBLIC meniscus_element meniscus_material meniscus_mesh meniscus_core
                      PRIVATE meniscus_warnings)
