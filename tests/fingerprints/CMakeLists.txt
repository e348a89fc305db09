# Fingerprints of the shipped cases (fingerprint.hpp) and the command that rewrites their gold files.
add_library(meniscus_fingerprint STATIC fingerprint.cpp)
target_link_libraries(meniscus_fingerprint PUBLIC meniscus_solver PRIVATE fmt::fmt meniscus_warnings)
target_compile_definitions(meniscus_fingerprint PRIVATE MENISCUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
meniscus_add_test(NAME test_fingerprints SOURCES test_fingerprints.cpp LIBS meniscus_fingerprint LABELS solver
                  TIMEOUT 600)
add_executable(update_fingerprints update_fingerprints.cpp)
target_link_libraries(update_fingerprints PRIVATE meniscus_fingerprint meniscus_warnings)
target_compile_definitions(update_fingerprints PRIVATE MENISCUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
