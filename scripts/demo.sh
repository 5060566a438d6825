#!/usr/bin/env bash
# Builds railweld (installing what is missing) and runs the demo case into out/demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/bin/railweld info
build/bin/railweld run cases/demo.toml --out out/demo "$@"
