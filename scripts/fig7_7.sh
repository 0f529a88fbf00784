#!/usr/bin/env bash
# Fig. 7.7: leader-election messages per node against network density, 100 nodes uniform in 800×600
# (every node in the cluster, as in §7), seeds 1..SEEDS per density. Writes results/fig7_7.csv and prints it.
#   scripts/fig7_7.sh [SEEDS]   (default 10; needs a built wsan: ./scripts/build.sh)
source "$(dirname "${BASH_SOURCE[0]}")/figure_common.sh"
seeds=${1:-10}
echo "sigma,rc,seeds,mean_messages_per_node,min,max,all_agreed" > "$tmp/fig.csv"
for sigma in 6 8 10 12 15 20; do
  rc=$(awk -v s="$sigma" 'BEGIN { printf "%.3f", sqrt(s * 800 * 600 / (100 * 3.14159265358979)) }')
  vals=() agreed=true
  for seed in $(seq 1 "$seeds"); do
    "$wsan" deploy --nodes 100 --width 800 --height 600 --rc "$rc" --connected --targets 1 --seed "$seed" --out "$tmp/s.json" >/dev/null
    res=$("$wsan" elect --scenario "$tmp/s.json" --all --seed "$seed") || agreed=false
    vals+=("$(grep '^messages_per_node=' <<<"$res" | cut -d= -f2)")
  done
  printf '%s\n' "${vals[@]}" | awk -v s="$sigma" -v rc="$rc" -v n="$seeds" -v ok="$agreed" \
    '{ t += $1; if (NR == 1 || $1 < lo) lo = $1; if (NR == 1 || $1 > hi) hi = $1 } END { printf "%s,%s,%d,%.3f,%.3f,%.3f,%s\n", s, rc, n, t / NR, lo, hi, ok }' >> "$tmp/fig.csv"
done
publish fig7_7
