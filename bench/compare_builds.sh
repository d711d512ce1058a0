#!/usr/bin/env bash
# Runs the three loop benchmarks of two Release builds alternately (old, new, old, new, ...)
# and prints one line of figures per run; docs/performance.md takes the medians.
# Usage: bench/compare_builds.sh OLD_REPO_ROOT NEW_REPO_ROOT [RUNS]  (each root has build/release/bin)
old=$1; new=$2; runs=${3:-5}
for i in $(seq 1 $runs); do
  for side in old new; do
    root=$([[ $side == old ]] && echo $old || echo $new)
    cd $root
    m=$(build/release/bin/mpc_bench --cases=paper 2>&1 | awk -F'|' '/^\| 6 \| 2 /{gsub(/ /,"",$5); gsub(/ /,"",$9); print "mean_ms="$5" cpu_ms="$9}')
    g=$(build/release/bin/gp_mpc_bench 2>&1 | awk -F'|' '/^\| nominal_mpc/{gsub(/ /,"",$3); gsub(/ /,"",$8); n="nom="$3" nomcpu="$8} /^\| gp_mpc/{gsub(/ /,"",$3); gsub(/ /,"",$8); print n" gp="$3" gpcpu="$8}')
    b=$(build/release/bin/bullet_bench 2>&1 | awk '/^emergency_braking/{print "eb_rtf="$11" eb_phys="$14} /^test_track/{print "tt_rtf="$11}' | tr '\n' ' ')
    echo "$i $side mpc_bench[$m] gp_mpc_bench[$g] bullet_bench[$b]"
  done
done
