meniscus_add_test(NAME test_element SOURCES test_element.cpp LIBS meniscus_solver meniscus_input LABELS unit element)
target_include_directories(test_element PRIVATE ${PROJECT_SOURCE_DIR}/tests)
