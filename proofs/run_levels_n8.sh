#!/usr/bin/env bash
# proofs/run_levels_n8.sh [DIR] — the n = 8 row of proofs/levels_all_graphs.md: Algorithm 2 on every
# connected 8-node graph with every single target (up to automorphism), in 400 shards run by GNU parallel on
# every core, each shard one `wsan prove --shard I/400` file in proofs/data/levels_n8_k1/ (tracked by git:
# commit it as shards finish, so that the campaign survives the machine it ran on; a session's machine and
# its results/ are not kept). DIR (default results/prove_n8_k1) holds what need not survive: the binary, the
# joblog, each shard's printed table.
# Restartable: a shard whose file exists is not run again (files are written atomically, so a file is a
# finished shard). When all 400 are there, they are merged (which checks settings, completeness and
# disjointness) into proofs/data/levels_n8_k1.csv.xz.
# WSAN (default build/bin/wsan) is copied into DIR once, so a rebuild during the campaign cannot mix
# binaries; JOBS (default: every core) and NICE (default 19) set the share of the machine it takes.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
dir=${1:-results/prove_n8_k1}
shards=400
data=proofs/data/levels_n8_k1
mkdir -p "$dir" "$data"
[[ -x $dir/wsan ]] || cp "${WSAN:-build/bin/wsan}" "$dir/wsan"
command -v parallel >/dev/null || { echo "run_levels_n8.sh: GNU parallel is missing (apt-get install parallel)" >&2; exit 2; }
# With autogroup scheduling (Linux's default for sessions), `nice` only ranks processes within their own
# session: a campaign started in a session of its own (setsid) took half of each core from a build at
# nice 0 in another. Leading its own session, the script lowers its autogroup too (the whole session is
# the campaign then; in a terminal's session it would lower the terminal, so it does not).
if [[ $(ps -o sid= -p $$ | tr -d ' ') == "$$" && -w /proc/self/autogroup ]]; then echo "${NICE:-19}" >/proc/self/autogroup 2>/dev/null || true; fi
todo=()
for i in $(seq 0 $((shards - 1))); do [[ -s $data/shard-$i.csv ]] || todo+=("$i"); done
echo "run_levels_n8.sh: ${#todo[@]} of $shards shards to run in $dir" >&2
if ((${#todo[@]})); then
  printf '%s\n' "${todo[@]}" | nice -n "${NICE:-19}" parallel -j "${JOBS:-$(nproc)}" --joblog "$dir/joblog" \
    "$dir/wsan" prove levels --min-nodes 8 --max-nodes 8 --k 1 --absorb --bags --max-states-per-case 60000000 \
      --shard {}/$shards --out "$data/shard-{}.csv" '>' "$dir/shard-{}.txt" '2>&1'
fi
"$dir/wsan" prove merge "$data"/shard-*.csv --out "$dir/all.csv" | tee "$dir/merge.txt"
xz -9 -c "$dir/all.csv" > proofs/data/levels_n8_k1.csv.xz.tmp && mv proofs/data/levels_n8_k1.csv.xz.tmp proofs/data/levels_n8_k1.csv.xz
echo "run_levels_n8.sh: proofs/data/levels_n8_k1.csv.xz written" >&2
