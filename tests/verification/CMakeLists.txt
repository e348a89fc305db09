meniscus_add_test(NAME test_weiner_boley SOURCES test_weiner_boley.cpp
                  LIBS meniscus_verification GSL::gsl LABELS verification)
meniscus_add_test(NAME test_weiner_boley_march SOURCES test_weiner_boley_march.cpp lagrangian_plate.cpp
                  LIBS meniscus_verification LABELS verification)
meniscus_add_test(NAME test_neumann_enthalpy SOURCES test_neumann_enthalpy.cpp
                  LIBS meniscus_verification LABELS verification)
# FE runs of cases/weiner_boley_{2d,3d}.toml to 21 s against the reference (the slowest verification test).
meniscus_add_test(NAME test_weiner_boley_fe SOURCES test_weiner_boley_fe.cpp
                  LIBS meniscus_solver meniscus_input meniscus_verification LABELS verification)
# Its implicit half (the same criteria by cases/weiner_boley_{2d,3d}_implicit.toml) as a test of its own, so that
# the two halves run side by side and each has its own time limit.
set_property(TEST test_weiner_boley_fe APPEND PROPERTY ENVIRONMENT "GTEST_FILTER=WeinerBoleyFe.*")
add_test(NAME test_weiner_boley_fe_implicit COMMAND test_weiner_boley_fe --gtest_filter=WeinerBoleyFeImplicit.*
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_weiner_boley_fe_implicit PROPERTIES TIMEOUT 300 LABELS verification ENVIRONMENT
                     "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
# The shell-front series of a probe against the analytical Weiner–Boley front (3 s of the 2D case).
meniscus_add_test(NAME test_shell_fronts SOURCES test_shell_fronts.cpp
                  LIBS meniscus_solver meniscus_input meniscus_verification LABELS verification)
