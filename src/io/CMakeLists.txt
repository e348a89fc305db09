add_library(meniscus_io STATIC h5_read.cpp line_probe.cpp results_writer.cpp xdmf.cpp output_directory.cpp results_continue.cpp)
target_include_directories(meniscus_io PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_io PUBLIC meniscus_mesh meniscus_parallel
                      PRIVATE hdf5::hdf5 MPI::MPI_C fmt::fmt meniscus_warnings)
