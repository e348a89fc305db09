meniscus_add_test(NAME test_weiner_boley SOURCES test_weiner_boley.cpp
                  LIBS meniscus_verification GSL::gsl LABELS verification)
meniscus_add_test(NAME test_weiner_boley_march SOURCES test_weiner_boley_march.cpp lagrangian_plate.cpp
                  LIBS meniscus_verification LABELS verification)
meniscus_add_test(NAME test_neumann_enthalpy SOURCES test_neumann_enthalpy.cpp
                  LIBS meniscus_verification LABELS verification)
