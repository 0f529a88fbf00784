#!/usr/bin/env bash
# run.sh MODE SOURCE WORK CXX [WSAN_BUILD]: configure, build and run the consumer project.
set -euo pipefail
mode=$1 src=$2 work=$3 cxx=$4
rm -rf "$work" && mkdir -p "$work"
if [[ $mode == find_package ]]; then
  wsan_build=$5
  cmake --install "$wsan_build" --prefix "$work/prefix" >"$work/install.log"
  cmake -S "$src/tests/consumer" -B "$work/build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" -DWSAN_MODE=find_package \
        -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log"
else
  cmake -S "$src/tests/consumer" -B "$work/build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" -DWSAN_MODE=subdirectory \
        -DWSAN_SOURCE_DIR="$src" >"$work/configure.log"
fi
cmake --build "$work/build" >"$work/build.log"
"$work/build/consumer"
