#!/usr/bin/env bash
# proofs/run_levels_targets.sh [N] — the rest of the n = N row of proofs/levels_all_graphs.md: Algorithm 2 on
# every connected N-node graph with every target set of size k = 2 … N (up to automorphism; k = 1 is
# proofs/run_levels_n8.sh's campaign), each k in its own shards, by GNU parallel on every core.
# Shards per k follow the measured cost (k = 2 is ~70 % of it at n = 8, k ≥ 4 under 1 %): SHARDS_2 (default
# 100), SHARDS_3 (default 10), and one shard for each larger k. Each finished shard is one file
# DATA/k<K>-shard-<I>.csv.xz (default DATA = proofs/data/levels_n<N>_targets, tracked by git: commit it as
# shards finish; compressed, since the k = 4 shard alone is 33 MB of CSV at n = 8); restartable (a shard
# whose file exists is not run again; wsan writes the .csv atomically, and a .csv left beside its .xz by an
# interrupted compression is compressed again). When every shard of a k is there, they are merged
# (settings, completeness and disjointness checked) into DATA/k<K>.csv.xz, with merge's summary in
# DATA/k<K>.txt. WSAN (default build/bin/wsan), JOBS (default: every core) and NICE (default 19) as in
# run_levels_n8.sh. tests/campaign_test.sh runs this script at N = 5.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
n=${1:-8}
data=${DATA:-proofs/data/levels_n${n}_targets}
wsan=${WSAN:-build/bin/wsan}
command -v parallel >/dev/null || { echo "run_levels_targets.sh: GNU parallel is missing (apt-get install parallel)" >&2; exit 2; }
command -v xz >/dev/null || { echo "run_levels_targets.sh: xz is missing (apt-get install xz-utils)" >&2; exit 2; }
[[ -x $wsan ]] || { echo "run_levels_targets.sh: no wsan binary at $wsan (build it, or set WSAN)" >&2; exit 2; }
[[ $n =~ ^[2-8]$ ]] || { echo "run_levels_targets.sh: N must be 2..8, got $n" >&2; exit 2; }
mkdir -p "$data"
# Leading its own session (setsid), the script lowers its autogroup too, as run_levels_n8.sh does.
if [[ $(ps -o sid= -p $$ | tr -d ' ') == "$$" && -w /proc/self/autogroup ]]; then echo "${NICE:-19}" >/proc/self/autogroup 2>/dev/null || true; fi
# A finished shard whose compression was interrupted: compress it again (xz -f replaces a partial .xz).
for f in "$data"/k*-shard-*.csv; do [[ -e $f ]] && xz -9 -f "$f"; done
# The cheap rows first (k = N down to 2): a campaign stopped early still leaves whole rows to merge.
jobs=()
for k in $(seq "$n" -1 2); do
  case $k in 2) s=${SHARDS_2:-100} ;; 3) s=${SHARDS_3:-10} ;; *) s=1 ;; esac
  for i in $(seq 0 $((s - 1))); do [[ -s $data/k$k-shard-$i.csv.xz ]] || jobs+=("$k $i $s"); done
done
echo "run_levels_targets.sh: ${#jobs[@]} shards to run into $data" >&2
if ((${#jobs[@]})); then
  printf '%s\n' "${jobs[@]}" | nice -n "${NICE:-19}" parallel -j "${JOBS:-$(nproc)}" --colsep ' ' --halt now,fail=1 \
    "$wsan" prove levels --min-nodes "$n" --max-nodes "$n" --k {1} --absorb --bags --max-states-per-case 60000000 \
      --shard {2}/{3} --out "$data/k{1}-shard-{2}.csv" '>' /dev/null '&&' xz -9 -f "$data/k{1}-shard-{2}.csv"
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for k in $(seq 2 "$n"); do
  rm -f "$tmp"/*.csv
  for f in "$data"/k"$k"-shard-*.csv.xz; do xz -dc "$f" > "$tmp/$(basename "$f" .xz)"; done
  "$wsan" prove merge "$tmp"/k"$k"-shard-*.csv --out "$tmp/k$k.csv" > "$data/k$k.txt"
  xz -9 -c "$tmp/k$k.csv" > "$data/k$k.csv.xz.tmp" && mv "$data/k$k.csv.xz.tmp" "$data/k$k.csv.xz"
  grep -E '^(verdict|cases)=' "$data/k$k.txt" | tr '\n' ' ' | sed "s/^/run_levels_targets.sh: k=$k: /" >&2; echo >&2
done
