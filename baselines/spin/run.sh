#!/usr/bin/env bash
# Cross-check and race: SPIN (with and without its partial-order reduction) against `wsan explore`
# (without reduction, with `noop`, and with `dpor` under unordered delivery) on Algorithm 2, the same
# networks, the same semantics.
# Usage: baselines/spin/run.sh [SECONDS_PER_RUN (default 300)] [unordered|fifo (default unordered)]
# Prints one line per run: network tool reduction verdict states transitions seconds.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
wsan=${WSAN_BIN:-$root/build/bin/wsan}
limit=${1:-300}
sem=${2:-unordered}
work=${WSAN_SPIN_WORK:-$root/results/spin}
mkdir -p "$work" && cd "$work" || exit 1
command -v spin >/dev/null || { echo "spin is not installed (scripts/install-deps.sh installs it)" >&2; exit 1; }

# The four networks of issue #3: 6-node path, 6-node cycle, 3x3 grid (target in a corner), and a seeded
# 10-node random geometric graph (r_c = 40 in 100 x 100, seed 3: 24 edges); plus a sparser one (seed 5: 16
# edges), to show where the reductions' reach ends.
grid_edges() {  # grid W H -> JSON edge list
  local w=$1 h=$2 out="" v
  for ((y = 0; y < h; ++y)); do for ((x = 0; x < w; ++x)); do
    v=$((y * w + x))
    ((x + 1 < w)) && out+="[$v,$((v + 1))],"
    ((y + 1 < h)) && out+="[$v,$((v + w))],"
  done; done
  echo "[${out%,}]"
}
scen() { echo "{\"width\":10,\"height\":10,\"rc\":1,\"edges\":$2,\"nodes\":$3,\"targets\":[0],\"ugvs\":[{\"id\":\"u1\",\"node\":$(($3 - 1))}]}" >"$1.json"; }
scen path6 '[[0,1],[1,2],[2,3],[3,4],[4,5]]' 6
scen cycle6 '[[0,1],[1,2],[2,3],[3,4],[4,5],[5,0]]' 6
scen grid3x3 "$(grid_edges 3 3)" 9
"$wsan" deploy --nodes 10 --width 100 --height 100 --rc 40 --connected --targets 1 --ugvs 1 --seed 3 --out rgg10.json >/dev/null
"$wsan" deploy --nodes 10 --width 100 --height 100 --rc 40 --connected --targets 1 --ugvs 1 --seed 5 --out rgg10s.json >/dev/null

printf '%-8s %-5s %-9s %-8s %12s %12s %9s\n' network tool reduction verdict states transitions seconds
for net in path6 cycle6 grid3x3 rgg10s rgg10; do
  "$wsan" promela levels --scenario "$net.json" --semantics "$sem" --out "$net.pml" >/dev/null || exit 1
  for red in por none; do
    rm -rf "spin_${net}_$red" && mkdir -p "spin_${net}_$red" && cd "spin_${net}_$red" || exit 1
    spin -a "../$net.pml" >/dev/null
    flags=(-O2 -DSAFETY -DMEMLIM=16000)
    [[ $red == none ]] && flags+=(-DNOREDUCE)
    gcc "${flags[@]}" -o pan pan.c 2>/dev/null
    start=$(date +%s.%N)
    timeout "$limit" ./pan -m10000000 >pan.out 2>&1
    code=$?
    secs=$(echo "$(date +%s.%N) - $start" | bc)
    states=$(awk '/states, stored/ {print $1}' pan.out)
    trans=$(awk '/transitions \(= stored\+matched\)/ {print $1}' pan.out)
    errors=$(sed -n 's/.*errors: \([0-9]*\).*/\1/p' pan.out)
    if [[ $code == 124 ]]; then verdict=bound; elif [[ $errors == 0 ]]; then verdict=holds; else verdict=violated; fi
    printf '%-8s %-5s %-9s %-8s %12s %12s %9.2f\n' "$net" spin "$red" "$verdict" "${states:--}" "${trans:--}" "$secs"
    cd .. || exit 1
  done
  reds=(none noop)
  [[ $sem == unordered ]] && reds+=(dpor)  # dpor needs unordered delivery
  for red in "${reds[@]}"; do
    "$wsan" explore levels --scenario "$net.json" --semantics "$sem" --reduction "$red" --max-seconds "$limit" --max-states 200000000 --max-memory-mib 8000 >"wsan_${net}_$red.txt"
    get() { sed -n "s/^$1=//p" "wsan_${net}_$red.txt"; }
    printf '%-8s %-5s %-9s %-8s %12s %12s %9.2f\n' "$net" wsan "$red" "$(get verdict)" "$(get states)" "$(get transitions)" "$(get seconds)"
  done
done
