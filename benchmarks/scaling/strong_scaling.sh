#!/usr/bin/env bash
# Strong scaling of the explicit step: the same problem on 1, 2, 4, … MAX ranks.
#   bash benchmarks/scaling/strong_scaling.sh [MAX_RANKS] [OUT_DIR]     (from the repository root, after a build)
# Meshes: 2D 223² cells (≈150k DOF) and 469² cells (≈660k DOF, the paper's Figure 23 sizes), 3D 40³ hex cells
# (≈276k DOF). Each run takes a fixed number of steps; wall time is the time-loop wall from summary.json.
# Writes OUT_DIR/scaling.csv and OUT_DIR/scaling.png (speed-up and parallel efficiency). About 5 minutes on a
# 16-core machine; on 2 cores use MAX_RANKS=2.
set -euo pipefail
max=${1:-$(nproc)}
out=${2:-benchmarks/scaling/results}
meniscus=${MENISCUS:-./build/meniscus}
here=$(dirname "$0")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
csv="$out/scaling.csv"
echo "case,cells,dofs,ranks,steps,wall_s,ns_per_element_step,speedup,efficiency,peak_rss_mb_per_rank,bytes_per_dof" > "$csv"
ranks=()
for ((r = 1; r <= max; r *= 2)); do ranks+=("$r"); done
[ "${ranks[-1]}" -eq "$max" ] || ranks+=("$max")
run_case() {  # name deck n
  local name=$1 deck=$2 n=$3 base=""
  for r in "${ranks[@]}"; do
    local dir="$out/$name-np$r"
    mpirun --bind-to core -n "$r" "$meniscus" run "$deck" -q -o "$dir" --set "mesh.parameters.n=$n" > "$dir.log" 2>&1 ||
      { cat "$dir.log"; exit 1; }
    local j="$dir/summary.json"
    local wall cells dofs steps ns rss
    wall=$(grep -o '"wall_s": [0-9.e+-]*' "$j" | awk '{print $2}')
    cells=$(grep -o '"elements": [0-9]*' "$j" | awk '{print $2}')
    dofs=$(grep -o '"dofs": [0-9]*' "$j" | awk '{print $2}')
    steps=$(grep -o '"steps": [0-9]*' "$j" | awk '{print $2}')
    ns=$(grep -o '"ns_per_element_step": [0-9.e+-]*' "$j" | awk '{print $2}')
    rss=$(grep -o '"peak_rss_mb": [0-9.e+-]*' "$j" | awk '{print $2}')
    [ -n "$base" ] || base=$wall
    awk -v n="$name" -v c="$cells" -v d="$dofs" -v r="$r" -v s="$steps" -v w="$wall" -v b="$base" -v ns="$ns" -v m="$rss" \
      'BEGIN{sp=b/w; printf "%s,%s,%s,%s,%s,%s,%s,%.4f,%.4f,%s,%.1f\n", n,c,d,r,s,w,ns,sp,sp/r,m,m*1048576*r/d}' >> "$csv"
    echo "$name ranks=$r wall=${wall}s"
  done
}
run_case 2d-150k "$here/scaling_2d.toml" 223
run_case 2d-660k "$here/scaling_2d.toml" 469
run_case 3d-hex "$here/scaling_3d.toml" 40
/usr/bin/python3 "$here/plot_scaling.py" "$csv" "$out/scaling.png"
echo "wrote $csv and $out/scaling.png"
