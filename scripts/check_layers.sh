#!/usr/bin/env bash
# Fails when a source folder includes a project header from a layer above it.
# Layers, bottom first: common <- models <- controllers <- sim <- render <- app.
# render/ reads run files only, so it may include common/ and itself, nothing else.
# tests/ and bench/ may include anything.
# Usage: scripts/check_layers.sh [repo root]
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
cd "$root"

declare -A allowed=(
  [common]="common"
  [models]="common models"
  [controllers]="common models controllers"
  [sim]="common models controllers sim"
  [render]="common render"
  [app]="common models controllers sim render app"
)
layers="common models controllers sim render app"

bad=0
for folder in $layers; do
  [[ -d $folder ]] || continue
  while IFS= read -r hit; do
    file=${hit%%:*}
    rest=${hit#*:}
    line=${rest%%:*}
    inc=$(sed -E 's/.*#include "([^"]+)".*/\1/' <<<"$rest")
    top=${inc%%/*}
    [[ $inc == */* ]] || continue                       # a local "x.h"
    [[ " $layers " == *" $top "* ]] || continue         # a generated or system path
    if [[ " ${allowed[$folder]} " != *" $top "* ]]; then
      echo "$file:$line: $folder/ includes \"$inc\" from $top/, a layer above it (allowed: ${allowed[$folder]})"
      bad=1
    fi
  done < <(grep -rn --include='*.h' --include='*.cc' -E '^\s*#\s*include\s+"' "$folder" || true)
done
if [[ $bad -ne 0 ]]; then
  echo "check_layers: FAILED (order: common <- models <- controllers <- sim <- render <- app)"
  exit 1
fi
echo "check_layers: ok"
