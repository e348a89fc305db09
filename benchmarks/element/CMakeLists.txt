# Element kernels: thermal conduction + enthalpy update and the internal-force / material update, per cell.
meniscus_add_benchmark(bench_element bench_element.cpp)
target_compile_definitions(bench_element PRIVATE MENISCUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
