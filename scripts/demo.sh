#!/usr/bin/env bash
# The level-assignment demo (the main job until the report lands). Results go to results/demo/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
wsan=${WSAN_BIN:-${WSAN_BUILD_DIR:-$root/build}/bin/wsan}
out=$root/results/demo
mkdir -p "$out"
"$wsan" levels --scenario "$root/scenarios/demo_uniform_400.json" --driver rounds --out "$out/levels_rounds.csv"
"$wsan" levels --scenario "$root/scenarios/demo_uniform_400.json" --driver async --seed 7 \
  --delay uniform:0.5,1.5 --out "$out/levels_async.csv"
echo "demo: level tables in $out"
