#!/usr/bin/env bash
# implicit_one_rank.sh MENISCUS WORKDIR DECK
# The implicit method runs on one rank: under mpirun with two ranks it refuses with exit 2, a message that names
# the deck's time.method and the rank count, and writes nothing; on one rank (mpirun -n 1) it runs.
set -uo pipefail
meniscus=$1 work=$2 deck=$3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
mpirun --oversubscribe -n 2 "$meniscus" run "$deck" -q -o two --set time.end=0.1 --set "output.times=[0.1]" \
  > two.log 2>&1
rc=$?
[ "$rc" -eq 2 ] || { echo "2 ranks: exit code $rc, expected 2"; cat two.log; exit 1; }
grep -q "time.method: the implicit method runs on one rank (its sparse direct solvers are serial), not on 2" two.log ||
  { echo "2 ranks: the message does not say why"; cat two.log; exit 1; }
grep -q "$(basename "$deck"):[0-9]*:[0-9]*: time.method" two.log || { echo "2 ranks: no file:line:col"; cat two.log; exit 1; }
[ ! -e two ] || { echo "2 ranks: wrote two/"; exit 1; }
mpirun -n 1 "$meniscus" run "$deck" -q -o one --set time.end=0.1 --set "output.times=[0.1]" > one.log 2>&1 ||
  { echo "1 rank under mpirun failed"; cat one.log; exit 1; }
grep -q '"method": "implicit"' one/summary.json || { echo "1 rank: summary.json has no implicit method"; exit 1; }
echo "implicit: refused on 2 ranks (exit 2, named), runs on 1"
