#!/usr/bin/env bash
# Installs dependencies, builds the release preset, runs the emergency-braking world
# with a clip and its plots, then compares the controllers (report.md, report.html and
# overlaid plots), runs the Bullet test track with a clip, and a small sweep over sampled
# humans (sweeps/smoke.yaml: 12 runs, gathered into statistics and plots). Extra
# arguments are passed to the first `mixsim run`.
# Usage: scripts/demo.sh [mixsim run options...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/setup-deps.sh
bash scripts/build.sh release

mixsim=build/release/bin/mixsim
out=results/emergency_braking
# --force: mixsim refuses to overwrite an existing --out directory otherwise.
# write_plan: the clip draws the HV's predicted band and the AVs' plans from plan.csv.
"$mixsim" run worlds/emergency_braking.yaml --out "$out" --force --set output.write_plan=true \
  --video clip.mp4 "$@"
"$mixsim" plot "$out" --quiet
"$mixsim" compare worlds/emergency_braking.yaml --out "${out}_compare" --force --quiet
track=results/test_track
"$mixsim" run worlds/test_track.yaml --out "$track" --force --set output.write_plan=true --video clip.mp4
"$mixsim" plot "$track" --quiet
sweep=results/smoke_sweep
# A plan is written once; a previous demo's sweep directory (it has plan.json) is replaced.
if [[ -f $sweep/plan.json ]]; then rm -rf "$sweep"; fi
"$mixsim" sweep plan sweeps/smoke.yaml --out "$sweep" >/dev/null
"$mixsim" sweep run "$sweep" >/dev/null
"$mixsim" sweep gather "$sweep" >/dev/null

echo "demo: run results   $(pwd)/$out/"
echo "demo: clip          $(pwd)/$out/clip.mp4"
echo "demo: plots         $(pwd)/$out/plots/"
echo "demo: comparison    $(pwd)/${out}_compare/report.html (and report.md, plots/)"
echo "demo: test track    $(pwd)/$track/ (Bullet plant: clip.mp4, plots/ with low_level.png)"
echo "demo: sweep         $(pwd)/$sweep/summary/ (summary.md, runs.csv, plots/: 12 runs, sampled humans)"
