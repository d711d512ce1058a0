#!/usr/bin/env bash
# The layer check must reject an upward include and accept the same tree without it.
set -euo pipefail
script=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp"/common "$tmp"/models "$tmp"/render "$tmp"/sim
echo '#include "common/error.h"' > "$tmp"/models/ok.cc
echo '#include "common/csv.h"' > "$tmp"/render/ok.cc
bash "$script" "$tmp" > "$tmp"/out.txt || { echo "clean tree rejected:"; cat "$tmp"/out.txt; exit 1; }
echo '#include "sim/world_spec.h"' > "$tmp"/render/bad.cc
if bash "$script" "$tmp" > "$tmp"/out.txt; then echo "upward include accepted"; exit 1; fi
expected='render/bad.cc:1: render/ includes "sim/world_spec.h" from sim/, a layer above it (allowed: common render)'
grep -qxF "$expected" "$tmp"/out.txt || { echo "unexpected message:"; cat "$tmp"/out.txt; exit 1; }
echo "1 passed, 0 failed"
