#!/usr/bin/env bash
# First command of the README: install what is missing, build, run the built-in example.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/tools/modjscc example
