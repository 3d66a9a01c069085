#!/usr/bin/env bash
# The fast tests under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer, built
# with GCC in ./build-asan (RelWithDebInfo, so reports have lines). Any report fails its test.
# Installs nothing; scripts/install-deps.sh brings what it needs. Run after scripts/test.sh in CI.
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# Install rules off: the consumer tests, which install the package, are not registered (they
# test packaging, which the main suite covers, not our code's memory safety).
# -O1 -g1 (line tables only): what the sanitizers' authors recommend, and half the compile time
# of -O2 -g with Eigen, Boost and NLopt headers in every unit.
nice cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_CXX_FLAGS="$sanitize" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DMODJSCC_BUILD_TESTS=ON -DMODJSCC_BUILD_TOOLS=ON -DMODJSCC_BUILD_EXAMPLES=ON \
  -DMODJSCC_BUILD_PYTHON=OFF -DMODJSCC_BUILD_BENCHMARKS=OFF -DMODJSCC_INSTALL=OFF >/dev/null
start=$SECONDS
nice cmake --build build-asan --parallel "$(nproc)"
echo "sanitized build: $((SECONDS - start)) s"

# A report aborts its process, and is also written to a file here: a test that expects the CLI
# to fail, or matches only what a program prints, would pass over the abort alone. GCC 12's
# libgomp gave LeakSanitizer no false leaks (tried with 2 and 8 threads, passive and active
# waiting), so no suppression file is needed.
reports=$PWD/build-asan/sanitizer-reports
rm -rf "$reports" && mkdir -p "$reports"
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1:log_path=$reports/asan
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan
# ctest runs tests side by side, each with OpenMP threads: idle threads must sleep, not spin.
export OMP_WAIT_POLICY=passive
# The fuzz campaign's time limits, for code that runs 3 to 5 times slower.
export MODJSCC_FUZZ_TIME_FACTOR=5
# Left out, as they run no code of ours: the README's example check (text against text) and the
# header check (it compiles every public header again, which the main suite does).
excluded='^(example_closed_loop_in_readme|public_headers_compile_alone)$'
start=$SECONDS
status=0
ctest --test-dir build-asan --output-on-failure --parallel "$(nproc)" -L fast -E "$excluded" ||
  status=$?
echo "sanitized fast tests: $((SECONDS - start)) s"
for report in "$reports"/*; do
  [[ -e $report ]] || continue
  echo "sanitizer report $report:"
  cat "$report"
  status=1
done
exit $status
