#!/usr/bin/env bash
# Installs, from Debian 12's packages, what the named jobs need and the machine lacks:
#   install-deps.sh [cli] [python] [test] [ci]      (default: cli)
#   cli     the command-line tool and the libraries (scripts/quickstart.sh)
#   python  the Python module (pybind11, numpy)
#   test    the contributor suite (scripts/test.sh): GoogleTest, the Python module and its
#           tests, pandas for the CSV loaders, pkg-config for the downstream projects, help2man
#           and groff for the man pages
#   ci      the rest of .ci/run: Google Benchmark, a one-node Slurm cluster, clang's libFuzzer
set -euo pipefail
cli=(cmake ninja-build g++ make git
     libeigen3-dev libnlopt-cxx-dev libboost-dev libcli11-dev nlohmann-json3-dev
     gnuplot-nox)  # gnuplot draws the figures (plot, reproduce, --plot)
python=(python3 python3-dev python3-numpy pybind11-dev python3-pybind11)
test=(libgtest-dev libgmock-dev python3-pandas pkg-config
      help2man groff-base)  # the man pages (cmake/ManPages.cmake) and their test
ci=(libbenchmark-dev
    slurm-wlm munge                               # tests/slurm: a one-node cluster
    clang libclang-rt-14-dev llvm libomp-dev)     # scripts/fuzz.sh: libFuzzer, llvm-symbolizer,
                                                  # clang's OpenMP
packages=()
for job in "${@:-cli}"; do
  case $job in
    cli) packages+=("${cli[@]}") ;;
    python) packages+=("${cli[@]}" "${python[@]}") ;;
    test) packages+=("${cli[@]}" "${python[@]}" "${test[@]}") ;;
    ci) packages+=("${cli[@]}" "${python[@]}" "${test[@]}" "${ci[@]}") ;;
    *) echo "install-deps.sh: unknown job '$job' (cli, python, test or ci)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  mapfile -t missing < <(printf '%s\n' "${missing[@]}" | sort -u)
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
