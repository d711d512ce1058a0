#!/usr/bin/env bash
# Configures and builds one CMake preset (default: release) from the repo root.
# Usage: scripts/build.sh [preset]   (presets: release, debug, ci; see CMakePresets.json)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

preset=${1:-release}
cmake --preset "$preset"
cmake --build --preset "$preset" -j"$(nproc)"
