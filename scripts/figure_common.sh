# scripts/figure_common.sh — sourced by scripts/fig7_*.sh: strict mode, the wsan binary, a scratch
# directory removed on exit, `val KEY FILE` to read a key=value summary, and `publish NAME` to move
# $tmp/fig.csv to results/NAME.csv in one step (never half-written) and print it.
#   usage: source "$(dirname "${BASH_SOURCE[0]}")/figure_common.sh"
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[1]}")/.." && pwd)
wsan=${WSAN_BIN:-${WSAN_BUILD_DIR:-$root/build}/bin/wsan}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
val() { grep "^$1=" "$2" | cut -d= -f2; }
publish() {
  local out=$root/results/$1.csv
  mkdir -p "$(dirname "$out")"
  mv "$tmp/fig.csv" "$out"
  cat "$out"
}
