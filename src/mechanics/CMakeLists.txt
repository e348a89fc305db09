# Mechanics kernels on the Model: internal force with the material update, mass scaling, nodal updates,
# kinematic constraints, external loads.
add_library(meniscus_mechanics STATIC internal_force.cpp internal_force_reduced.cpp mass_scaling.cpp nodal_update.cpp
            constraints.cpp stress_measures.cpp external_loads.cpp)
target_include_directories(meniscus_mechanics PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_mechanics PUBLIC meniscus_model PRIVATE meniscus_warnings)
