#!/usr/bin/env bash
# The nylon-bed stage from a built engine, from nothing (a fresh Snakemake working directory):
#  1. the sweep behind Figs 4.9 and 4.10 (3 beds settled + 72 impacts);  target <= 3 min
#  2. then every other figure of the stage (sequences, Figs 4.7, G.1, 4.8, 4.12, tables); total <= 5 min
#   bash bench/bed_figures.sh  -> results/bench/bed_figures.json
source "$(dirname "$0")/common.sh"
t0=$(now)
snake results/figures/fig4_9_velocity_ratio_9_layers.png results/figures/fig4_10_velocity_ratio_7_5_layers.png
t1=$(now)
snake results/tables/velocity_ratio_vs_thesis.csv results/tables/regions.csv \
  results/figures/fig4_8_velocity_vectors.png results/figures/fig4_12_regions.png \
  results/figures/bed_positions_case1.gif results/figures/bed_positions_case3.gif
t2=$(now)
n=$(find "$tmp/results/impacts" -name summary.json | wc -l)
sweep=$(elapsed "$t0" "$t1")
total=$(elapsed "$t0" "$t2")
record bed_figures "{\"sweep_seconds\": $sweep, \"impacts\": $n, \"all_bed_figures_seconds\": $total, \"cores\": $cores, \"targets_seconds\": [180, 300]}"
echo "nylon bed: sweep of $n impacts (Figs 4.9, 4.10) in ${sweep} s (target <= 180 s); all bed figures in ${total} s (target <= 300 s) on $cores cores"
