# Time control: the step-size policy (a pure function of the limits and the deck's [time] table).
add_library(meniscus_time STATIC step_control.cpp implicit_step_control.cpp)
target_include_directories(meniscus_time PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_time PUBLIC meniscus_core PRIVATE meniscus_warnings)
