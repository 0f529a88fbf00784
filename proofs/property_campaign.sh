#!/usr/bin/env bash
# proofs/property_campaign.sh [--seeds K] [--cases N] [--jobs J] [--filter GTEST_FILTER] [--first-seed S]
# A campaign over fresh RapidCheck seeds: every property of build/properties/wsan_properties (or those the
# filter selects) runs K times, each from its own seed, N cases a run, on J processes by GNU parallel.
# ctest runs the properties from one fixed seed (properties/CMakeLists.txt); this is where new cases come
# from. Seeds are S, S+1, …, S+K−1 (S defaults to a fresh random number, printed), so a campaign is
# reproducible from its first line. Prints one line per run and, for every failure, RapidCheck's
# reproduce string; a summary line `campaign: runs=… failed=… properties=… seeds=S..S+K-1 cases_per_run=N`.
# Exit code 0 when every run passed, 1 when one failed, 2 on a usage error.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
props=${WSAN_BUILD_DIR:-$root/build}/properties/wsan_properties
seeds=8 cases=300 jobs=$(nproc) filter='*' first=''
usage() { sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while (($#)); do
  case $1 in
    --seeds) seeds=${2:-}; shift 2 ;;
    --cases) cases=${2:-}; shift 2 ;;
    --jobs) jobs=${2:-}; shift 2 ;;
    --filter) filter=${2:-}; shift 2 ;;
    --first-seed) first=${2:-}; shift 2 ;;
    -h|--help) usage ;;
    *) echo "property_campaign.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
for v in seeds cases jobs; do
  [[ ${!v} =~ ^[1-9][0-9]*$ ]] || { echo "property_campaign.sh: --$v must be a positive integer, got '${!v}'" >&2; exit 2; }
done
[[ -z $first ]] && first=$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')
[[ $first =~ ^[0-9]+$ ]] || { echo "property_campaign.sh: --first-seed must be a non-negative integer, got '$first'" >&2; exit 2; }
[[ -x $props ]] || { echo "property_campaign.sh: $props is not built (run scripts/build.sh)" >&2; exit 2; }
command -v parallel >/dev/null || { echo "property_campaign.sh: GNU parallel is missing (apt-get install parallel)" >&2; exit 2; }

# The property names, Suite.Name, from gtest's listing.
mapfile -t names < <("$props" --gtest_list_tests --gtest_filter="$filter" | awk '/^[^ ]/ && /\.$/ {s=$1; next} /^  / {print s $1}')
((${#names[@]})) || { echo "property_campaign.sh: the filter '$filter' selects no property" >&2; exit 2; }
last=$((first + seeds - 1))
echo "campaign: ${#names[@]} properties x seeds $first..$last, $cases cases a run, $jobs jobs"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# One run: its verdict line, and RapidCheck's output kept when it failed.
run() {
  local name=$1 seed=$2 log
  log=$(RC_PARAMS="seed=$seed max_success=$3" "$4" --gtest_filter="$name" 2>&1)
  if grep -q '^\[  PASSED  \] 1 test' <<<"$log"; then echo "pass $name seed=$seed"
  else
    echo "FAIL $name seed=$seed"
    grep -E 'Falsifiable|reproduce=|^[A-Za-z_:<>]*\(|Failure' <<<"$log" | head -8 | sed 's/^/    /'
  fi
}
export -f run
parallel -j "$jobs" --keep-order run {1} {2} "$cases" "$props" ::: "${names[@]}" ::: $(seq "$first" "$last") | tee "$out/runs"
runs=$(grep -c '^pass \|^FAIL ' "$out/runs")
failed=$(grep -c '^FAIL ' "$out/runs")
echo "campaign: runs=$runs failed=$failed properties=${#names[@]} seeds=$first..$last cases_per_run=$cases"
((failed == 0))
