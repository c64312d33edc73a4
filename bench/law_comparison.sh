#!/usr/bin/env bash
# The whole contact-law comparison from a built engine, from nothing (a fresh Snakemake working
# directory): calibrations, restitution sweeps, the four laws on the three nylon beds, the steel bed,
# the 8 ms snapshots and law_comparison.csv. Target: <= 10 min on 2 cores.
#   bash bench/law_comparison.sh  -> results/bench/law_comparison.json
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp" "$tmp.log"' EXIT
cores=$(nproc)
t0=$(date +%s.%N)
# targets first: --quiet takes optional words after it
"$root/.venv/bin/snakemake" results/tables/law_comparison.csv results/figures/laws_restitution.png \
  results/figures/laws_velocity_ratio.png results/figures/laws_steel_bed.png results/figures/laws_bed_8ms.png \
  --snakefile "$root/Snakefile" --directory "$tmp" --configfile "$root/config/config.yaml" --cores "$cores" \
  --quiet all > "$tmp.log" 2>&1 || { cat "$tmp.log"; exit 1; }
t1=$(date +%s.%N)
secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.1f", b-a}')
n=$(find "$tmp/results" -name summary.json | wc -l)
mkdir -p "$root/results/bench"
printf '{"seconds": %s, "runs": %d, "cores": %d, "target_seconds": 600}\n' "$secs" "$n" "$cores" \
  > "$root/results/bench/law_comparison.json"
echo "law comparison: $n runs in ${secs} s on $cores cores (target <= 600 s)"
