#!/usr/bin/env bash
# slurm_test.sh WSAN WORKDIR — the Slurm recipe of docs/cluster.md on a one-node Slurm that this test starts
# (scripts/slurm/local_cluster.sh): `sbatch --array` of scripts/slurm/prove_array.sbatch, waited for, merged,
# and compared with the unsharded run; an array that does not start at 0 is refused by the recipe, and one
# task resubmitted with SHARDS=N completes the campaign.
# Exits 77 (ctest: skipped) with the reason where Slurm cannot start, unless WSAN_REQUIRE_SLURM=1 (CI),
# where that is a failure.
set -uo pipefail
wsan=$(realpath "$1") work=$2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
work=$PWD
"$root/scripts/slurm/local_cluster.sh" start "$work/slurm" >env.sh 2>start.txt
rc=$?
if [[ $rc != 0 ]]; then
  cat start.txt
  if [[ $rc == 77 && ${WSAN_REQUIRE_SLURM:-0} != 1 ]]; then echo "skip Slurm recipe: $(cat start.txt)"; exit 77; fi
  echo "FAIL Slurm did not start (exit $rc)"; exit 1
fi
trap '"$root/scripts/slurm/local_cluster.sh" stop "$work/slurm"' EXIT
source env.sh
export PATH=$PATH:/usr/sbin
fails=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fails=$((fails + 1)); fi
}
recipe=$root/scripts/slurm/prove_array.sbatch
"$wsan" prove levels --max-nodes 5 --absorb >u.txt || { echo "FAIL unsharded run"; exit 1; }
# --wait: sbatch returns when every task has ended, with a non-zero status if any failed
check "sbatch --array=0-3 of the recipe: every task succeeds" \
  env WSAN="$wsan" OUT="$work/shards" timeout 600 sbatch --wait --quiet --array=0-3 --chdir="$work" "$recipe" levels --max-nodes 5 --absorb
check "the four shard files are there" bash -c "ls shards/shard-{0,1,2,3}.csv >/dev/null"
check "merged shards equal the unsharded table" bash -c "'$wsan' prove merge shards/shard-*.csv --out all.csv >m.txt && cmp <(grep ^row u.txt | sed 's/ seconds=[^ ]*//') <(grep ^row m.txt | sed 's/ seconds=[^ ]*//')"
check "merge of three of the four shards is refused (a missing shard)" bash -c "! '$wsan' prove merge shards/shard-{0,1,2}.csv >/dev/null 2>err3.txt && grep -q 'missing' err3.txt"
check "an array 1-3 is refused by the recipe (its shards would not cover the cases)" bash -c \
  "! env WSAN='$wsan' OUT='$work/bad' timeout 300 sbatch --wait --quiet --array=1-3 --chdir='$work' '$recipe' levels --max-nodes 4 && grep -q 'must be 0-2 without gaps' wsan-prove-*_1.out && [[ ! -e bad ]]"
rm -f shards/shard-2.csv
check "SHARDS=4 resubmits task 2 alone; tasks whose file exists end at once" bash -c \
  "env WSAN='$wsan' OUT='$work/shards' SHARDS=4 timeout 300 sbatch --wait --quiet --array=0,2 --chdir='$work' '$recipe' levels --max-nodes 5 --absorb && grep -q 'already there' wsan-prove-*_0.out && '$wsan' prove merge shards/shard-*.csv >m2.txt && cmp <(grep ^row m.txt | sed 's/ seconds=[^ ]*//') <(grep ^row m2.txt | sed 's/ seconds=[^ ]*//')"
if ((fails)); then
  echo "$fails Slurm check(s) failed; the daemons' logs:"; tail -n 20 "$(cat "$work/slurm/rundir" 2>/dev/null || echo "$work/slurm")"/*.log
  exit 1
fi
echo "all Slurm checks passed"
