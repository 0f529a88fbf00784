#!/bin/bash
# scripts/slurm/prove_array.sbatch PROVE-ARGS... — `wsan prove` as a Slurm job array (docs/cluster.md):
#   sbatch --array=0-63 scripts/slurm/prove_array.sbatch levels --min-nodes 8 --max-nodes 8 --absorb --bags
# Array task I of N runs shard I/N into $OUT/shard-I.csv (OUT defaults to the submission directory) with
# --resume; a task whose file exists ends at once, so the same line resubmits what was pre-empted or timed
# out. WSAN names the binary (default: wsan on PATH). When the array has finished: wsan prove merge $OUT/shard-*.csv --out all.csv
#SBATCH --job-name=wsan-prove
#SBATCH --cpus-per-task=1
#SBATCH --output=wsan-prove-%A_%a.out
set -euo pipefail
wsan=${WSAN:-wsan}
out=${OUT:-${SLURM_SUBMIT_DIR:-.}}
if [[ -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
  echo "prove_array.sbatch: not an array task; submit with sbatch --array=0-<N-1>" >&2; exit 2
fi
# The shards are numbered 0..N-1. N is the array's size, which must then be 0-(N-1) without gaps (another
# first index or gaps would leave shards out); SHARDS=N overrides it to resubmit some tasks of a campaign
# of N, e.g. SHARDS=64 sbatch --array=17,40 ...
i=$SLURM_ARRAY_TASK_ID
if [[ -n ${SHARDS:-} ]]; then
  n=$SHARDS
  if ! [[ $n =~ ^[1-9][0-9]*$ ]] || ((i >= n)); then
    echo "prove_array.sbatch: task $i is not a shard of SHARDS=$n" >&2; exit 2
  fi
else
  n=$SLURM_ARRAY_TASK_COUNT
  if [[ $SLURM_ARRAY_TASK_MIN != 0 || $SLURM_ARRAY_TASK_MAX != $((n - 1)) ]]; then
    echo "prove_array.sbatch: the array must be 0-$((n - 1)) without gaps (got min=$SLURM_ARRAY_TASK_MIN max=$SLURM_ARRAY_TASK_MAX count=$n); set SHARDS=N to resubmit some tasks of a campaign of N" >&2
    exit 2
  fi
fi
mkdir -p "$out"
# a finished shard (its file is written atomically) is not run again; an interrupted one resumes
if [[ -s $out/shard-$i.csv ]]; then echo "prove_array.sbatch: $out/shard-$i.csv is already there"; exit 0; fi
exec "$wsan" prove "$@" --shard "$i/$n" --out "$out/shard-$i.csv" --resume
