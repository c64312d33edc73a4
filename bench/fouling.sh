#!/usr/bin/env bash
# The fouling study's speed, from a built engine, each in a fresh working directory:
#   1. the regime map from nothing (pour and settle the bed, 3 batches x speeds x ensemble impacts,
#      each classified): results/fouling/main/outcomes.csv                    target <= 60 min
#   2. the quick map (config/fouling_quick.yaml)                              target <= 5 min
#   and, from the map's run records, one impact: particles, steps, seconds.
#   bash bench/fouling.sh [quick]  -> results/bench/fouling.json (fouling_quick.json; *_slurm.json through SLURM)
# Through the SLURM profile (a running cluster: SLURM_CONF set, e.g. the local one of
# profiles/slurm/local_cluster.sh start), every simulation an sbatch job:
#   BENCH_ARGS="--profile profiles/slurm --slurm-no-account --default-resources slurm_partition=local -j 8 \
#     --seconds-between-status-checks 2" bash bench/fouling.sh quick
# (8 jobs queued keep the 2 cores busy while Snakemake notices finished ones; on a shared cluster keep
# the default 10 s between status checks)
source "$(dirname "$0")/common.sh"
read -r -a extra <<< "${BENCH_ARGS:-}"
for i in "${!extra[@]}"; do if [ -e "$root/${extra[$i]}" ]; then extra[$i]="$root/${extra[$i]}"; fi; done
name=fouling; configs=("$root/config/config.yaml"); target=3600
if [ "${1:-}" = quick ]; then name=fouling_quick; configs+=("$root/config/fouling_quick.yaml"); target=300; fi
case "${BENCH_ARGS:-}" in *slurm*) name=${name}_slurm ;; esac
t0=$(now)
"$root/.venv/bin/snakemake" results/fouling/main/outcomes.csv "${extra[@]}" --snakefile "$root/Snakefile" \
  --directory "$tmp" --configfile "${configs[@]}" --cores "$cores" > "$tmp.log" 2>&1 || { tail -50 "$tmp.log"; exit 1; }
t1=$(now)
impacts=$(find "$tmp/results/fouling/main/impacts" -name summary.json | wc -l)
one=$("$root/.venv/bin/python" - "$tmp/results/fouling/main" <<'PY'
import gzip, json, re, statistics, sys
from pathlib import Path
root = Path(sys.argv[1])
def loop_seconds(run):
    log = run / "log.liggghts"
    text = log.read_text() if log.exists() else gzip.open(str(log) + ".gz", "rt").read()
    return sum(float(x) for x in re.findall(r"Loop time of ([0-9.eE+-]+)", text))
runs = sorted(root.glob("impacts/*/*/*/*/run"))
secs = [loop_seconds(r) for r in runs]
steps = [round(json.loads((r.parent / "summary.json").read_text())["t_end_s"]
               / json.loads((r.parent / "summary.json").read_text())["dt_s"]) for r in runs]
bed = json.loads(next(root.glob("beds/*/summary.json")).read_text())
print(json.dumps({"particles": bed["particles"] + 1, "median_steps": int(statistics.median(steps)),
                  "median_engine_seconds": round(statistics.median(secs), 2),
                  "max_engine_seconds": round(max(secs), 2)}))
PY
)
record "$name" "{\"seconds\": $(elapsed "$t0" "$t1"), \"impacts\": $impacts, \"one_impact\": $one, \"arguments\": \"${BENCH_ARGS:-}\", \"cores\": $cores, \"target_seconds\": $target}"
echo "$name: $(elapsed "$t0" "$t1") s for $impacts impacts (target <= $target s) on $cores cores; one impact: $one"
