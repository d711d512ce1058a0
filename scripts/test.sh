#!/usr/bin/env bash
# Installs dependencies, builds the ci preset (Release, warnings as errors) and runs the
# test suite; then (issue 12) the suite under ASan + UBSan (the debug preset) and every
# fuzz target for a bounded time from its committed corpus (scripts/fuzz.sh).
# Extra arguments are passed to the ci ctest (e.g. -L sim, -R reference).
# MIXSIM_SANITIZE_SUITE=0 skips the sanitizer suite, MIXSIM_FUZZ_SECONDS=0 the fuzzing;
# MIXSIM_SANITIZE_LABELS_EXCLUDE picks the ctest labels the sanitizer suite leaves out
# (docs/reliability.md, "Sanitizers in CI").
# Usage: scripts/test.sh [ctest options...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/setup-deps.sh
bash scripts/build.sh ci
ctest --preset ci --output-on-failure -j2 "$@"

if [[ ${MIXSIM_SANITIZE_SUITE:-1} != 0 ]]; then
  start=$SECONDS
  bash scripts/build.sh debug
  ctest --preset debug --output-on-failure -j2 -LE "${MIXSIM_SANITIZE_LABELS_EXCLUDE:-slow|osmesa|closed_loop}"
  echo "test.sh: sanitizer suite took $((SECONDS - start)) s"
fi
# Each fuzz target from its committed corpus for a fixed number of runs with a fixed seed
# (reproducible: the same inputs on every machine), at most MIXSIM_FUZZ_SECONDS each.
fuzz_seconds=${MIXSIM_FUZZ_SECONDS:-60}
if [[ $fuzz_seconds != 0 ]]; then
  start=$SECONDS
  bash scripts/fuzz.sh "$fuzz_seconds" "${MIXSIM_FUZZ_RUNS:-20000}"
  echo "test.sh: fuzzing took $((SECONDS - start)) s"
fi
