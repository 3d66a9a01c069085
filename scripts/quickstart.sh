#!/usr/bin/env bash
# First command of the README: install what is missing, build, run the main job on its built-in
# default (the paper's Fig. 3 setup: optimized coefficients and both cost bounds), and installs the
# build under /usr/local (tool, library, CMake package, pkg-config file, Python module).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cmake --install build >/dev/null
./build/tools/modjscc bounds
