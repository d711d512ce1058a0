#!/usr/bin/env bash
# Measures how far the CPU's optional instruction paths move mixsim's results: every case
# below is run natively and under scripts/generic-cpu.sh, and the two runs are compared
# with `mixsim diff --report`. Prints, per unit (the field's name suffix), the largest
# difference over all cases and where it happened, then how many pairs were byte-identical,
# within the contract, or beyond it. docs/reliability.md ("Reproducibility") has the table
# this made. Usage:
#   tools/repro/measure_cpu_paths.sh [BUILD_DIR (build/release)] [SAMPLED_HUMANS (100)]
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build=${1:-build/release}
humans=${2:-100}
mixsim=$build/bin/mixsim
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

cases=()
for w in worlds/*.yaml worlds/paper/*.yaml; do
  for c in nominal_mpc gp_mpc acc; do cases+=("$w|controller.name=$c"); done
done
for w in worlds/emergency_braking.yaml worlds/wltp.yaml; do
  for c in nominal_mpc gp_mpc; do cases+=("$w|controller.name=$c|plant.type=bullet"); done
done
human='hv.driver={type: idm, model: ../models/human_hitl.yaml, profile: sample, mode: sample}'
for ((s = 1; s <= humans; s++)); do
  for c in nominal_mpc gp_mpc; do cases+=("worlds/emergency_braking.yaml|controller.name=$c|$human|seed=$s"); done
done

identical=0 within=0 beyond=0
: > "$out/report.txt"
for i in "${!cases[@]}"; do
  IFS='|' read -r -a parts <<< "${cases[$i]}"
  args=(run "${parts[0]}" --quiet)
  for o in "${parts[@]:1}"; do args+=(--set "$o"); done
  "$mixsim" "${args[@]}" --out "$out/$i.n" > /dev/null 2>&1
  scripts/generic-cpu.sh "$mixsim" "${args[@]}" --out "$out/$i.g" > /dev/null 2>&1
  if "$mixsim" diff "$out/$i.g" "$out/$i.n" --report > "$out/$i.txt" 2>&1; then
    if grep -q 'byte for byte' "$out/$i.txt"; then identical=$((identical + 1)); else within=$((within + 1)); fi
  else
    beyond=$((beyond + 1))
    echo "beyond the contract: ${cases[$i]}: $(grep -v ' differ beyond' "$out/$i.txt" | tail -1)"
  fi
  grep -v ' agree \| differ beyond' "$out/$i.txt" | sed "s/\$/ | ${cases[$i]//\//\\/}/" >> "$out/report.txt"
  rm -rf "$out/$i.n" "$out/$i.g"
done
echo "unit | largest |difference| | tolerance | field, where | case"
awk '{
  json = ($1 == "metrics.json:"); name = json ? $2 : $1; d = json ? $3 : $2
  base = name; sub(/\..*/, "", base)   # min_ttc_s.av2_hv: the unit of min_ttc_s
  n = split(base, p, "_"); unit = (n > 1) ? p[n] : base
  if (base ~ /_m_s$/) unit = "m_s"
  if (!(unit in best) || d + 0 > best[unit] + 0) { best[unit] = d; line[unit] = $0 }
} END { for (u in best) print u " | " best[u] " | " line[u] }' "$out/report.txt" | sort
echo "pairs: ${#cases[@]}; byte-identical $identical, within the contract $within, beyond it $beyond"
