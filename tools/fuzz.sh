#!/usr/bin/env bash
# Runs one libFuzzer harness for a while:   tools/fuzz.sh TARGET SECONDS [libFuzzer args…]
#   TARGET: fuzz_reader | fuzz_model | fuzz_validate | fuzz_plan | fuzz_grid | fuzz_pairs | fuzz_places |
#           fuzz_prepared
# tools/fuzz.sh --prepare builds them all and the seeds (then OSMAG_FUZZ_PREPARED=1 runs).
# Builds the harnesses with clang (-fsanitize=fuzzer,address,undefined) into build-fuzz/
# when needed, makes a seed corpus from the real maps (../shared/data/real, if present),
# data/*.osm, tests/fixtures/**/*.osm and two small generated maps in build-fuzz/seeds/
# (scratch: never committed) — fuzz_grid's seeds are build-fuzz/seeds-grid: Nav2's map_server
# YAML files (../shared/data/grids), crops of their PGMs, a P2 PGM and two PNGs — and fuzzes with the working corpus build-fuzz/corpus/TARGET
# (kept between runs) and the dictionary tools/fuzz/osmag.dict. One input taking more than
# 1 s is a hang; RSS over 2 GB is a finding. Findings (crash-*, leak-*, timeout-*, oom-*)
# are written to build-fuzz/findings/TARGET/ and the script exits non-zero.
# Environment: OSMAG_FUZZ_TIMEOUT (seconds per input that count as a hang, default 1),
# OSMAG_FUZZ_BUILD_DIR (default build-fuzz), OSMAG_JOBS (build jobs, default
# nproc), OSMAG_FUZZ_INVARIANTS=1 (fuzz_plan also checks hierarchical = flat, lengths).
# Reproduce a finding: build-fuzz/bin/TARGET FILE
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(fuzz_reader fuzz_model fuzz_validate fuzz_plan fuzz_grid fuzz_pairs fuzz_places fuzz_prepared)
if [ "${1:-}" = "--prepare" ]; then
  target=--prepare
elif (($# >= 2)); then
  target=$1
  seconds=$2
  shift 2
  case "$target" in
    fuzz_reader | fuzz_model | fuzz_validate | fuzz_plan | fuzz_grid | fuzz_pairs | fuzz_places | fuzz_prepared) ;;
    *) echo "fuzz.sh: unknown target '$target' (${targets[*]})" >&2; exit 2 ;;
  esac
else
  echo "usage: tools/fuzz.sh TARGET SECONDS [libFuzzer arguments...] | tools/fuzz.sh --prepare" >&2
  exit 2
fi
build_dir=${OSMAG_FUZZ_BUILD_DIR:-build-fuzz}
jobs=${OSMAG_JOBS:-$(nproc)}

# Debug (assertions on) at -O1, but without CGAL's own expensive self-checks (CGAL_NDEBUG:
# e.g. a validity test of every polygon set in each Boolean operation), which made a
# campus-sized map take over the 1 s timeout per input.
prepare() {
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link -fno-sanitize-recover=all -DCGAL_NDEBUG" \
    -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
    -DOSMAG_SANITIZE=ON -DOSMAG_BUILD_FUZZERS=ON -DOSMAG_BUILD_TESTS=OFF \
    -DOSMAG_BUILD_BENCHMARKS=OFF >/dev/null
else
  cmake "$build_dir" >/dev/null  # pick up harnesses added since it was configured
fi
# The build's progress goes to stderr (a fuzz build takes minutes: no long silence).
if [ "$target" = --prepare ]; then
  echo "fuzz.sh: building ${targets[*]} in $build_dir" >&2
  cmake --build "$build_dir" --target "${targets[@]}" osmag-generate -j "$jobs" >&2
else
  echo "fuzz.sh: building $target in $build_dir" >&2
  cmake --build "$build_dir" --target "$target" osmag-generate -j "$jobs" >&2
fi
echo "fuzz.sh: built" >&2

# Seed corpus: every map the project knows, flattened to unique names.
seeds=$build_dir/seeds
rm -rf "$seeds"
mkdir -p "$seeds"
shopt -s nullglob globstar
for file in data/*.osm tests/fixtures/**/*.osm; do
  cp "$file" "$seeds/$(echo "$file" | tr '/' '_')"
done
# The real maps (865 KB) take longer than the 1 s timeout per input under ASan on a busy
# machine: slices of them are seeds instead: 8, 24 and 64 consecutive ways from the start
# and the middle, with the nodes they use and the tagged nodes (the root).
for file in ../shared/data/real/*.osm; do
  python3 - "$file" "$seeds/real_$(basename "$file" .osm)" <<'PY'
import sys
import xml.etree.ElementTree as ET
path, prefix = sys.argv[1], sys.argv[2]
root = ET.parse(path).getroot()
nodes = [e for e in root if e.tag == "node"]
ways = [e for e in root if e.tag == "way"]
for count in (8, 24, 64):
    for start in (0, len(ways) // 2):
        chosen = ways[start:start + count]
        used = {nd.get("ref") for way in chosen for nd in way.iter("nd")}
        keep = [n for n in nodes if n.get("id") in used or n.find("tag") is not None]
        out = ET.Element("osm", root.attrib)
        out.extend(keep + chosen)
        ET.ElementTree(out).write(f"{prefix}_{start}_{count}.osm", encoding="UTF-8", xml_declaration=True)
PY
done
"$build_dir/bin/osmag-generate" grid --buildings 1 --floors 2 --rooms 1 -o "$seeds/generated_grid_1_2_1.osm" >/dev/null 2>&1
"$build_dir/bin/osmag-generate" grid --buildings 2 --floors 1 --rooms 2 -o "$seeds/generated_grid_2_1_2.osm" >/dev/null 2>&1
grid_seeds
pairs_seeds
places_seeds
prepared_seeds
}

# fuzz_pairs' seeds: pairs files of both kinds, with comments, extra columns and a wrong pair.
pairs_seeds() {
rm -rf "$seeds-pairs"
mkdir -p "$seeds-pairs"
printf 'b_x,b_y,a_x,a_y\n0,0,10,5\n4,0,13.46,7\n0,3,8.5,7.6\n' >"$seeds-pairs/metres.csv"
printf '# survey\nnote,b_lat,b_lon,a_lat,a_lon\ndoor,31.0001,121.0001,-33.9,151.2\npillar,31.0002,121,-33.9001,151.2001\n' >"$seeds-pairs/latlon.csv"
printf 'a_y, a_x ,b_y,b_x\n1,2,3,4\n5,6,7,8\n9,10,11,12\n100,0,0,100\n' >"$seeds-pairs/reordered.csv"
}

# fuzz_prepared's seeds: patches of its valid prepared file (tools/fuzz/fuzz_prepared.cpp):
# flags and a cut length, then (offset, byte) triples — none, a few, a checksummed one, one
# read in place, a cut (in place).
prepared_seeds() {
rm -rf "$seeds-prepared"
mkdir -p "$seeds-prepared"
printf '\x00\xff\xff\xff' >"$seeds-prepared/unchanged"
printf '\x01\xff\xff\xff\x10\x00\x07' >"$seeds-prepared/checksummed"
printf '\x04\xff\xff\xff' >"$seeds-prepared/in-place"
printf '\x02\xff\xff\xff\x20\x01\x00\x40\x02\xff\x00\x03\x80' >"$seeds-prepared/patched"
printf '\x04\x00\x10\x00' >"$seeds-prepared/cut"
}

# fuzz_places' seeds: points and query tables, local and WGS84, with ids, quotes, comments.
places_seeds() {
rm -rf "$seeds-places"
mkdir -p "$seeds-places"
printf 'id,x,y,level\na,1,1,1\nb,6,2,1\n"c, d",-3,2,1\n' >"$seeds-places/points.csv"
printf '# ids\nid,lat,lon,level\np,31.00001,121.00002,1\nq,31.00002,121.00006,1\n' >"$seeds-places/latlon.csv"
printf 'id,start_x,start_y,start_level,goal_lat,goal_lon,goal_level\n1,1,1,1,31.00002,121.00006,1\n' >"$seeds-places/queries.csv"
}

# fuzz_grid's seeds: map_server YAML, 48×48 crops of the Nav2 PGMs (P5), and small P2,
# grey PNG and palette PNG images written here (python3's zlib, no imaging library).
grid_seeds() {
rm -rf "$seeds-grid"
mkdir -p "$seeds-grid"
for file in ../shared/data/grids/*.yaml; do cp "$file" "$seeds-grid/"; done
python3 - "$seeds-grid" ../shared/data/grids/*.pgm <<'PY'
import os, struct, sys, zlib
out, pgms = sys.argv[1], sys.argv[2:]
def header_end(data):
    fields, i = [], 2
    while len(fields) < 3:
        while data[i:i + 1].isspace(): i += 1
        if data[i:i + 1] == b"#":
            while data[i:i + 1] not in (b"\n", b""): i += 1
            continue
        j = i
        while not data[j:j + 1].isspace(): j += 1
        fields.append(int(data[i:j])); i = j
    return fields, i + 1
for path in pgms:
    data = open(path, "rb").read()
    if data[:2] != b"P5": continue
    (w, h, _), start = header_end(data)
    for n, (x0, y0) in enumerate([(w // 2, h // 2), (0, 0)]):
        side = min(48, w - x0, h - y0)
        rows = [data[start + (y0 + y) * w + x0:start + (y0 + y) * w + x0 + side] for y in range(side)]
        name = os.path.basename(path)[:-4]
        open(f"{out}/{name}_crop{n}.pgm", "wb").write(b"P5\n%d %d\n255\n" % (side, side) + b"".join(rows))
pixels = [[0 if (x + y) % 7 == 0 else 254 if x < 6 else 205 for x in range(10)] for y in range(8)]
open(f"{out}/ascii.pgm", "w").write("P2\n# a comment\n10 8\n255\n" +
                                    "\n".join(" ".join(map(str, row)) for row in pixels) + "\n")
def png(path, color_type, rows, palette=None):
    chunk = lambda kind, body: (struct.pack(">I", len(body)) + kind + body +
                                struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff))
    raw = b"".join(b"\0" + bytes(row) for row in rows)
    body = chunk(b"IHDR", struct.pack(">IIBBBBB", len(rows[0]), len(rows), 8, color_type, 0, 0, 0))
    if palette: body += chunk(b"PLTE", bytes(c for rgb in palette for c in rgb))
    open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + body + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
png(f"{out}/grey.png", 0, pixels)
png(f"{out}/palette.png", 3, [[v % 3 for v in row] for row in pixels], [(0, 0, 0), (205, 205, 205), (254, 254, 254)])
PY
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
# UBSan halts on the first report (a finding); tools/fuzz/ubsan.supp lists CGAL's own.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:suppressions=$PWD/tools/fuzz/ubsan.supp}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tools/fuzz/lsan.supp}
seeds=$build_dir/seeds
# OSMAG_FUZZ_PREPARED=1: the harnesses and seeds are there (fuzz.sh --prepare ran), so that
# several targets can run at once without building or rewriting the seeds concurrently.
if [ "$target" = --prepare ]; then
  prepare
  exit 0
fi
[ "${OSMAG_FUZZ_PREPARED:-0}" = 1 ] || prepare

corpus=$build_dir/corpus/$target
findings=$build_dir/findings/$target
mkdir -p "$corpus" "$findings"
# Short inputs mutate faster; validate and plan skip large maps anyway (see the harnesses).
max_len=(-max_len=131072)
case "$target" in
  fuzz_validate | fuzz_plan) max_len=(-max_len=65536) ;;
  fuzz_grid | fuzz_pairs | fuzz_places) max_len=(-max_len=16384) ;;
  fuzz_prepared) max_len=(-max_len=4096) ;;
esac
target_seeds=$seeds
[ "$target" = fuzz_grid ] && target_seeds=$seeds-grid
[ "$target" = fuzz_pairs ] && target_seeds=$seeds-pairs
[ "$target" = fuzz_places ] && target_seeds=$seeds-places
[ "$target" = fuzz_prepared ] && target_seeds=$seeds-prepared
set +e
dict=(-dict=tools/fuzz/osmag.dict)
[ "$target" = fuzz_grid ] && dict=()
[ "$target" = fuzz_pairs ] && dict=()
[ "$target" = fuzz_places ] && dict=()
[ "$target" = fuzz_prepared ] && dict=()
"$build_dir/bin/$target" "$corpus" "$target_seeds" "${dict[@]}" \
  -max_total_time="$seconds" -timeout="${OSMAG_FUZZ_TIMEOUT:-1}" -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$findings/" "${max_len[@]}" "$@"
status=$?
set -e
if ((status != 0)); then
  echo "fuzz.sh: $target found a problem (exit $status); inputs in $findings/" >&2
fi
exit $status
