# The implicit assembly per cell against the explicit internal force, and the direct-solver comparison.
meniscus_add_benchmark(bench_implicit_assembly bench_implicit_assembly.cpp)
target_compile_definitions(bench_implicit_assembly PRIVATE MENISCUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_linear_solver bench_linear_solver.cpp)
target_link_libraries(bench_linear_solver PRIVATE meniscus meniscus_warnings)
target_compile_definitions(bench_linear_solver PRIVATE MENISCUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
