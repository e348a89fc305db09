# The whole coupled step (Simulation::step) and the per-step extras around the kernels.
meniscus_add_benchmark(bench_step bench_step.cpp)
target_compile_definitions(bench_step PRIVATE MENISCUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The step on a box of any size: the size sweep and the callgrind instruction counts (docs/performance.md).
add_executable(step_driver step_driver.cpp)
target_link_libraries(step_driver PRIVATE meniscus meniscus_warnings)
target_compile_definitions(step_driver PRIVATE MENISCUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
