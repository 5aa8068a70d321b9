#!/usr/bin/env bash
# CI hardening stage, run by .ci/run after the normal build and tests:
#  1. the whole test suite under ASan + UBSan (tools/sanitize.sh, build-asan/);
#  2. a short run of each libFuzzer harness (tools/fuzz.sh, build-fuzz/), from the seed
#     corpus and whatever corpus earlier runs left in build-fuzz/corpus/.
# Exits non-zero on the first failure (a failing test, a sanitizer report, a fuzz finding).
# OSMAG_FUZZ_SECONDS sets the time per harness (default 60; 0 skips fuzzing).
# Prints a line when each stage (each build, the sanitized suite, each fuzz round) starts
# and ends, with the time since the start; the builds show their progress as they go.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${OSMAG_FUZZ_SECONDS:-60}
# A CI machine of unknown speed runs two ASan harnesses at once: only inputs over 10 s
# fail the run there (dedicated runs, tools/fuzz.sh, keep libFuzzer's 1 s hang limit).
export OSMAG_FUZZ_TIMEOUT=${OSMAG_FUZZ_TIMEOUT:-10}
started=$(date +%s)
stamp() { echo "ci-hardening: $1 after $(($(date +%s) - started)) s" >&2; }

stamp "building and running the test suite under ASan + UBSan (tools/sanitize.sh)"
bash tools/sanitize.sh
stamp "sanitized test suite passed"

if ((seconds > 0)); then
  # libFuzzer: clang and its runtime libraries (Debian 12: libclang-rt-14-dev).
  if ! command -v clang++ >/dev/null || ! dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null | grep -q "ok installed"; then
    if [ "$(id -u)" -ne 0 ]; then
      echo "ci-hardening: fuzzing needs clang and libclang-rt-14-dev (apt-get install clang libclang-rt-14-dev)" >&2
      exit 2
    fi
    stamp "installing clang and libclang-rt-14-dev"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev >/dev/null
  fi
  stamp "building the fuzz harnesses (tools/fuzz.sh --prepare)"
  bash tools/fuzz.sh --prepare
  stamp "fuzzers built"
  logs=${OSMAG_FUZZ_BUILD_DIR:-build-fuzz}/logs
  mkdir -p "$logs"
  # One harness per core at a time (2 on the CI machine): 8 × 60 s in 4 minutes.
  parallel=$(nproc)
  targets=(fuzz_reader fuzz_model fuzz_validate fuzz_plan fuzz_grid fuzz_pairs fuzz_places fuzz_prepared)
  failed=0
  for ((first = 0; first < ${#targets[@]}; first += parallel)); do
    pids=()
    stamp "fuzzing ${targets[*]:first:parallel} for $seconds s"
    for target in "${targets[@]:first:parallel}"; do
      OSMAG_FUZZ_PREPARED=1 bash tools/fuzz.sh "$target" "$seconds" >"$logs/$target.log" 2>&1 &
      pids+=("$!")
    done
    for index in "${!pids[@]}"; do
      target=${targets[first + index]}
      if wait "${pids[$index]}"; then
        echo "ci-hardening: $target: $(grep -E '^stat::number_of_executed_units' "$logs/$target.log" || true)" >&2
      else
        tail -n 60 "$logs/$target.log" >&2
        failed=1
      fi
    done
    ((failed == 0)) || exit 1
  done
  stamp "fuzzed each harness for $seconds s"
fi
stamp "done"
