#!/usr/bin/env bash
# Installs dependencies, builds the release preset and runs the emergency-braking
# world. Extra arguments are passed to `mixsim run`.
# Usage: scripts/demo.sh [mixsim run options...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/setup-deps.sh
bash scripts/build.sh release

out=results/emergency_braking
# --force: mixsim refuses to overwrite an existing --out directory otherwise.
build/release/bin/mixsim run worlds/emergency_braking.yaml --out "$out" --force "$@"
echo "demo: results in $(pwd)/$out"
