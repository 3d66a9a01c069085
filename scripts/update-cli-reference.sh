#!/usr/bin/env bash
# Regenerates the README's command-line reference from the built tool's --help.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -DCLI=build/tools/modjscc -DREADME=README.md -DMODE=write -P cmake/CliReference.cmake
