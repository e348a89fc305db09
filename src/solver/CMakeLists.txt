# The solver (explicit and implicit): model set-up and partitioning, the step as a list of kernel calls, the run around it
# (outputs, checkpoints, repartitioning).
add_library(meniscus_solver STATIC
  build_model.cpp
  boundary_cells.cpp
  nodal_exchange.cpp
  step_sums.cpp
  energy_audit.cpp
  diagnostics.cpp
  simulation.cpp
  implicit_step.cpp
  implicit_stepper.cpp
  mass_scaling_pass.cpp
  output_rows.cpp
  output_fields.cpp
  run.cpp
  checkpoint.cpp
  rebalance.cpp
  load_case.cpp
  preflight.cpp
  progress.cpp
  run_folder.cpp
  checkpoint_identity.cpp
  shell_fronts.cpp)
target_include_directories(meniscus_solver PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_solver PUBLIC meniscus_implicit meniscus_thermal meniscus_mechanics meniscus_contact meniscus_time
                      meniscus_model meniscus_element meniscus_material meniscus_io meniscus_mesh meniscus_input
                      meniscus_parallel meniscus_core PRIVATE fmt::fmt meniscus_warnings)
