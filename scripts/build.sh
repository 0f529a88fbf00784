#!/usr/bin/env bash
# Configures (once) and builds wsan in build/ (or $WSAN_BUILD_DIR). Incremental on later runs.
# Environment: WSAN_WERROR=ON turns warnings into errors; WSAN_SANITIZE=ON builds with ASan+UBSan;
# WSAN_BUILD_TYPE (default Release); WSAN_CMAKE_ARGS (extra configure arguments); WSAN_TARGETS (build
# only these targets); WSAN_JOBS (default 2).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WSAN_BUILD_DIR:-$root/build}
gen=()
if [[ ! -f $build/CMakeCache.txt ]] && command -v ninja >/dev/null; then gen=(-G Ninja); fi
cmake -S "$root" -B "$build" "${gen[@]}" \
  -DCMAKE_BUILD_TYPE="${WSAN_BUILD_TYPE:-Release}" \
  -DWSAN_WERROR="${WSAN_WERROR:-OFF}" -DWSAN_SANITIZE="${WSAN_SANITIZE:-OFF}" ${WSAN_CMAKE_ARGS:-} >/dev/null
targets=()
for t in ${WSAN_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" --parallel "${WSAN_JOBS:-2}" "${targets[@]}"
