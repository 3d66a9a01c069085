#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ in ./build-fuzz (clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, only the libraries they link) and runs each for SECONDS (default
# 60), as many at once as there are cores, from a scratch copy of its seed corpus
# fuzz/corpus/TARGET (which stays as checked in). Exits 1 on any finding (a crash, a sanitizer
# report, an uncaught exception, a leak, a timeout, a broken invariant), whose input is kept in
# build-fuzz/findings/; exits 77 (CTest's skip) without clang++ or libFuzzer.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
targets=(fuzz_sdr_batch fuzz_text_input fuzz_row_journal fuzz_simulation_journal)

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
if ! command -v clang++ >/dev/null; then
  echo "fuzz.sh: skipped: no clang++ (Debian: clang libclang-rt-14-dev)"
  exit 77
fi
echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' \
  >"$scratch/probe.cpp"
if ! clang++ -fsanitize=fuzzer "$scratch/probe.cpp" -o "$scratch/probe" 2>/dev/null; then
  echo "fuzz.sh: skipped: clang++ cannot link libFuzzer (Debian: libclang-rt-14-dev)"
  exit 77
fi

# -O1 -g: quick to build, lines in reports, assertions on. No tests, tools, Python, benchmarks.
start=$SECONDS
nice cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer" \
  -DMODJSCC_BUILD_FUZZERS=ON -DMODJSCC_BUILD_TESTS=OFF -DMODJSCC_BUILD_TOOLS=OFF \
  -DMODJSCC_BUILD_EXAMPLES=OFF -DMODJSCC_BUILD_PYTHON=OFF -DMODJSCC_BUILD_BENCHMARKS=OFF \
  -DMODJSCC_INSTALL=OFF >/dev/null
nice cmake --build build-fuzz --parallel "$(nproc)" --target "${targets[@]}"
echo "fuzz build: $((SECONDS - start)) s"

findings=$PWD/build-fuzz/findings  # this run's, emptied first
rm -rf "$findings" && mkdir -p "$findings"
# A finding stops a target at once (UBSan too).
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The journal targets' files: in memory where /dev/shm is (four times faster than on disk).
memory=$scratch
[[ -d /dev/shm && -w /dev/shm ]] && memory=/dev/shm
TMPDIR=$(mktemp -d "$memory/modjscc-fuzz.XXXXXX")
export TMPDIR
trap 'rm -rf "$scratch" "$TMPDIR"' EXIT

# Runs one target for $seconds; its log is $scratch/TARGET.log.
fuzz() {
  local target=$1
  cp -r "fuzz/corpus/$target" "$scratch/$target"
  # A batch line may be 64 KiB. -close_fd_mask=2 silences the code's own notes (libFuzzer and the
  # sanitizers keep reporting); replaying a finding shows them.
  local max_len=4096
  [[ $target == fuzz_sdr_batch ]] && max_len=66000
  nice "build-fuzz/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=20 \
    -max_len=$max_len -close_fd_mask=2 -print_final_stats=1 \
    -artifact_prefix="$findings/$target-" "$scratch/$target" >"$scratch/$target.log" 2>&1
}

status=0
for ((first = 0; first < ${#targets[@]}; first += $(nproc))); do
  pids=()
  for target in "${targets[@]:first:$(nproc)}"; do
    fuzz "$target" &
    pids+=($!)
  done
  for i in "${!pids[@]}"; do
    target=${targets[first + i]}
    if wait "${pids[i]}"; then
      runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$scratch/$target.log")
      speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$scratch/$target.log")
      echo "$target: no finding in ${seconds} s: $runs runs, $speed per second"
    else
      status=1
      echo "$target: FINDING; the end of its log:"
      tail -n 40 "$scratch/$target.log"
      for input in "$findings/$target"-*; do
        [[ -e $input ]] || continue
        echo "replay: build-fuzz/fuzz/$target $input"
        "build-fuzz/fuzz/$target" "$input" 2>&1 | tail -n 30 || true
      done
    fi
  done
done
exit $status
