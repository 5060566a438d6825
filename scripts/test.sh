#!/usr/bin/env bash
# Builds railweld (installing what is missing) and runs the whole test suite except the
# on-demand "long" physics runs (ctest --test-dir build -L long).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh "$@"
ctest --test-dir "${RAILWELD_BUILD_DIR:-build}" --output-on-failure -j "$(nproc)" -LE long
