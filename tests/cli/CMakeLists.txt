# CLI behaviour with the real `meniscus` binary (issue 2): bad input writes nothing, restart is bit-for-bit,
# SIGINT leaves a readable state, numerical failure keeps the last good state. Shell scripts; HDF5 is read by
# the small h5_steps helper (C++, meniscus_io), so the tests need neither Python nor the HDF5 tools.
add_executable(h5_steps h5_steps.cpp)
target_link_libraries(h5_steps PRIVATE meniscus_io meniscus_warnings)

find_program(MENISCUS_BASH bash REQUIRED)
foreach(t bad_input check_writes_nothing restart sigint numerical_failure resolved_deck check_equals_run)
  add_test(NAME cli_${t}
           COMMAND ${MENISCUS_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh $<TARGET_FILE:meniscus_cli>
                   $<TARGET_FILE:h5_steps> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${t}.work)
  set_tests_properties(cli_${t} PROPERTIES TIMEOUT 120 LABELS cli)
endforeach()
