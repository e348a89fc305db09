# CLI behaviour with the real `meniscus` binary: bad input writes nothing, restart is bit-for-bit,
# SIGINT leaves a readable state, numerical failure keeps the last good state. Shell scripts; HDF5 is read by
# the small h5_steps helper (C++, meniscus_io), so the tests need neither Python nor the HDF5 tools.
add_executable(h5_steps h5_steps.cpp)
target_link_libraries(h5_steps PRIVATE meniscus_io meniscus_warnings)

find_program(MENISCUS_BASH bash REQUIRED)
foreach(t bad_input check_writes_nothing restart sigint numerical_failure resolved_deck check_equals_run
          audit_exit)
  add_test(NAME cli_${t}
           COMMAND ${MENISCUS_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh $<TARGET_FILE:meniscus_cli>
                   $<TARGET_FILE:h5_steps> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${t}.work)
  set_tests_properties(cli_${t} PROPERTIES TIMEOUT 120 LABELS cli)
endforeach()
# Every field through the viewers' own readers: meshio always (python3-meshio), ParaView where pvpython exists
# (Debian python3-paraview; not in cmake/install-deps.sh, it brings some 540 MB of libraries).
add_test(NAME cli_viewers_meshio
         COMMAND ${MENISCUS_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/test_viewers.sh $<TARGET_FILE:meniscus_cli>
                 $<TARGET_FILE:h5_steps> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewers_meshio.work meshio)
set_tests_properties(cli_viewers_meshio PROPERTIES TIMEOUT 120 LABELS cli)
find_program(MENISCUS_PVPYTHON pvpython)
if(MENISCUS_PVPYTHON)
  add_test(NAME cli_viewers_paraview
           COMMAND ${MENISCUS_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/test_viewers.sh $<TARGET_FILE:meniscus_cli>
                   $<TARGET_FILE:h5_steps> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewers_paraview.work
                   paraview ${MENISCUS_PVPYTHON})
  set_tests_properties(cli_viewers_paraview PROPERTIES TIMEOUT 300 LABELS cli)
endif()
