#!/usr/bin/env bash
# Catches a result that holds on one CPU only (docs/reliability.md, "Reproducibility"):
#   1. self-test: the canary (tests/sim/cpu_canary_test.cc) pins bytes natively, matches
#      them natively once more, and must then fail under scripts/generic-cpu.sh: else the
#      generic run executes the same code and steps 2 and 3 could catch nothing;
#   2. the golden tests (ctest label golden) under scripts/generic-cpu.sh;
#   3. a short shipped world run natively and under scripts/generic-cpu.sh, the two runs
#      compared by `mixsim diff` (the contract's tolerances);
#   4. the golden tests under qemu-x86_64 -cpu Haswell-v4 (FMA and AVX2, no AVX-512,
#      other cache sizes), which catches a library that reads cpuid by itself, as Eigen
#      did to size its matrix-product blocks. Skipped with a message without qemu-user.
# Usage: scripts/cpu_check.sh [BUILD_DIR]   (default build/ci, built by scripts/build.sh ci)
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build/ci}
generic=scripts/generic-cpu.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
step() { echo "cpu_check: $*"; }
fail() { echo "cpu_check: FAILED: $*" >&2; failed=1; }

canary=("$build/bin/cpu_canary_test" --gtest_brief=1)
export MIXSIM_CANARY_FILE=$tmp/canary.txt
if ! "${canary[@]}" > "$tmp/c1.log" 2>&1 || ! "${canary[@]}" > "$tmp/c2.log" 2>&1; then
  cat "$tmp/c1.log" "$tmp/c2.log" >&2
  fail "the canary does not reproduce its own bytes natively"
elif "$generic" "${canary[@]}" > "$tmp/c3.log" 2>&1; then
  fail "the canary passed under $generic: it runs the same code paths as natively, so this check cannot catch a CPU-dependent test (has the CPU no FMA or AVX, or do the tunables no longer apply?)"
else
  step "self-test: the canary passes natively and is caught under $generic ($(grep -c 'differs from the pinned' "$tmp/c3.log") of 2 pinned digests differ)"
fi

if "$generic" ctest --test-dir "$build" -L golden --output-on-failure > "$tmp/golden.log" 2>&1; then
  step "golden tests pass under $generic"
else
  cat "$tmp/golden.log" >&2
  fail "golden tests under $generic"
fi

world=worlds/paper/realtime_braking.yaml
if "$build/bin/mixsim" run "$world" --quiet --out "$tmp/native" &&
   "$generic" "$build/bin/mixsim" run "$world" --quiet --out "$tmp/generic" &&
   "$build/bin/mixsim" diff "$tmp/generic" "$tmp/native"; then
  step "$world: the native and the generic run agree within the contract"
else
  fail "$world: native against generic"
fi

if command -v qemu-x86_64 > /dev/null; then
  start=$SECONDS
  if qemu-x86_64 -cpu Haswell-v4 "$build/bin/golden_test" --gtest_brief=1 > "$tmp/qemu.log" 2>&1; then
    step "golden tests pass under qemu-x86_64 -cpu Haswell-v4 ($((SECONDS - start)) s)"
  else
    cat "$tmp/qemu.log" >&2
    fail "golden tests under qemu-x86_64 -cpu Haswell-v4"
  fi
else
  step "skipped the emulated CPU: qemu-x86_64 is not installed (apt-get install qemu-user)"
fi
exit $failed
