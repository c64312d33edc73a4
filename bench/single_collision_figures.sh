#!/usr/bin/env bash
# All single-collision figures (Figs 4.1, 4.4, 4.5, restitution) from a built engine, from nothing
# (a fresh Snakemake working directory). Target: <= 1 min on 2 cores.
#   bash bench/single_collision_figures.sh  -> results/bench/single_collision_figures.json
source "$(dirname "$0")/common.sh"
t0=$(now)
snake results/figures/{fig4_1_contact_time,fig4_4_force_overlap,fig4_5_energies,restitution_vs_speed}.png
secs=$(elapsed "$t0" "$(now)")
n=$(find "$tmp/results/collisions" -name summary.json | wc -l)
record single_collision_figures "{\"seconds\": $secs, \"collisions\": $n, \"cores\": $cores, \"target_seconds\": 60}"
echo "single-collision figures: $n collisions + 4 figures in ${secs} s on $cores cores (target <= 60 s)"
