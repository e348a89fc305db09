# The whole coupled step (Simulation::step) and the per-step extras around the kernels.
meniscus_add_benchmark(bench_step bench_step.cpp)
target_compile_definitions(bench_step PRIVATE MENISCUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
