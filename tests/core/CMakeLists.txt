meniscus_add_test(NAME test_core SOURCES test_table.cpp LIBS meniscus_core LABELS unit)
