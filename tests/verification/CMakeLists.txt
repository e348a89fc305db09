meniscus_add_test(NAME test_weiner_boley SOURCES test_weiner_boley.cpp
                  LIBS meniscus_verification GSL::gsl LABELS verification)
meniscus_add_test(NAME test_weiner_boley_march SOURCES test_weiner_boley_march.cpp lagrangian_plate.cpp
                  LIBS meniscus_verification LABELS verification)
meniscus_add_test(NAME test_neumann_enthalpy SOURCES test_neumann_enthalpy.cpp
                  LIBS meniscus_verification LABELS verification)
# FE runs of cases/weiner_boley_{2d,3d}.toml to 21 s against the reference (the slowest verification test).
meniscus_add_test(NAME test_weiner_boley_fe SOURCES test_weiner_boley_fe.cpp
                  LIBS meniscus_solver meniscus_input meniscus_verification LABELS verification)
# The shell-front series of a probe against the analytical Weiner–Boley front (3 s of the 2D case).
meniscus_add_test(NAME test_shell_fronts SOURCES test_shell_fronts.cpp
                  LIBS meniscus_solver meniscus_input meniscus_verification LABELS verification)
