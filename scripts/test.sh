#!/usr/bin/env bash
# The whole test suite: builds what is missing, then runs every test (unit, property, CLI, browser,
# hardware emulators, consumer projects) with ctest. Extra arguments go to ctest (e.g. -L property, -R Algorithm2).
# Random runs print their seeds; RapidCheck failures print RC_PARAMS to reproduce them.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/build.sh"
cd "${WSAN_BUILD_DIR:-$root/build}"
ctest --output-on-failure --parallel "${WSAN_JOBS:-2}" "$@"
