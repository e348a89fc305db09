# Faults during a run (docs/robustness.md): kill -9 at chosen write calls and at random moments, a full disk, an
# output folder that cannot be written, a checkpoint of another deck or mesh, a rank that dies under mpirun.
# Shell scripts around the real binary, like tests/cli; benchmarks/robustness holds the long versions.
add_library(kill_at_write MODULE kill_at_write.c)
target_link_libraries(kill_at_write PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(kill_at_write PRIVATE -Wall -Wextra -Werror)
set_target_properties(kill_at_write PROPERTIES PREFIX "" OUTPUT_NAME kill_at_write)

foreach(t kill disk_full output_dir checkpoint_mismatch rank_death)
  add_test(NAME fault_${t}
           COMMAND ${MENISCUS_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh $<TARGET_FILE:meniscus_cli>
                   $<TARGET_FILE:h5_steps> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${t}.work
                   $<TARGET_FILE:compare_results> $<TARGET_FILE:kill_at_write>)
  set_tests_properties(fault_${t} PROPERTIES TIMEOUT 300 LABELS fault)
endforeach()
set_tests_properties(fault_disk_full PROPERTIES SKIP_RETURN_CODE 77)  # no tmpfs mount without root
# These start two ranks and must not share the two cores with another MPI test.
set_tests_properties(fault_rank_death fault_disk_full fault_kill PROPERTIES RUN_SERIAL TRUE)
