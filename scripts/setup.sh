#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is missing, builds, and runs the main job.
# The main job is the baseline comparison report on the default scenarios (every Chapter 7 experiment
# with its baselines): results/report/index.html and results/report/report.md. Extra arguments go to
# `wsan report` (e.g. --quick, --resume, --only fig7.6).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
"${WSAN_BUILD_DIR:-$root/build}/bin/wsan" report --out "$root/results/report" "$@"
