meniscus_add_test(NAME test_core SOURCES test_table.cpp test_exact_sum.cpp LIBS meniscus_core LABELS unit)
