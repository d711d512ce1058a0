#!/usr/bin/env bash
# Installs dependencies and runs every test stage, each one whatever became of the
# others, then prints one line per stage and exits non-zero if any failed:
#   ci         the ci preset (Release, warnings as errors) and its test suite;
#   cpu        the results hold on other CPUs (scripts/cpu_check.sh);
#   sanitizer  the suite under ASan + UBSan (the debug preset);
#   fuzz       every fuzz target for a bounded time from its committed corpus.
# Extra arguments are passed to the ci ctest (e.g. -L sim, -R reference).
# MIXSIM_SANITIZE_SUITE=0 skips the sanitizer stage, MIXSIM_FUZZ_SECONDS=0 the fuzzing,
# MIXSIM_CPU_CHECK=0 the cpu stage; MIXSIM_SANITIZE_LABELS_EXCLUDE picks the ctest labels
# the sanitizer suite leaves out (docs/reliability.md, "Sanitizers in CI").
# Usage: scripts/test.sh [ctest options...]
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

summary=()
status=0
# stage NAME COMMAND...: runs the command, records "NAME: passed|FAILED (N s)".
stage() {
  local name=$1 start=$SECONDS
  shift
  echo "test.sh: stage $name"
  if "$@"; then
    summary+=("$name: passed ($((SECONDS - start)) s)")
  else
    summary+=("$name: FAILED ($((SECONDS - start)) s)")
    status=1
  fi
}
skip() {
  summary+=("$1: skipped ($2)")
}

ci_built=0
ci_suite() { bash scripts/build.sh ci && ci_built=1 && ctest --preset ci --output-on-failure -j2 "$@"; }
sanitizer_suite() {
  bash scripts/build.sh debug &&
    ctest --preset debug --output-on-failure -j2 -LE "${MIXSIM_SANITIZE_LABELS_EXCLUDE:-slow|osmesa|closed_loop}"
}

if ! bash scripts/setup-deps.sh; then
  echo "test.sh: the dependencies are missing; nothing can be built" >&2
  exit 1
fi
stage ci ci_suite "$@"
if [[ ${MIXSIM_CPU_CHECK:-1} == 0 ]]; then
  skip cpu "MIXSIM_CPU_CHECK=0"
elif [[ $ci_built == 1 ]]; then
  stage cpu bash scripts/cpu_check.sh build/ci
else
  skip cpu "the ci build failed"
  status=1
fi
if [[ ${MIXSIM_SANITIZE_SUITE:-1} != 0 ]]; then
  stage sanitizer sanitizer_suite
else
  skip sanitizer "MIXSIM_SANITIZE_SUITE=0"
fi
# Each fuzz target from its committed corpus for a fixed number of runs with a fixed seed
# (reproducible: the same inputs on every machine), at most MIXSIM_FUZZ_SECONDS each.
fuzz_seconds=${MIXSIM_FUZZ_SECONDS:-60}
if [[ $fuzz_seconds != 0 ]]; then
  stage fuzz bash scripts/fuzz.sh "$fuzz_seconds" "${MIXSIM_FUZZ_RUNS:-20000}"
else
  skip fuzz "MIXSIM_FUZZ_SECONDS=0"
fi

for line in "${summary[@]}"; do echo "test.sh: $line"; done
exit $status
