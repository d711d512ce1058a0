#!/usr/bin/env bash
# Throughput of `mixsim sweep` (issue 13; figures in docs/performance.md): a sweep of
# emergency-braking runs against sampled humans on the local backend, against a loop of
# single `mixsim run`s of the same worlds and seeds; optionally the same on a throw-away
# one-node Slurm (tests/sweep/slurm_cluster.sh, needs root and Debian's Slurm packages).
# Release build: cmake --preset release && cmake --build --preset release.
# Usage: bench/sweep_throughput.sh [sweep runs (1000)] [loop runs (40)] [slurm runs (0: skip)]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin=$PWD/build/release/bin/mixsim
runs=${1:-1000} loop=${2:-40} slurm_runs=${3:-0}
cores=$(nproc)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/mixsim-sweep-bench-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }

sweep_file() {  # $1 runs -> a sweep file of the world with sampled humans, seeds 1..$1
  printf 'name: throughput\nworld: %s\nset: {hv.driver.profile: sample, hv.driver.mode: sample}\nseeds: {count: %d}\n' \
    "$PWD/worlds/emergency_braking.yaml" "$1"
}

# A plain loop: one `mixsim run` after another, the first $loop seeds.
t0=$(now)
for s in $(seq 1 "$loop"); do
  "$bin" run worlds/emergency_braking.yaml --set hv.driver.profile=sample --set hv.driver.mode=sample \
    --set seed="$s" --out "$tmp/loop/$s" >/dev/null
done
t_loop=$(echo "$(now) - $t0" | bc -l)

sweep_file "$runs" >"$tmp/local.yaml"
"$bin" sweep plan "$tmp/local.yaml" --out "$tmp/local" >/dev/null
t0=$(now)
"$bin" sweep run "$tmp/local" -j "$cores" --no-progress >/dev/null
t_local=$(echo "$(now) - $t0" | bc -l)

report() {  # $1 backend, $2 runs, $3 seconds
  awk -v b="$1" -v n="$2" -v t="$3" -v c="$cores" -v nl="$loop" -v tl="$t_loop" 'BEGIN {
    single = nl / tl; rate = n / t; ideal = c * single
    overhead = t * c / n - tl / nl
    printf "%-6s %5d runs in %7.1f s: %.3f runs/s; ideal %d x %.3f = %.3f runs/s; efficiency %.1f %%; " \
           "overhead per run %+.3f s (%+.1f %% of a %.3f s run)\n",
           b, n, t, rate, c, single, ideal, 100 * rate / ideal, overhead, 100 * overhead / (tl / nl), tl / nl }'
}
echo "single-run loop: $loop runs in $(printf %.1f "$t_loop") s"
report local "$runs" "$t_local"

if [[ $slurm_runs != 0 ]]; then
  cluster="$tmp/slurm"
  eval "$(tests/sweep/slurm_cluster.sh start "$cluster" 2>"$tmp/slurm_start.log")"
  trap 'tests/sweep/slurm_cluster.sh stop "$cluster" 2>/dev/null; rm -rf "$tmp"' EXIT
  sweep_file "$slurm_runs" >"$tmp/slurm.yaml"
  "$bin" sweep plan "$tmp/slurm.yaml" --out "$tmp/slurm_sweep" >/dev/null
  t0=$(now)
  "$bin" sweep run "$tmp/slurm_sweep" --backend slurm --no-gather-job --no-progress --mem-per-cpu 500M \
    ${MIXSIM_BENCH_RUNS_PER_TASK:+--runs-per-task $MIXSIM_BENCH_RUNS_PER_TASK} | grep -o 'as .* each)'
  t_slurm=$(echo "$(now) - $t0" | bc -l)
  report slurm "$slurm_runs" "$t_slurm"
fi
