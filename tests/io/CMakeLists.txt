meniscus_add_test(NAME test_io SOURCES test_results_writer.cpp test_line_probe.cpp test_durable_file.cpp LIBS meniscus_io LABELS io)

# The same binary on 2 ranks: collective HDF5 with the default "rank 0 writes" layout and with per-rank slabs.
add_test(NAME test_io_np2 COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS}
         $<TARGET_FILE:test_io> ${MPIEXEC_POSTFLAGS} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_io_np2 PROPERTIES TIMEOUT 120 LABELS "io;mpi" PROCESSORS 2
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
