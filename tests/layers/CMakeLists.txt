# The include graph follows the layer table of check_layers.py (no area includes one above it).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers_include_graph COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layers_include_graph PROPERTIES LABELS "unit" TIMEOUT 60)
