#!/usr/bin/env bash
# Installs dependencies, builds the ci preset (Release, warnings as errors) and
# runs the test suite. Extra arguments are passed to ctest (e.g. -L sim, -R reference).
# Usage: scripts/test.sh [ctest options...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/setup-deps.sh
bash scripts/build.sh ci
ctest --preset ci --output-on-failure -j2 "$@"
