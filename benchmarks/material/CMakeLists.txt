# Links meniscus_material only (not the whole `meniscus`), so a broken area elsewhere never blocks it.
add_executable(bench_material bench_material.cpp)
target_link_libraries(bench_material PRIVATE meniscus_material benchmark::benchmark meniscus_warnings)
