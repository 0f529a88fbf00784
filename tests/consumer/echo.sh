#!/usr/bin/env bash
# echo.sh SOURCE WORK CXX WSAN_BUILD: installs wsan from WSAN_BUILD into WORK/prefix, builds examples/echo on
# its own against it (as a user's project), and checks that the correct wave holds and the buggy one is caught.
set -euo pipefail
src=$1 work=$2 cxx=$3 wsan_build=$4
rm -rf "$work" && mkdir -p "$work"
cmake --install "$wsan_build" --prefix "$work/prefix" >"$work/install.log"
cmake -S "$src/examples/echo" -B "$work/build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log"
cmake --build "$work/build" >"$work/build.log"
"$work/build/echo_explore" explore --graph cycle:5 | grep -qx 'verdict=holds'
rc=0; "$work/build/echo_explore" --buggy explore --graph path:3 >"$work/buggy.out" || rc=$?
[[ $rc == 1 ]] && grep -qx 'verdict=violated' "$work/buggy.out"
echo "echo example built against the installed wsan: correct holds, buggy caught"
