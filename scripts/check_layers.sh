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
  # One awk pass per folder: "file:line: folder/ includes ..." for each upward include.
  out=$(grep -rn --include='*.h' --include='*.cc' -E '^[[:space:]]*#[[:space:]]*include[[:space:]]+"[^"]+/' "$folder" |
    awk -v folder="$folder" -v allowed=" ${allowed[$folder]} " -v layers=" $layers " '{
      split($0, parts, ":"); file = parts[1]; line = parts[2]
      inc = $0; sub(/^[^"]*"/, "", inc); sub(/".*$/, "", inc)
      top = inc; sub(/\/.*$/, "", top)
      if (index(layers, " " top " ") == 0) next       # a generated or system path
      if (index(allowed, " " top " ") == 0)
        printf "%s:%s: %s/ includes \"%s\" from %s/, a layer above it (allowed:%s)\n", file, line, folder, inc, top, substr(allowed, 1, length(allowed) - 1)
    }' || true)
  if [[ -n $out ]]; then
    echo "$out"
    bad=1
  fi
done
if [[ $bad -ne 0 ]]; then
  echo "check_layers: FAILED (order: common <- models <- controllers <- sim <- render <- app)"
  exit 1
fi
echo "check_layers: ok"
