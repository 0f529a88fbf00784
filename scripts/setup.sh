#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is missing, builds, and runs the main job.
# Until the baseline comparison report exists, the main job is the level-assignment demo: a seeded
# 400-node deployment (the seed's 800×600 field, r_c = 50), Algorithm 2 under both drivers, checked against Algorithm 1.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
"$root/scripts/demo.sh"
