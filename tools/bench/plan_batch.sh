#!/usr/bin/env bash
# Batch throughput of `osmag plan --queries` on the real map (issue #17): the 22 reference
# queries of ShanghaiTech_merge_2.queries.csv repeated 1,000 times (long routes across
# buildings and floors), on 1 and 2 threads, with the path and with --no-path. Prints
# queries per second without the map's load and precompute (timed with one query).
# Usage: tools/bench/plan_batch.sh   (after building; OSMAG=path/to/osmag, OSMAG_REAL_DATA=folder)
set -euo pipefail
cd "$(dirname "$0")/../.."
osmag=${OSMAG:-build/bin/osmag}
real=${OSMAG_REAL_DATA:-../shared/data/real}
map=$real/ShanghaiTech_merge_2.osm
queries=$real/ShanghaiTech_merge_2.queries.csv
[ -f "$map" ] || { echo "plan_batch.sh: $map not found" >&2; exit 2; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
head -1 "$queries" >"$scratch/many.csv"
for _ in $(seq 1000); do tail -n +2 "$queries"; done >>"$scratch/many.csv"
head -2 "$queries" >"$scratch/one.csv"
rows=$(($(wc -l <"$scratch/many.csv") - 1))
seconds() { # the wall time of one run, in seconds
  local start end
  start=$(date +%s.%N)
  "$osmag" plan "$map" "$@" >/dev/null || true
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'
}
base=$(seconds --queries "$scratch/one.csv")
for threads in 1 2; do
  for path in "" --no-path; do
    t=$(seconds --queries "$scratch/many.csv" --threads $threads $path)
    printf 'threads %d %-10s %6d queries in %.2f s (load %.2f s): %.0f queries/s\n' "$threads" "${path:-path}" \
      "$rows" "$t" "$base" "$(awk -v n="$rows" -v t="$t" -v b="$base" 'BEGIN { print n / (t - b) }')"
  done
done
