# Heat conduction kernels (enthalpy method) on the Model.
add_library(meniscus_thermal STATIC heat_conduction.cpp)
target_include_directories(meniscus_thermal PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_thermal PUBLIC meniscus_model PRIVATE meniscus_warnings)
