#!/usr/bin/env bash
# A before/after pair measured side by side: runs two builds of a benchmark binary interleaved and prints, per
# benchmark, each build's ns per element-step and the ratio after/before with its spread over the rounds.
#
#   bash benchmarks/compare.sh BEFORE_BIN AFTER_BIN [ROUNDS] [-- ARGS...]
#
# BIN is bench_step, bench_element, step_driver or anything that prints `NAME … ns_per_element_step=X` lines
# (Google Benchmark counters, with their k/M suffixes, are understood). ARGS go to both, e.g.
#   bash benchmarks/compare.sh /tmp/before/bench_step build/benchmarks/solver/bench_step 5 -- \
#     --benchmark_filter='step_box/quad4_reduced$' --benchmark_min_time=1
# The rounds alternate the order (before first, then after first) so that a drift of the machine's load hits
# both builds alike; `uptime` is printed before and after. The times are CPU times (Google Benchmark's CPU
# column, step_driver's process CPU time): on a loaded machine they still move with the contention for caches
# and memory, hence the pairs and the spread, and callgrind instruction counts for kernel changes.
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,14p' "$0"
  exit 2
fi
before=$1 after=$2
shift 2
rounds=5
if [ $# -gt 0 ] && [ "$1" != "--" ]; then rounds=$1; shift; fi
[ $# -gt 0 ] && [ "$1" = "--" ] && shift
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
echo "uptime before: $(uptime)"
for ((r = 1; r <= rounds; ++r)); do
  if ((r % 2)); then order="before after"; else order="after before"; fi
  for which in $order; do
    bin=$before
    [ "$which" = after ] && bin=$after
    "$bin" "$@" > "$log/$which.$r" 2>&1 || { cat "$log/$which.$r"; exit 1; }
  done
done
echo "uptime after:  $(uptime)"
/usr/bin/python3 - "$log" "$rounds" <<'PY'
import re, statistics, sys
log, rounds = sys.argv[1], int(sys.argv[2])
scale = {"": 1, "k": 1e3, "M": 1e6, "G": 1e9, "m": 1e-3, "u": 1e-6, "n": 1e-9}
pat = re.compile(r"ns_per_element_step=([0-9.eE+-]+)([kMGmun]?)s?\b")  # Google Benchmark appends s to an inverted rate
def read(path):
    out = {}
    for line in open(path):
        m = pat.search(line)
        if m and line.split():
            out[line.split()[0]] = float(m.group(1)) * scale[m.group(2)]
    return out
runs = {w: [read(f"{log}/{w}.{r}") for r in range(1, rounds + 1)] for w in ("before", "after")}
names = [n for n in runs["before"][0] if all(n in x for w in runs for x in runs[w])]
if not names:
    sys.exit("compare.sh: no `ns_per_element_step=` figure common to both builds")
print(f"{'benchmark':44s} {'before ns':>18s} {'after ns':>18s} {'after/before':>22s}")
for n in names:
    b = [x[n] for x in runs["before"]]
    a = [x[n] for x in runs["after"]]
    ratio = [y / x for x, y in zip(b, a)]
    fmt = lambda v: f"{statistics.median(v):7.1f} ({min(v):.0f}-{max(v):.0f})"
    print(f"{n:44s} {fmt(b):>18s} {fmt(a):>18s} "
          f"{statistics.median(ratio):8.3f} ({min(ratio):.3f}-{max(ratio):.3f})")
print(f"({rounds} interleaved rounds; median (min-max) of ns per element-step; the ratio is the median of the"
      " per-round ratios)")
PY
