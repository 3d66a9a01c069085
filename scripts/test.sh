#!/usr/bin/env bash
# Second command of the README: the contributor suite, to run before each commit. Installs what
# it needs (scripts/install-deps.sh test), builds in ./build (Release: libraries, tool, Python
# module, examples, tests; not the benchmarks) and runs the tests labelled `fast`. Everything else
# (labels slow, slurm, ...; the sanitizers; libFuzzer) is a step of .ci/run.
#   test.sh [CTEST_ARGUMENTS...]      e.g. test.sh -R Posterior
set -euo pipefail
cd "$(dirname "$0")/.."
[[ ${1:-} == --fast ]] && shift  # the suite is the fast label already
bash scripts/install-deps.sh test
start=$SECONDS
# -UHELP2MAN: find help2man again (scripts/quickstart.sh turns the man pages off).
bash scripts/build.sh -DMODJSCC_BUILD_TESTS=ON -DMODJSCC_BUILD_EXAMPLES=ON \
  -DMODJSCC_BUILD_PYTHON=ON -DMODJSCC_BUILD_BENCHMARKS=OFF -UHELP2MAN
built=$SECONDS
# ctest runs tests side by side, each with OpenMP threads: idle threads must sleep, not spin.
export OMP_WAIT_POLICY=passive
status=0
ctest --test-dir build --output-on-failure --parallel "$(nproc)" -L '^fast$' "$@" || status=$?
echo "test.sh: build $((built - start)) s, fast tests $((SECONDS - built)) s" >&2
exit $status
