#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is missing, builds, and runs the main job.
# Until the baseline comparison report exists, the main job is the demo (scripts/demo.sh): level
# assignment under both drivers, a UGV mission, and an exhaustive proof on a 3x3 grid.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
"$root/scripts/demo.sh"
