#!/usr/bin/env bash
# Builds the fuzz preset and runs every fuzz target (fuzz/README.md) from its committed
# corpus for a bounded time. New inputs go to a scratch directory, never into fuzz/corpus/;
# a crash, leak, timeout or out-of-memory is saved there and fails the script.
# Usage: scripts/fuzz.sh [seconds per target (60)] [runs per target (unbounded)] [target...]
# MIXSIM_FUZZ_SEED fixes libFuzzer's seed (default 1): with a bounded number of runs the
# inputs tried are then the same on every machine, so CI's verdict is reproducible.
# MIXSIM_FUZZ_TIMEOUT (s per input, default 10) and MIXSIM_FUZZ_RSS_MB (default 2048): a
# long local campaign wants 60 and 4096 (docs/reliability.md, "Fourth campaign": under
# ASan the YAML targets' memory grows with the stack traces it keeps).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds=${1:-60}
runs=${2:--1}
shift $(( $# > 2 ? 2 : $# ))
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  targets=($(ls fuzz/corpus))
fi

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)"

scratch=${MIXSIM_FUZZ_SCRATCH:-$(mktemp -d "${TMPDIR:-/tmp}/mixsim-fuzz-run-XXXXXX")}
status=0
for t in "${targets[@]}"; do
  mkdir -p "$scratch/$t/corpus"
  dict=()
  case $t in world_loader | *_model) dict=(-dict=fuzz/world.dict) ;; esac
  echo "fuzz: $t for ${seconds}s (runs $runs)"
  if ! build/fuzz/bin/mixsim_fuzz_"$t" "${dict[@]}" -max_total_time="$seconds" -runs="$runs" \
      -seed="${MIXSIM_FUZZ_SEED:-1}" -timeout="${MIXSIM_FUZZ_TIMEOUT:-10}" -rss_limit_mb="${MIXSIM_FUZZ_RSS_MB:-2048}" -print_final_stats=1 -artifact_prefix="$scratch/$t/" \
      "$scratch/$t/corpus" "fuzz/corpus/$t" >"$scratch/$t/log" 2>&1; then
    echo "fuzz: $t FAILED; log and input in $scratch/$t/" >&2
    tail -40 "$scratch/$t/log" >&2
    status=1
  fi
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)|^#[0-9]+.*DONE' "$scratch/$t/log" || true
done
exit $status
