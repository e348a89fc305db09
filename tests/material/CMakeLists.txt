meniscus_add_test(NAME test_material_bounded_newton SOURCES test_bounded_newton.cpp LIBS meniscus_material LABELS material)
meniscus_add_test(NAME test_material_steel_properties SOURCES test_steel_properties.cpp LIBS meniscus_material LABELS material)
meniscus_add_test(NAME test_material_steel_grades SOURCES test_steel_grades.cpp LIBS meniscus_material LABELS material)
meniscus_add_test(NAME test_material_creep_laws SOURCES test_creep_laws.cpp LIBS meniscus_material LABELS material)
meniscus_add_test(NAME test_material_tangent SOURCES test_tangent.cpp LIBS meniscus_material LABELS material implicit)
meniscus_add_test(NAME test_material_point SOURCES test_material_point.cpp LIBS meniscus_material LABELS material)
# The steel laws through load_case + Simulation (cases/solidifying_slab_steel.toml on a coarser mesh).
meniscus_add_test(NAME test_material_steel_slab SOURCES test_steel_slab.cpp LIBS meniscus_solver meniscus_input
                  LABELS material TIMEOUT 120)
