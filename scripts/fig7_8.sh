#!/usr/bin/env bash
# Fig. 7.8: total travel of the WSAN-aided greedy allocation (Algorithm 8) and of the simple allocation,
# each over the genetic allocator (population 80, 2000 generations, the seed's benchmark), N UGVs starting
# at one spot and M destinations, on connected uniform networks (300 nodes, 800×600, r_c = 80), SEEDS
# networks per N/M. Also the GA and greedy over the exact optimum (subset DP, straight lines), and greedy
# over the exact optimum on the hop model's own paths (descent metric: the allocation's loss alone,
# without the cost of travelling node to node). Hop-model travel, synchronous allocation rounds. Writes
# results/fig7_8.csv and prints it.
#   scripts/fig7_8.sh [SEEDS]   (default 10; needs a built wsan)
source "$(dirname "${BASH_SOURCE[0]}")/figure_common.sh"
seeds=${1:-10}
echo "ugvs,destinations,networks,greedy_over_ga,simple_over_ga,ga_over_exact,greedy_over_exact,greedy_over_exact_descent,greedy_messages_per_node" > "$tmp/fig.csv"
for nm in 1/2 1/4 2/4 2/6 2/8 3/6 3/9 3/12; do
  n=${nm%/*} m=${nm#*/}
  : > "$tmp/rows"
  for seed in $(seq 1 "$seeds"); do
    "$wsan" deploy --nodes 300 --width 800 --height 600 --rc 80 --connected --targets "$m" --ugvs "$n" --ugvs-together --seed "$seed" --out "$tmp/s.json" >/dev/null
    for meth in greedy simple ga exact; do "$wsan" allocate --scenario "$tmp/s.json" --method "$meth" --seed "$seed" > "$tmp/$meth.txt"; done
    "$wsan" allocate --scenario "$tmp/s.json" --method exact --metric descent > "$tmp/exact_descent.txt"
    echo "$(val total_distance "$tmp/greedy.txt") $(val total_distance "$tmp/simple.txt") $(val total_distance "$tmp/ga.txt") $(val total_distance "$tmp/exact.txt") $(val messages "$tmp/greedy.txt") $(val total_distance "$tmp/exact_descent.txt")" >> "$tmp/rows"
  done
  awk -v n="$n" -v m="$m" '{ k++; g += $1 / $3; s += $2 / $3; e += $3 / $4; ge += $1 / $4; gd += $1 / $6; msg += $5 / 300 }
    END { printf "%d,%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.1f\n", n, m, k, g / k, s / k, e / k, ge / k, gd / k, msg / k }' "$tmp/rows" >> "$tmp/fig.csv"
done
publish fig7_8
