#!/usr/bin/env bash
# Runs bench_linear_solver for every compiled-in solver on the 2-D elastic tangent and heat Jacobian at several
# sizes, one process per run (peak memory per solver), and writes the CSV the table in docs/implicit.md is made
# from. Usage: benchmarks/implicit/compare_solvers.sh BUILD_DIR [OUT.csv]   (single-threaded BLAS, CPU seconds)
set -euo pipefail
build=${1:?build directory}
out=${2:-solver_comparison.csv}
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
bench="$build/benchmarks/implicit/bench_linear_solver"
echo "solver,problem,dofs,nnz_matrix,nnz_factor,analyze_cpu_s,factorize_cpu_s,factorize_wall_s,solve_cpu_s,peak_mb,relative_residual" > "$out"
# n = 99, 157, 273: 2(n+1)^2 + 1 = 20k, 50k, 150k DOFs (elastic); (n+1)^2 nodes (heat)
for n in 99 157 273; do
  for s in eigen_ldlt eigen_lu cholmod umfpack; do
    "$bench" "$s" "$n" elastic >> "$out" || echo "$s,elastic,$n,failed" >> "$out"
  done
  for s in eigen_lu umfpack; do
    "$bench" "$s" "$n" heat >> "$out" || echo "$s,heat,$n,failed" >> "$out"
  done
done
cat "$out"
