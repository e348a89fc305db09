add_library(meniscus_verification STATIC weiner_boley.cpp csv.cpp)
target_include_directories(meniscus_verification PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_verification PUBLIC fmt::fmt PRIVATE GSL::gsl meniscus_warnings)
