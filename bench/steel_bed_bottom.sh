#!/usr/bin/env bash
# The steel bed and the bottom (thesis 3.2.3, 4.2.3) from a built engine, from nothing (a fresh
# Snakemake working directory): Fig 4.11 and its table (every law), Fig 3.18d (bare bottom) and the
# compliant-bottom sweep. Target: <= 2 min on 2 cores.
#   bash bench/steel_bed_bottom.sh  -> results/bench/steel_bed_bottom.json
source "$(dirname "$0")/common.sh"
t0=$(now)
snake results/figures/fig4_11_steel_bed.png results/figures/fig3_18d_bare_bottom.png results/figures/compliant_bottom.png
secs=$(elapsed "$t0" "$(now)")
record steel_bed_bottom "{\"seconds\": $secs, \"cores\": $cores, \"target_seconds\": 120}"
echo "steel bed and bottom: ${secs} s on $cores cores (target <= 120 s)"
