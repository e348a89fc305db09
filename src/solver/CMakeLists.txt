# The explicit solver: model set-up, thermal and mechanical kernels, the time loop. The thermal/ and
# mechanics/ kernels are compiled here because they operate on the solver's Model.
add_library(meniscus_solver STATIC
  build_model.cpp
  boundary_cells.cpp
  simulation.cpp
  run.cpp
  checkpoint.cpp
  rebalance.cpp
  load_case.cpp
  preflight.cpp
  progress.cpp
  run_folder.cpp
  checkpoint_identity.cpp
  ../thermal/heat_conduction.cpp
  ../mechanics/internal_force.cpp
  ../mechanics/mass_scaling.cpp
  ../mechanics/stress_measures.cpp)
target_include_directories(meniscus_solver PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_solver PUBLIC meniscus_contact meniscus_element meniscus_material meniscus_io meniscus_mesh meniscus_input meniscus_parallel
                      meniscus_core PRIVATE meniscus_warnings)
