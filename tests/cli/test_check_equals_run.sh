#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `meniscus check` makes every check `run` makes before its first step, with the same exit code and message, and
# neither writes anything: a probe point outside the mesh (exit 2), a fixed step above the stability limit
# (exit 3, the message of the run's own refusal), an output folder that is a file, that lies under a file, or that
# cannot be written (exit 2, not an HDF5 "internal error"). Then the control: the unmodified deck passes both.
source "$(dirname "$0")/cli_lib.sh" "$@"

deck=$SRC/cases/weiner_boley_2d.toml
short=(--set time.end=0.01 --set "output.times=[]")

# same_refusal NAME RC "TEXT" ARGS...: check and run both exit RC with TEXT on stderr, and nothing appears in NAME/.
same_refusal() {
  local name=$1 rc=$2 want=$3 log=${1//\//_}
  shift 3
  "$MENISCUS" check "$deck" "${short[@]}" "$@" -o "$name" >"$log.check.out" 2>"$log.check.err"
  expect_rc "$rc" $? "check $name"
  expect_in "$log.check.err" "$want" "check $name"
  "$MENISCUS" run "$deck" -q "${short[@]}" "$@" -o "$name" >"$log.run.out" 2>"$log.run.err"
  expect_rc "$rc" $? "run $name"
  expect_in "$log.run.err" "$want" "run $name"
  if [[ -d $name ]]; then
    [[ -z $(ls -A "$name") ]] || fail "$name: run left $(ls -A "$name" | tr '\n' ' ')"
  elif [[ -e $name && ! -f $name ]]; then
    fail "$name: run created $name"
  fi
}

same_refusal probe 2 "output.probe[0].name: probe 'thickness' point 181 (0.0301667, 0, 0) m is outside the mesh" \
  --set "output.probe[0].end=[0.05, 0.0, 0.0]"
same_refusal fixed 3 "meniscus: numerical failure: fixed_dt = 0.001 s exceeds the mechanical stability limit" \
  --set time.target_dt=0 --set time.fixed_dt=1e-3
touch a_file
same_refusal a_file 2 "meniscus: error: -o a_file: a_file exists and is not a directory"
[[ -f a_file && ! -s a_file ]] || fail "a_file was changed"
same_refusal a_file/sub 2 "meniscus: error: -o a_file/sub: cannot create a_file/sub: $WORK/a_file is not a directory"
# A folder this process may not write: as root (who may write anywhere) the check runs as the user nobody.
mkdir -p locked && chmod 755 locked
as_other=()
if [[ $(id -u) == 0 ]]; then
  command -v setpriv >/dev/null && as_other=(setpriv --reuid=65534 --regid=65534 --clear-groups env HOME=/tmp)
else
  chmod 555 locked
fi
if [[ $(id -u) != 0 || ${#as_other[@]} -gt 0 ]]; then
  "${as_other[@]}" "$MENISCUS" check "$deck" -o locked/out >locked.out 2>locked.err
  expect_rc 2 $? "check -o locked/out"
  expect_in locked.err "-o locked/out: cannot create locked/out: $WORK/locked is not writable" "check -o locked/out"
  "${as_other[@]}" "$MENISCUS" run "$deck" -q "${short[@]}" -o locked/out >locked.run.out 2>locked.run.err
  expect_rc 2 $? "run -o locked/out"
  [[ ! -e locked/out ]] || fail "run -o locked/out created it"
else
  echo "no setpriv: the unwritable-folder case is not checked"
fi

"$MENISCUS" check "$deck" "${short[@]}" -o ok >ok.check.out 2>ok.check.err
expect_rc 0 $? "check (control)"
[[ ! -e ok ]] || fail "check created ok/"
"$MENISCUS" run "$deck" -q "${short[@]}" -o ok >ok.run.out 2>ok.run.err
expect_rc 0 $? "run (control)"
finish
