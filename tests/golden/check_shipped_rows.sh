#!/usr/bin/env bash
# Recomputes a grid of rows of the shipped coefficient tables (data/optimum_*.csv), or with
# `ceiling` as fifth argument of the shipped ceiling table (data/ceiling_gap.csv), with the
# modjscc CLI and checks that each equals the shipped row byte for byte.
#   check_shipped_rows.sh CLI DATA_DIR SNR_GRID PX_OVER_PZ_GRID [ceiling]
set -euo pipefail
cli=$(realpath "$1")
data=$2
snr=$3
si=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
count=0
kinds=(lattice centroid)
[[ ${5:-} == ceiling ]] && kinds=(ceiling)
for representative in "${kinds[@]}"; do
  if [[ $representative == ceiling ]]; then
    "$cli" table --snr-db "$snr" --px-over-pz-db "$si" --rows ceiling \
      --out "$work/$representative.csv" --quiet
    table="$data/ceiling_gap.csv"
  else
    "$cli" table --snr-db "$snr" --px-over-pz-db "$si" --representative "$representative" \
      --out "$work/$representative.csv" --quiet
    table="$data/optimum_$representative.csv"
  fi
  while IFS= read -r row; do
    key=$(cut -d, -f1,2 <<<"$row")
    shipped=$(grep -m1 -- "^$key," "$table" || true)
    count=$((count + 1))
    if [[ "$row" != "$shipped" ]]; then
      echo "FAIL $representative $key:"
      echo "  computed $row"
      echo "  shipped  $shipped"
      failed=1
    fi
  done < <(grep -v '^#' "$work/$representative.csv" | tail -n +2)
done
echo "$count rows compared"
exit $failed
