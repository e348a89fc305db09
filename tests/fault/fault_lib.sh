# SPDX-License-Identifier: MIT
# Shared by the fault tests and benchmarks/robustness/*.sh (sourced after tests/cli/cli_lib.sh, which provides
# MENISCUS, H5_STEPS, fail and expect_rc; the caller sets COMPARE to compare_results and SHIM to kill_at_write.so).
# The case: Weiner–Boley to 0.4 s, an output every 0.05 s and a checkpoint every 0.1 s (about a second).
FAULT_DECK=${FAULT_DECK:-$SRC/cases/weiner_boley_2d.toml}
# Under AddressSanitizer the injector comes before the ASan runtime in the library list, which ASan would refuse.
[[ -n ${ASAN_OPTIONS:-} ]] && export ASAN_OPTIONS="$ASAN_OPTIONS:verify_asan_link_order=0"
FAULT_ARGS=(--set time.end=0.4 --set "output.times=[]" --set output.interval=0.05 --set time.checkpoint_every=0.1)
# FAULT_LAUNCH: a launcher for the killed runs, e.g. (mpirun --oversubscribe -n 2); empty: one process. On several
# ranks the step files are written collectively by MPI-IO, so the injector then stops a rank inside an H5Dwrite.
FAULT_LAUNCH=(${FAULT_LAUNCH[@]+"${FAULT_LAUNCH[@]}"})

# fault_reference DIR: the uninterrupted run; sets FAULT_WALL to its wall time in seconds.
fault_reference() {
  local t0 t1
  t0=$(date +%s.%N)
  "${FAULT_LAUNCH[@]}" "$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" -o "$1" >"$1.out" 2>&1 ||
    fail "reference run $1: $(tail -3 "$1.out")"
  t1=$(date +%s.%N)
  FAULT_WALL=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
}

# fault_count_writes DIR: prints how many write calls the run makes into DIR (the most of any one process).
fault_count_writes() {
  mkdir -p "$1"
  KILL_WRITE_MATCH="$(realpath "$1")/" KILL_WRITE_COUNT="$(realpath "$1").count" LD_PRELOAD="$SHIM" \
    "${FAULT_LAUNCH[@]}" "$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" -o "$1" >"$1.out" 2>&1
  cat "$1".count.* | sort -n | tail -1
}

# fault_kill_at_write DIR K TORN: the run SIGKILLed at its K-th write into DIR (TORN=1: half of it written).
fault_kill_at_write() {
  mkdir -p "$1"
  # In a subshell that outlives the kill, so that bash's "Killed" notice stays out of the log.
  (KILL_WRITE_MATCH="$(realpath "$1")/" KILL_AT_WRITE=$2 KILL_WRITE_TORN=$3 LD_PRELOAD="$SHIM" \
    timeout -k 5 120 "${FAULT_LAUNCH[@]}" "$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" -o "$1" >"$1.out" 2>&1
   exit $?) 2>/dev/null
  local rc=$?
  # 137: killed (mpirun also reports a rank killed by signal 9 as 137); 124 would be a hang of the other rank.
  [[ $rc == 137 ]] || fail "$1: the run was to be killed at write $2 but exited $rc"
}

# fault_kill_after DIR SECONDS: the run SIGKILLed after SECONDS of wall time (under a launcher: every rank, as in a
# crash of the machine).
fault_kill_after() {
  "${FAULT_LAUNCH[@]}" "$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" -o "$1" >"$1.out" 2>&1 &
  local pid=$!
  sleep "$2"
  if ((${#FAULT_LAUNCH[@]} > 0)); then
    kill -KILL $(pgrep -P "$pid") 2>/dev/null
  fi
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
}

# fault_check_killed DIR WHAT: what a killed run left is readable, a prefix of the reference, and restartable.
# Prints "steps=N checkpoint=T|none" for the caller's record.
fault_check_killed() {
  local dir=$1 what=$2 steps=0 xdmf=0 ckpt=none
  if [[ -e $dir/results.h5 ]]; then
    if ! steps=$("$H5_STEPS" times "$dir/results.h5" 2>"$dir.h5err" | wc -l) || [[ -s $dir.h5err ]]; then
      fail "$what: $dir/results.h5 does not open: $(head -3 "$dir.h5err")"
    fi
    "$COMPARE" REF/results.h5 "$dir/results.h5" 0 within >"$dir.cmp" 2>&1 ||
      fail "$what: $dir/results.h5 differs from the uninterrupted run: $(cat "$dir.cmp")"
  fi
  [[ -e $dir/results.xdmf ]] && xdmf=$(grep -c '<Time ' "$dir/results.xdmf")
  ((steps >= xdmf)) || fail "$what: results.h5 lists $steps steps but results.xdmf $xdmf"
  if [[ -e $dir/checkpoint.bin ]]; then
    rm -rf "$dir.R"
    "${FAULT_LAUNCH[@]}" "$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" --restart "$dir" -o "$dir.R" \
      >"$dir.R.out" 2>&1
    local rc=$?
    # The checkpoint of the finished run is refused (exit 2): nothing is left to run from it.
    if [[ $rc == 2 ]] && grep -q "is not after the checkpoint time .*: nothing to run" "$dir.R.out"; then
      ckpt="the end (nothing left to run)"
    elif [[ $rc != 0 ]]; then
      fail "$what: restart from $dir/checkpoint.bin failed: $(tail -3 "$dir.R.out")"
    else
      "$COMPARE" REF/results.h5 "$dir.R/results.h5" 0 within >"$dir.R.cmp" 2>&1 ||
        fail "$what: the restart differs from the uninterrupted run: $(cat "$dir.R.cmp")"
      ckpt=$("$H5_STEPS" times "$dir.R/results.h5" | head -1 | awk '{ printf "%.6g", $2 }')
    fi
    if [[ $ckpt == "the end (nothing left to run)" ]]; then
      :
    elif [[ -z $ckpt ]]; then
      fail "$what: the restart from $dir/checkpoint.bin wrote no output"
    else
      "$COMPARE" REF/results.h5 "$dir.R/results.h5" 0 last >>"$dir.R.cmp" 2>&1 ||
        fail "$what: the restart's last output differs from the uninterrupted run's: $(cat "$dir.R.cmp")"
      ckpt="t = $ckpt s on"
    fi
  fi
  if [[ $ckpt == none ]]; then
    echo "$what: $steps steps readable (XDMF lists $xdmf); no checkpoint yet"
  else
    echo "$what: $steps steps readable (XDMF lists $xdmf); restart bit for bit from its outputs at $ckpt"
  fi
}
