#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# An output folder the run cannot write is refused up front: exit 2, a message naming the folder and the reason,
# in well under the time the case takes to run, and nothing created. Cases: a folder on a read-only file system
# (a read-only tmpfs as root; a folder without write permission otherwise), a new folder below it, a file where
# the folder should be, a file as a parent of it; and --restart from a missing folder or one without a checkpoint.
# Usage: test_output_dir.sh MENISCUS H5_STEPS SOURCE_DIR WORK_DIR [COMPARE KILL_SO]
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/cli_lib.sh" "$@"
source "$here/fault_lib.sh"

mkdir -p RO
if [[ $(id -u) == 0 ]]; then
  mount -t tmpfs -o ro,size=64k tmpfs RO 2>/dev/null && ro=mount || ro=none
else
  chmod a-w RO && ro=chmod
fi
# refused WHAT DIR EXPECTED_TEXT [run args]: exit 2, the text in the message, and DIR not created.
refused() {
  local what=$1 dir=$2 text=$3
  shift 3
  "$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" -o "$dir" "$@" >out.log 2>err.log
  expect_rc 2 $? "$what"
  expect_in err.log "$text" "$what"
  expect_in err.log "meniscus: error:" "$what"
  [[ -s out.log ]] && fail "$what: the run printed progress before refusing: $(head -3 out.log)"
}
if [[ $ro != none ]]; then
  refused "read-only output folder ($ro)" RO "-o RO: cannot write into RO ("
  refused "new folder in a read-only one ($ro)" RO/new/deeper "-o RO/new/deeper: cannot create RO/new/deeper: $(pwd)/RO is not writable"
  [[ -e RO/new ]] && fail "RO/new was created"
  [[ $ro == mount ]] && umount RO
  [[ $ro == chmod ]] && chmod u+w RO
else
  echo "no read-only check: root without mount permission (chmod does not stop root)"
fi
touch F
refused "a file in the way" F "-o F: F exists and is not a directory"
refused "a file as a parent" F/sub "-o F/sub: cannot create F/sub: $(pwd)/F is not a directory"
"$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" --restart MISSING -o X >out.log 2>err.log
expect_rc 2 $? "--restart from a missing folder"
expect_in err.log "MISSING" "--restart from a missing folder"
mkdir -p EMPTY
refused "--restart from a folder without a checkpoint" Y "EMPTY/checkpoint.bin: cannot open checkpoint" --restart EMPTY
[[ -e X || -e Y ]] && fail "a refused run created its output folder"
finish
