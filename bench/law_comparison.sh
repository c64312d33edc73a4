#!/usr/bin/env bash
# The whole contact-law comparison from a built engine, from nothing (a fresh Snakemake working
# directory): calibrations, restitution sweeps, the four laws on the three nylon beds, the steel bed,
# the 8 ms snapshots and law_comparison.csv. Target: <= 10 min on 2 cores.
#   bash bench/law_comparison.sh  -> results/bench/law_comparison.json
source "$(dirname "$0")/common.sh"
t0=$(now)
snake results/tables/law_comparison.csv results/figures/laws_{restitution,velocity_ratio,steel_bed,bed_8ms}.png
secs=$(elapsed "$t0" "$(now)")
n=$(find "$tmp/results" -name summary.json | wc -l)
record law_comparison "{\"seconds\": $secs, \"runs\": $n, \"cores\": $cores, \"target_seconds\": 600}"
echo "law comparison: $n runs in ${secs} s on $cores cores (target <= 600 s)"
