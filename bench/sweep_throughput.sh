#!/usr/bin/env bash
# Throughput of `mixsim sweep` (issue 13; figures in docs/performance.md): a sweep of
# emergency-braking runs against sampled humans on the local backend, against a loop of
# single `mixsim run`s of the same worlds and seeds; optionally the same on a throw-away
# one-node Slurm (tests/sweep/slurm_cluster.sh, needs root and Debian's Slurm packages).
# Release build: cmake --preset release && cmake --build --preset release.
# Usage: bench/sweep_throughput.sh [local sweep runs (1000; 0: skip)] [loop runs (40)] [slurm runs (0: skip)]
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

# A plain loop: one `mixsim run` after another, the first $loop seeds. It runs before and
# after each sweep, and the sweep is compared with the mean of the two (the host's speed
# drifts by tens of per cent over minutes on this shared VM).
loop_once() {  # [$1: output prefix] -> seconds
  local t0
  t0=$(now)
  for s in $(seq 1 "$loop"); do
    "$bin" run worlds/emergency_braking.yaml --set hv.driver.profile=sample --set hv.driver.mode=sample \
      --set seed="$s" --out "$tmp/loop${1:-}/$s" --force >/dev/null
  done
  echo "$(now) - $t0" | bc -l
}
t_before=$(loop_once)

# What the hardware gives: $cores such loops at once (no sweep), and the sweep machinery
# alone: the same runs as a sweep on one process.
t0=$(now)
for c in $(seq 1 "$cores"); do loop_once "_par$c" >/dev/null & done
wait
t_par=$(echo "$(now) - $t0" | bc -l)
sweep_file "$loop" >"$tmp/one.yaml"
"$bin" sweep plan "$tmp/one.yaml" --out "$tmp/one" >/dev/null
t0=$(now)
"$bin" sweep run "$tmp/one" -j 1 --no-progress >/dev/null
t_one=$(echo "$(now) - $t0" | bc -l)
if [[ $runs != 0 ]]; then
  sweep_file "$runs" >"$tmp/local.yaml"
  "$bin" sweep plan "$tmp/local.yaml" --out "$tmp/local" >/dev/null
  t0=$(now)
  "$bin" sweep run "$tmp/local" -j "$cores" --no-progress >/dev/null
  t_local=$(echo "$(now) - $t0" | bc -l)
fi

report() {  # $1 backend, $2 runs, $3 seconds
  awk -v b="$1" -v n="$2" -v t="$3" -v c="$cores" -v nl="$loop" -v tl="$t_loop" 'BEGIN {
    single = nl / tl; rate = n / t; ideal = c * single
    overhead = t * c / n - tl / nl
    printf "%-6s %5d runs in %7.1f s: %.3f runs/s; ideal %d x %.3f = %.3f runs/s; efficiency %.1f %%; " \
           "overhead per run %+.3f s (%+.1f %% of a %.3f s run)\n",
           b, n, t, rate, c, single, ideal, 100 * rate / ideal, overhead, 100 * overhead / (tl / nl), tl / nl }'
}
t_after=$(loop_once)
t_loop=$(echo "($t_before + $t_after) / 2" | bc -l)
printf 'single-run loop: %d runs in %.1f s before, %.1f s after\n' "$loop" "$t_before" "$t_after"
awk -v c="$cores" -v n="$loop" -v tl="$t_loop" -v tp="$t_par" -v t1="$t_one" 'BEGIN {
  printf "%d plain loops at once: %d runs in %.1f s: %.3f runs/s = %.1f %% of %d x the single rate (the hardware'"'"'s scaling)\n",
         c, c * n, tp, c * n / tp, 100 * (c * n / tp) / (c * n / tl), c
  printf "sweep -j 1:   %d runs in %.1f s: overhead per run %+.3f s (%+.1f %% of a run)\n", n, t1, (t1 - tl) / n, 100 * (t1 - tl) / tl }'
[[ $runs == 0 ]] || report local "$runs" "$t_local"

if [[ $slurm_runs != 0 ]]; then
  cluster="$tmp/slurm"
  chmod a+x "$tmp"  # munged wants every directory above its socket searchable
  if ! conf=$(tests/sweep/slurm_cluster.sh start "$cluster" 2>"$tmp/slurm_start.log"); then
    cat "$tmp/slurm_start.log" >&2
    exit 1
  fi
  eval "$conf"
  trap 'tests/sweep/slurm_cluster.sh stop "$cluster" 2>/dev/null; rm -rf "$tmp"' EXIT
  sweep_file "$slurm_runs" >"$tmp/slurm.yaml"
  "$bin" sweep plan "$tmp/slurm.yaml" --out "$tmp/slurm_sweep" >/dev/null
  t0=$(now)
  "$bin" sweep run "$tmp/slurm_sweep" --backend slurm --no-gather-job --no-progress --mem-per-cpu 500M \
    ${MIXSIM_BENCH_RUNS_PER_TASK:+--runs-per-task $MIXSIM_BENCH_RUNS_PER_TASK} | grep -o 'as .* each)'
  t_slurm=$(echo "$(now) - $t0" | bc -l)
  t_before=$t_after
  t_after=$(loop_once)
  t_loop=$(echo "($t_before + $t_after) / 2" | bc -l)
  printf 'single-run loop: %d runs in %.1f s before, %.1f s after\n' "$loop" "$t_before" "$t_after"
  report slurm "$slurm_runs" "$t_slurm"
fi
