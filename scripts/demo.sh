#!/usr/bin/env bash
# The demo (the main job until the comparison report of issue #7 lands). Results go to results/demo/.
#   1. Level assignment: Algorithm 2 under both drivers on a seeded 400-node scenario, checked against
#      Algorithm 1.
#   2. UGV missions on the same scenario: Algorithm 3 (centralized) and Algorithm 5 (the distributed
#      protocol, 10% message loss): trajectories and triplets.
#   3. The explorer proving Algorithm 2 on a 3x3 grid in every interleaving.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
wsan=${WSAN_BIN:-${WSAN_BUILD_DIR:-$root/build}/bin/wsan}
out=$root/results/demo
mkdir -p "$out"
scenario=$root/scenarios/demo_uniform_400.json
"$wsan" levels --scenario "$scenario" --driver rounds --out "$out/levels_rounds.csv"
"$wsan" levels --scenario "$scenario" --driver async --seed 7 --delay uniform:0.5,1.5 --out "$out/levels_async.csv"
"$wsan" navigate --scenario "$scenario" --trace "$out/trajectory.csv" --triplets "$out/triplets.csv"
"$wsan" navigate --scenario "$scenario" --control distributed --loss 0.1 --trace "$out/trajectory_distributed.csv" \
  --triplets "$out/triplets_distributed.csv"
"$wsan" explore levels --scenario "$root/scenarios/grid3x3.json" --reduction noop
echo "demo: results in $out"
