add_library(meniscus_core STATIC table.cpp corner_sum.cpp exact_sum.cpp)
target_include_directories(meniscus_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_core PUBLIC Eigen3::Eigen fmt::fmt PRIVATE meniscus_warnings)
