foreach(t thermal mechanics coupling stress_measures progress implicit energy_audit)
  meniscus_add_test(NAME test_solver_${t} SOURCES test_${t}.cpp LIBS meniscus_solver meniscus_input GSL::gsl LABELS solver)
  target_include_directories(test_solver_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
