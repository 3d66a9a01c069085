#!/usr/bin/env bash
# Second command of the README: install what is missing, build, and run the whole test suite.
# `--fast` runs only the tests labelled "fast".
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
labels=()
[[ "${1:-}" == "--fast" ]] && labels=(-L fast)
# ctest runs tests side by side, each with OpenMP threads: idle threads must sleep, not spin.
export OMP_WAIT_POLICY=passive
ctest --test-dir build --output-on-failure --parallel "$(nproc)" "${labels[@]}"
