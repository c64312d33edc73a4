#!/usr/bin/env bash
# The steel bed and the bottom (thesis 3.2.3, 4.2.3) from a built engine, from nothing (a fresh
# Snakemake working directory): Fig 4.11 and its table (both laws), Fig 3.18d (bare bottom) and
# the compliant-bottom sweep. Target: <= 2 min on 2 cores.
#   bash bench/steel_bed_bottom.sh  -> results/bench/steel_bed_bottom.json
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp" "$tmp.log"' EXIT
cores=$(nproc)
t0=$(date +%s.%N)
# targets first: --quiet takes optional words after it
"$root/.venv/bin/snakemake" results/figures/fig4_11_steel_bed.png results/figures/fig3_18d_bare_bottom.png \
  results/figures/compliant_bottom.png --snakefile "$root/Snakefile" --directory "$tmp" \
  --configfile "$root/config/config.yaml" --cores "$cores" --quiet all > "$tmp.log" 2>&1 || { cat "$tmp.log"; exit 1; }
t1=$(date +%s.%N)
secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.1f", b-a}')
mkdir -p "$root/results/bench"
printf '{"seconds": %s, "cores": %d, "target_seconds": 120}\n' "$secs" "$cores" > "$root/results/bench/steel_bed_bottom.json"
echo "steel bed and bottom: ${secs} s on $cores cores (target <= 120 s)"
