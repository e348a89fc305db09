# SPDX-License-Identifier: MIT
# Shared by the CLI tests (sourced, not run). Every test is called as
#     bash test_x.sh MENISCUS H5_STEPS SOURCE_DIR WORK_DIR
# runs in a fresh WORK_DIR, records each failed expectation with `fail` (naming the file or case), and ends with
# `finish`, which exits 1 if anything failed. Exit codes of the CLI: 0 ok, 2 bad input, 3 numerical failure,
# 5 audit outside its limits, 130 interrupted (include/meniscus/core/error.hpp, apps/meniscus/main.cpp).
set -u
MENISCUS=$1
H5_STEPS=$2
SRC=$3
WORK=$4
export MENISCUS H5_STEPS SRC WORK
# Running as root in containers, and singleton MPI without a launcher.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 2
failures=0

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# expect_rc WANT GOT WHAT
expect_rc() {
  [[ $2 == "$1" ]] || fail "$3: exit code $2, expected $1"
}

# expect_in FILE TEXT WHAT: FILE contains TEXT literally.
expect_in() {
  grep -qF -- "$2" "$1" || fail "$3: '$2' not in $1:"$'\n'"$(cat "$1")"
}

# json_value FILE KEY: the value of a top-level "key": value line of summary.json, quotes stripped.
json_value() {
  sed -n -e "s/^  \"$2\": \"\(.*\)\",\{0,1\}\$/\1/p" -e "t" -e "s/^  \"$2\": \([^\",]*\),\{0,1\}\$/\1/p" "$1" |
    head -n1
}

# Floating-point comparison: is_true "a <= b" (awk expression over numbers).
is_true() {
  awk "BEGIN { exit !($1) }"
}

finish() {
  if ((failures > 0)); then
    echo "$failures expectation(s) failed" >&2
    exit 1
  fi
  echo "all expectations met"
  exit 0
}
