#!/usr/bin/env bash
# python_install_test.sh BUILD_DIR WORK_DIR PYTHON PY_INSTALL_DIR
# The installed Python package: `cmake --install` into a scratch prefix, then the module must
# import from there (its RPATH finds the installed fourws libraries, not the build tree's) and
# compute a maneuver.
set -euo pipefail
build=$1 work=$2 python=$3 pydir=$4
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" 2>&1 \
  || { cat "$work/install.log"; exit 1; }
cd "$work"  # not the source or build tree
PYTHONPATH="$work/prefix/$pydir" "$python" - "$work/prefix" <<'PY'
import os, sys
import fourws
prefix = os.path.realpath(sys.argv[1])
assert os.path.realpath(fourws.__file__).startswith(prefix), fourws.__file__
delta, V = fourws.constrained_maneuver(fourws.RobotGeometry.paper(), [0.733, fourws.inf], -1.9321, 0, V=0.3)
assert delta.shape == (2, 4)
maps = [l for l in open("/proc/self/maps") if "libfourws_core" in l]
assert maps and all(prefix in l for l in maps), maps
print("installed fourws imports from", os.path.dirname(fourws.__file__))
PY
