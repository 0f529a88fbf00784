#!/usr/bin/env bash
# tests/campaign_test.sh WSAN WORK: proofs/run_levels_targets.sh at N = 5 (k = 2..5, 3 and 2 shards for k = 2
# and 3) gives, per k, the same cases, verdict and exact worst case as one unsharded `wsan prove --k K`;
# a second run has nothing left to do (restartable), and a missing shard makes the merge fail.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
wsan=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail=0
check() { local what=$1; shift; if "$@" >"$work/out.txt" 2>&1; then echo "ok   $what"; else echo "FAIL $what"; cat "$work/out.txt"; fail=1; fi; }
run() { DATA="$work/data" WSAN="$wsan" SHARDS_2=3 SHARDS_3=2 JOBS=2 NICE=0 "$root/proofs/run_levels_targets.sh" 5; }
check "run_levels_targets.sh 5 runs every shard and merges each k" run
for k in 2 3 4 5; do
  "$wsan" prove levels --min-nodes 5 --max-nodes 5 --k "$k" --absorb --bags --max-states-per-case 60000000 > "$work/ref$k.txt"
  check "k=$k: the merged table equals the unsharded one (cases, verdict, worst case)" \
    bash -c "diff <(grep -E '^(cases|verdict|violated|bounded)=|^row ' '$work/ref$k.txt' | sed 's/ seconds=[^ ]*//') <(grep -E '^(cases|verdict|violated|bounded)=|^row ' '$work/data/k$k.txt' | sed 's/ seconds=[^ ]*//')"
done
check "a second run has no shard left to run" bash -c "$(declare -f run); export root='$root' wsan='$wsan' work='$work'; run 2>&1 | grep -q '0 shards to run'"
check "every shard and every merged table is compressed, and no raw CSV is left" \
  bash -c "ls '$work'/data/k2-shard-1.csv.xz '$work'/data/k5.csv.xz >/dev/null && ! ls '$work'/data/*.csv >/dev/null 2>&1"
check "the merged table holds every case" bash -c "[[ \$(xz -dc '$work/data/k2.csv.xz' | grep -vc '^#\\|^n,') == \$(sed -n 's/^cases=//p' '$work/data/k2.txt') ]]"
xz -dc "$work/data/k2-shard-0.csv.xz" > "$work/s0.csv" && xz -dc "$work/data/k2-shard-2.csv.xz" > "$work/s2.csv"
check "with a shard missing the merge refuses" bash -c "! '$wsan' prove merge '$work/s0.csv' '$work/s2.csv' --out '$work/x.csv' >/dev/null 2>&1"
rm -f "$work/data/k2-shard-1.csv.xz"
check "with a shard missing the script runs it again" bash -c "$(declare -f run); export root='$root' wsan='$wsan' work='$work'; run 2>&1 | grep -q '1 shards to run'"
echo "failures=$fail"
exit $fail
