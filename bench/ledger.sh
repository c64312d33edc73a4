#!/usr/bin/env bash
# The whole gap ledger from nothing, from a built engine: every entry's beds and impacts,
# the runs it shares with the pipeline included, then its tables and figure.   target <= 30 min
#   bash bench/ledger.sh  -> results/bench/ledger.json
# Through the SLURM profile (a running cluster: SLURM_CONF set, e.g. the local one of
# profiles/slurm/local_cluster.sh start), every simulation an sbatch job:
#   BENCH_ARGS="--profile profiles/slurm --slurm-no-account --default-resources slurm_partition=local -j 4" \
#     bash bench/ledger.sh
source "$(dirname "$0")/common.sh"
read -r -a extra <<< "${BENCH_ARGS:-}"
for i in "${!extra[@]}"; do if [ -e "$root/${extra[$i]}" ]; then extra[$i]="$root/${extra[$i]}"; fi; done
t0=$(now)
"$root/.venv/bin/snakemake" results/tables/ledger.csv "${extra[@]}" --snakefile "$root/Snakefile" \
  --directory "$tmp" --configfile "$root/config/config.yaml" --cores "$cores" > "$tmp.log" 2>&1 || { tail -50 "$tmp.log"; exit 1; }
t1=$(now)
runs=$(find "$tmp/results" -name run.json | wc -l)
impacts=$(find "$tmp/results/ledger" -path '*/impacts/*' -name summary.json | wc -l)
record ledger "{\"seconds\": $(elapsed "$t0" "$t1"), \"simulations\": $runs, \"ledger_impacts\": $impacts, \"arguments\": \"${BENCH_ARGS:-}\", \"cores\": $cores, \"target_seconds\": 1800}"
echo "the whole gap ledger: $(elapsed "$t0" "$t1") s ($runs simulations, $impacts ledger impacts; target <= 1800 s) on $cores cores"
