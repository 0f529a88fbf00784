#!/usr/bin/env bash
# Fig. 7.10–7.11: random networks with three carved coverage holes, patched by two UGVs (Algorithm 10).
# 800 nodes in 600×450, r_c = 45, r_s = r_c/√3, holes of radius 50, SEEDS networks. Per network: Rips holes
# (β₁) and ground-truth holes before, nodes added, the farthest-point reference (needs coordinates), the
# area lower bound ⌈hole area / π r_s²⌉, UGV distance, and whether β₁ and the ground truth end at 0.
# Writes results/fig7_11.csv and prints it with the means.
#   scripts/fig7_11.sh [SEEDS]   (default 10; needs a built wsan)
source "$(dirname "${BASH_SOURCE[0]}")/figure_common.sh"
seeds=${1:-10}
echo "seed,rips_holes,ground_truth_holes,hole_area,added,reference_added,lower_bound,trials,ugv_distance,holes_after,ground_truth_after,new_holes" > "$tmp/fig.csv"
for seed in $(seq 1 "$seeds"); do
  "$wsan" deploy --nodes 800 --width 600 --height 450 --rc 45 --connected --holes 3 --hole-radius 50 --targets 1 --ugvs 1 --seed "$seed" --out "$tmp/s.json" >/dev/null
  "$wsan" patch --scenario "$tmp/s.json" --ugvs 2 --reference --audit --out "$tmp/p.json" > "$tmp/p.txt" || true
  echo "$seed,$(val holes_before "$tmp/p.txt"),$(val ground_truth_before "$tmp/p.txt"),$(val uncovered_area_before "$tmp/p.txt"),$(val added "$tmp/p.txt"),$(val reference_added "$tmp/p.txt"),$(val lower_bound "$tmp/p.txt"),$(val trials "$tmp/p.txt"),$(val ugv_distance "$tmp/p.txt"),$(val holes_after "$tmp/p.txt"),$(val ground_truth_after "$tmp/p.txt"),$(val new_holes "$tmp/p.txt")" >> "$tmp/fig.csv"
done
publish fig7_11
awk -F, 'NR > 1 { n++; for (i = 2; i <= NF; i++) s[i] += $i } END { printf "mean"; for (i = 2; i <= NF; i++) printf ",%.2f", s[i] / n; printf "\n" }' "$root/results/fig7_11.csv"
