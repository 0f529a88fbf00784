#!/usr/bin/env bash
# library_only.sh SOURCE WORK: configures wsan with tests, apps and benchmarks off, as a user who only wants
# the headers would, and installs it. That must not look for OMPL (or anything else the baselines need).
set -euo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
cmake -S "$src" -B "$work/build" -DWSAN_BUILD_TESTS=OFF -DWSAN_BUILD_APPS=OFF -DWSAN_BUILD_BENCH=OFF >"$work/configure.log"
if grep -qi '^ompl_DIR' "$work/build/CMakeCache.txt"; then echo "FAIL: the library-only configure looked for OMPL"; exit 1; fi
cmake --install "$work/build" --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/include/wsan/run/explorer.hpp" && test -f "$work/prefix/lib/cmake/wsan/wsanConfig.cmake"
echo "library-only install: no OMPL looked up, headers and package files installed"
