add_executable(compare_results compare_results.cpp)
target_link_libraries(compare_results PRIVATE meniscus_io meniscus_warnings)

# Rank-count invariance, bit for bit: 1, 2, 3, 4 ranks (oversubscribed beyond the cores) and a 3 → 2 rank restart.
function(meniscus_rank_test name deck)
  add_test(NAME ${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rank_invariance.sh $<TARGET_FILE:meniscus_cli>
                   $<TARGET_FILE:compare_results> ${CMAKE_CURRENT_BINARY_DIR}/${name} ${deck} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "mpi" TIMEOUT 600 RUN_SERIAL TRUE)
endfunction()
meniscus_rank_test(mpi_rank_invariance_box2d ${CMAKE_CURRENT_SOURCE_DIR}/box_2d.toml)
meniscus_rank_test(mpi_rank_invariance_weiner_boley_2d ${PROJECT_SOURCE_DIR}/cases/weiner_boley_2d.toml
                   --set time.end=1.0 --set "output.times=[0.5,1.0]")
meniscus_rank_test(mpi_rank_invariance_weiner_boley_3d ${PROJECT_SOURCE_DIR}/cases/weiner_boley_3d.toml
                   --set time.end=0.5 --set "output.times=[0.25,0.5]")
# The billet octant with mold contact, friction, gap heat and the skew mirror plane.
meniscus_rank_test(mpi_rank_invariance_billet ${PROJECT_SOURCE_DIR}/cases/billet.toml
                   --set time.end=0.1 --set "output.times=[0.05,0.1]")
set_property(TEST mpi_rank_invariance_billet PROPERTY ENVIRONMENT RANK_CONTINUE=1)

# The automatic step (time.target_dt = "auto") chooses its step from global sums: exact window sums and a ladder
# of steps keep it, and so every field, the same on any rank count. Short windows for many choices: the
# Weiner–Boley slice with a shell from the first steps, the billet octant while still liquid (contact, ties).
meniscus_rank_test(mpi_rank_invariance_auto_step_weiner_boley_2d ${PROJECT_SOURCE_DIR}/cases/weiner_boley_2d.toml
                   --set "time.target_dt=\"auto\"" --set time.audit_window=200 --set time.end=0.5
                   --set "output.times=[0.25,0.5]")
meniscus_rank_test(mpi_rank_invariance_auto_step_billet ${PROJECT_SOURCE_DIR}/cases/billet.toml
                   --set "time.target_dt=\"auto\"" --set time.audit_window=200 --set time.end=0.02
                   --set "output.times=[0.01,0.02]")

# The 3D funnel piece: depth-dependent mold, local time, the mold-carried reference motion (a coarse mesh).
meniscus_rank_test(mpi_rank_invariance_funnel_3d ${PROJECT_SOURCE_DIR}/cases/funnel_3d.toml
                   --set mesh.parameters.h_t=0.01 --set mesh.parameters.h_mold=2e-3 --set mesh.parameters.h_liquid=5e-3
                   --set mesh.parameters.nz=5 --set time.end=0.02 --set "output.times=[0.01,0.02]" --set output.interval=0)

# Repartitioning from the state (parallel.rebalance_interval, solid_cell_weight, weighted restart) keeps the bits.
add_test(NAME mpi_rebalance_billet
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rebalance.sh $<TARGET_FILE:meniscus_cli> $<TARGET_FILE:compare_results>
                 ${CMAKE_CURRENT_BINARY_DIR}/mpi_rebalance_billet ${PROJECT_SOURCE_DIR}/cases/billet.toml
                 --set time.end=0.1 --set "output.times=[0.05,0.1]")
set_tests_properties(mpi_rebalance_billet PROPERTIES LABELS "mpi" TIMEOUT 600 RUN_SERIAL TRUE)

# The implicit method refuses more than one rank (exit 2, the deck's time.method named) and runs on one.
add_test(NAME mpi_implicit_one_rank
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/implicit_one_rank.sh $<TARGET_FILE:meniscus_cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/mpi_implicit_one_rank ${PROJECT_SOURCE_DIR}/cases/weiner_boley_2d_implicit.toml)
set_tests_properties(mpi_implicit_one_rank PROPERTIES LABELS "mpi" TIMEOUT 120 RUN_SERIAL TRUE)

# Block row redistribution for the output slabs, on 1 and 3 ranks.
meniscus_add_test(NAME test_row_blocks SOURCES test_row_blocks.cpp LIBS meniscus_parallel LABELS mpi)
add_test(NAME test_row_blocks_np3 COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${MPIEXEC_PREFLAGS}
         $<TARGET_FILE:test_row_blocks> ${MPIEXEC_POSTFLAGS} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_row_blocks_np3 PROPERTIES TIMEOUT 120 LABELS "mpi" PROCESSORS 3
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# Nodal sums across ranks (overlapped, in global cell order) and the boundary/interior cell split, on 1 and 3 ranks.
meniscus_add_test(NAME test_nodal_sum SOURCES test_nodal_sum.cpp LIBS meniscus_solver LABELS mpi)
add_test(NAME test_nodal_sum_np3 COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${MPIEXEC_PREFLAGS}
         $<TARGET_FILE:test_nodal_sum> ${MPIEXEC_POSTFLAGS} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_nodal_sum_np3 PROPERTIES TIMEOUT 120 LABELS "mpi" PROCESSORS 3
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
