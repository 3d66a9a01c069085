#!/usr/bin/env bash
# check_docs_self_contained.sh must report what it promises to and nothing else: run on a small
# made-up repository whose README has one line per word it must catch and lines of the ordinary
# senses it must leave alone.
set -uo pipefail
checker=$(cd "$(dirname "$0")" && pwd)/check_docs_self_contained.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/data" "$work/docs"
echo "# data" >"$work/data/README.md"
cat >"$work/README.md" <<'TEXT'
bad: as SPEC says
bad: see §2 of the notes
bad: the files of ../shared
bad: this was filed as an issue
bad: in this round the suite grew
bad: measured in the last round
bad: round 3 made it faster
bad: a campaign trimmed since
bad: a later session will
bad: TODO: measure
bad: [a link](docs/missing.md)
good: [x]_Delta = x - Delta*round(x/Delta), rounded to 12 digits, rounding, round-off
good: a round trip, shortest round-trip numbers, split in rounds, 7 interleaved rounds
good: [the model](docs/model.md), [the web](https://example.org/page)
TEXT
echo "# model" >"$work/docs/model.md"
output=$(bash "$checker" "$work")
status=$?
failed=0
if ((status != 1)); then
  echo "expected exit status 1, got $status"
  failed=1
fi
bad_lines=$(grep -n '^bad:' "$work/README.md" | cut -d: -f1)
for line in $bad_lines; do
  grep -q "^README.md:$line: " <<<"$output" || { echo "line $line not reported"; failed=1; }
done
for line in $(grep -n '^good:' "$work/README.md" | cut -d: -f1); do
  if grep -q "^README.md:$line: " <<<"$output"; then
    echo "line $line reported: $(grep "^README.md:$line: " <<<"$output")"
    failed=1
  fi
done
((failed == 0)) && echo "check_docs_self_contained.sh catches all $(wc -w <<<"$bad_lines") planted problems and nothing else"
exit $failed
