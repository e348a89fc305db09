# What the machine allows: the memory bandwidth the kernels are set against (docs/performance.md, "The limit").
add_executable(stream_triad stream_triad.cpp)
target_link_libraries(stream_triad PRIVATE meniscus_warnings)
