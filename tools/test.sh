#!/usr/bin/env bash
# Quick start: install, build, and run the whole test suite; then the hardening stage
# (tools/ci-hardening.sh: the suite again under ASan + UBSan, and a short libFuzzer run of
# each harness). OSMAG_HARDENING=0 skips the hardening stage (a quick local run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
(cd build && ctest --output-on-failure -j "$(nproc)" --timeout 600)
if [ "${OSMAG_HARDENING:-1}" != 0 ]; then
  bash tools/ci-hardening.sh
fi
