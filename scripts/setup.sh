#!/usr/bin/env bash
# Installs the Debian 12 packages fourws needs, when any is missing. Idempotent and
# non-interactive; works as root or through sudo. Used by scripts/demo.sh, scripts/test.sh
# and .ci/run. Extra package names on the command line are installed too (scripts/fuzz.sh:
# clang and its sanitizer runtimes).
set -euo pipefail

packages=(
  g++ cmake make pkg-config
  libeigen3-dev            # fourws::core
  libmujoco-dev            # sim: the MuJoCo plant (MuJoCo 2.2.2)
  coinor-libipopt-dev      # tracking: Ipopt 3.11 (MUMPS)
  libnlopt-cxx-dev         # tracking: NLopt
  libompl-dev              # planning: OMPL 1.5
  ompl-demos               # ompl_benchmark_statistics, for `fourws bench plan` logs
  libyaml-cpp-dev          # maps and robot files
  nlohmann-json3-dev       # fourws maneuver (JSON Lines)
  libcli11-dev             # the command line
  libgtest-dev             # tests
  libbenchmark-dev         # benchmarks
  python3 python3-matplotlib python3-numpy python3-yaml python3-pil   # figures, plots, reports
  pybind11-dev python3-dev python3-pytest   # the Python bindings and their tests (docs/python.md)
)

packages+=("$@")

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo -n)
else
  echo "setup: missing packages (${missing[*]}) and neither root nor sudo available" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
