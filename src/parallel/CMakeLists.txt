add_library(meniscus_parallel STATIC communicator.cpp distribution.cpp nodal_sum.cpp row_blocks.cpp)
target_include_directories(meniscus_parallel PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_parallel PUBLIC MPI::MPI_CXX meniscus_core PRIVATE METIS::METIS meniscus_warnings)
