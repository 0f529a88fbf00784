#!/usr/bin/env bash
# Installs every Debian package wsan needs (build, tests, benchmarks, baselines).
# Idempotent: packages already present are skipped, so a second run costs nothing.
set -euo pipefail

packages=(
  cmake ninja-build g++ make pkg-config
  libeigen3-dev libboost-graph-dev nlohmann-json3-dev libcli11-dev
  librapidcheck-dev libgtest-dev libgmock-dev libbenchmark-dev
  libnlopt-cxx-dev libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libgudhi-dev libglpk-dev gnuplot-nox nauty libnauty2-dev libtbb-dev parallel slurm-wlm munge spin bc z3 python3 chromium
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
