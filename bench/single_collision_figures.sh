#!/usr/bin/env bash
# All single-collision figures (Figs 4.1, 4.4, 4.5, restitution) from a built engine,
# from nothing: a fresh Snakemake working directory. Target: <= 1 min on 2 cores.
#   bash bench/single_collision_figures.sh  -> results/bench/single_collision_figures.json
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cores=$(nproc)
t0=$(date +%s.%N)
figs=(fig4_1_contact_time.png fig4_4_force_overlap.png fig4_5_energies.png restitution_vs_speed.png)
# targets first: --quiet takes optional words after it
"$root/.venv/bin/snakemake" "${figs[@]/#/results/figures/}" --snakefile "$root/Snakefile" --directory "$tmp" \
  --configfile "$root/config/config.yaml" --cores "$cores" --quiet all > "$tmp.log" 2>&1 || { cat "$tmp.log"; exit 1; }
t1=$(date +%s.%N)
n=$(find "$tmp/results/collisions" -name summary.json | wc -l)
secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.1f", b-a}')
mkdir -p "$root/results/bench"
printf '{"seconds": %.1f, "collisions": %d, "cores": %d, "target_seconds": 60}\n' "$secs" "$n" "$cores" \
  > "$root/results/bench/single_collision_figures.json"
echo "single-collision figures: $n collisions + 4 figures in ${secs} s on $cores cores (target <= 60 s)"
rm -f "$tmp.log"
