meniscus_add_test(NAME test_step_control SOURCES test_step_control.cpp LIBS meniscus_time LABELS unit)
meniscus_add_test(NAME test_implicit_step_control SOURCES test_implicit_step_control.cpp LIBS meniscus_time
                  LABELS unit)
