#!/usr/bin/env bash
# First command of the README: installs what the command-line tool needs (scripts/install-deps.sh
# cli), builds the tool and its libraries in ./build (Release; no tests, benchmarks, examples, man
# pages or Python module), installs them under /usr/local (tool, bash completion, headers,
# libraries, CMake package, pkg-config file, shipped tables) and runs the main job on its built-in
# default: `modjscc bounds`, the paper's Fig. 3 setup.
#   quickstart.sh [--python]      --python: the Python module too (Debian's python3, numpy)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=(cli)
python=OFF
case ${1:-} in
  "") ;;
  --python) jobs+=(python) && python=ON ;;
  *) echo "quickstart.sh: unknown option '$1' (--python)" >&2 && exit 2 ;;
esac
start=$SECONDS
bash scripts/install-deps.sh "${jobs[@]}"
bash scripts/build.sh -DMODJSCC_BUILD_TESTS=OFF -DMODJSCC_BUILD_BENCHMARKS=OFF \
  -DMODJSCC_BUILD_EXAMPLES=OFF -DMODJSCC_BUILD_PYTHON=$python -DHELP2MAN=OFF
cmake --install build >/dev/null
./build/tools/modjscc bounds
echo "quickstart.sh: installed, built and ran in $((SECONDS - start)) s" >&2
