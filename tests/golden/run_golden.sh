#!/usr/bin/env bash
# Runs every command of commands.txt with the modjscc CLI and compares what it prints (or the file
# it writes) with expected/NAME.txt, byte for byte but for the git revision in provenance lines.
#   run_golden.sh CLI [check|update]
set -euo pipefail
cli=$(realpath "$1")
mode=${2:-check}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SOURCE_DATE_EPOCH=0
failed=0
while IFS='|' read -r name arguments file; do
  name=$(echo "$name" | xargs)
  [[ -z "$name" || "$name" == \#* ]] && continue
  file=$(echo "$file" | xargs)
  rm -rf "${work:?}"/* && cp "$here/points.csv" "$work/"
  read -r -a argv <<<"$arguments"
  status=0
  (cd "$work" && "$cli" "${argv[@]}" >"$work/stdout" 2>"$work/stderr") || status=$?
  if ((status != 0)); then
    echo "FAIL $name: exit status $status ($(head -c 300 "$work/stderr"))"
    failed=1
    continue
  fi
  output="$work/stdout"
  [[ -n "$file" ]] && output="$work/$file"
  sed -E 's/\(git [^)]*\)/(git REV)/' "$output" >"$work/actual"
  if [[ "$mode" == update ]]; then
    cp "$work/actual" "$here/expected/$name.txt"
  elif ! cmp -s "$work/actual" "$here/expected/$name.txt"; then
    echo "FAIL $name: output differs from expected/$name.txt:"
    diff "$here/expected/$name.txt" "$work/actual" | head -20 || true
    failed=1
  fi
done <"$here/commands.txt"
exit $failed
