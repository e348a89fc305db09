add_library(meniscus_test_main STATIC support/mpi_gtest_main.cpp)
target_link_libraries(meniscus_test_main PUBLIC meniscus_parallel GTest::gtest GTest::gmock)

# meniscus_add_test(NAME name SOURCES a.cpp b.cpp LIBS meniscus_x [LABELS l] [TIMEOUT s])
function(meniscus_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} meniscus_test_main meniscus_warnings)
  target_compile_definitions(${T_NAME} PRIVATE MENISCUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               MENISCUS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}"
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endfunction()

foreach(area IN ITEMS core layers material mesh io input element thermal mechanics time solver contact verification implicit fingerprints cli mpi)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()
