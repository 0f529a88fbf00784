#!/usr/bin/env bash
# Fig. 7.9: the WSAN-aided nearest-neighbour tour (Algorithm 9) against the plain nearest-neighbour tour,
# one UGV, K destinations, on connected uniform networks (200 nodes, 800×600, r_c = 80), SEEDS networks
# per K. ratio1_distance / ratio1_turning: share of networks where wsan-nn is no worse than nn in distance
# / in turning; ratio2: mean J(wsan-nn) / J(nn) for Eq. 4.1 with P = 0.35, Q = 0.65; exact_gap: mean
# J(wsan-nn) / J(exact) (K <= 12). Writes results/fig7_9.csv and prints it.
#   scripts/fig7_9.sh [SEEDS]   (default 20; needs a built wsan)
source "$(dirname "${BASH_SOURCE[0]}")/figure_common.sh"
seeds=${1:-20}
echo "destinations,networks,ratio1_distance,ratio1_turning,ratio2,exact_gap" > "$tmp/fig.csv"
for k in 3 5 8 10 12; do
  : > "$tmp/rows"
  for seed in $(seq 1 "$seeds"); do
    "$wsan" deploy --nodes 200 --width 800 --height 600 --rc 80 --connected --targets "$k" --ugvs 1 --seed "$seed" --out "$tmp/s.json" >/dev/null
    for m in wsan-nn nn exact; do "$wsan" tour --scenario "$tmp/s.json" --method "$m" > "$tmp/$m.txt"; done
    echo "$(val distance "$tmp/wsan-nn.txt") $(val distance "$tmp/nn.txt") $(val turning "$tmp/wsan-nn.txt") $(val turning "$tmp/nn.txt") $(val cost "$tmp/wsan-nn.txt") $(val cost "$tmp/nn.txt") $(val cost "$tmp/exact.txt")" >> "$tmp/rows"
  done
  awk -v k="$k" '{ n++; if ($1 <= $2 + 1e-9) d++; if ($3 <= $4 + 1e-9) t++; r += $5 / $6; g += $5 / $7 }
    END { printf "%d,%d,%.3f,%.3f,%.3f,%.3f\n", k, n, d / n, t / n, r / n, g / n }' "$tmp/rows" >> "$tmp/fig.csv"
done
publish fig7_9
