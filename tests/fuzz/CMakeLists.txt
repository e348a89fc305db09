# Fuzz harnesses (docs/robustness.md): the deck reader and validator, the --set override parser, the gmsh .msh
# reader with the mesh checks, the checkpoint reader.
#
# With MENISCUS_FUZZ (the `fuzz` preset: clang, -fsanitize=fuzzer,address,undefined) each harness is a libFuzzer
# binary fuzz_<name>, and ctest runs a bounded smoke of each: the kept corpus replayed, then 3 s of fuzzing (new
# inputs go to the build tree, never into the source corpus). In every other build the same harness is linked with
# replay_main.cpp as fuzz_<name>_replay, and ctest replays the kept corpus, regression inputs included.
find_program(MENISCUS_BASH bash REQUIRED)
# Each harness links the layers it exercises and no more (the deck and override harnesses meet no solver code).
set(libs_deck meniscus_input meniscus_mesh)
set(libs_overrides meniscus_input)
set(libs_msh meniscus_mesh)
set(libs_checkpoint meniscus_solver)
foreach(h IN ITEMS deck overrides msh checkpoint)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
  if(MENISCUS_FUZZ)
    set(target fuzz_${h})
    add_executable(${target} fuzz_${h}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/${h})
    add_test(NAME fuzz_smoke_${h}
             COMMAND ${MENISCUS_BASH} -c "mkdir -p '${work}/new' && exec \"$0\" -max_total_time=3 -timeout=20 \
-rss_limit_mb=4096 -print_final_stats=1 -detect_leaks=0 -artifact_prefix='${work}/' '${work}/new' '${corpus}'" $<TARGET_FILE:${target}>)
    # Open MPI's own SIGABRT handler would keep libFuzzer from saving the input of a crash.
    set_tests_properties(fuzz_smoke_${h} PROPERTIES TIMEOUT 300 LABELS fuzz
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_opal_signal=")
  else()
    set(target fuzz_${h}_replay)
    add_executable(${target} fuzz_${h}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay_${h} COMMAND ${target} ${corpus})
    set_tests_properties(fuzz_replay_${h} PROPERTIES TIMEOUT 300 LABELS fuzz
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endif()
  target_link_libraries(${target} PRIVATE ${libs_${h}} MPI::MPI_CXX meniscus_warnings)
  target_compile_definitions(${target} PRIVATE MENISCUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
