#!/usr/bin/env bash
# The whole workflow from a built engine, as a new user runs it, then analysed again:
#  1. every figure from nothing (what `make figures` runs: the workflow, then its report);  target <= 5 min
#  2. every run of it re-analysed from its dumps (all summaries; no simulation);           target <= 60 s
#  3. the same and every figure after it (what editing an analysis module costs);
#  4. the size of the results tree it leaves.
#   bash bench/workflow.sh  -> results/bench/workflow.json
source "$(dirname "$0")/common.sh"
analyses="collision settle_bed impact sequence study_friction_impact"
# re-analysis in two passes: with --until, Snakemake drops the jobs downstream of an --until rule,
# and the impacts' analyses read the settled beds' summaries ("Out of jobs ready", snakemake#823)
first="collision settle_bed"
second="impact sequence study_friction_impact"
t0=$(now)
snake
t1=$(now)
"$root/.venv/bin/snakemake" --snakefile "$root/Snakefile" --directory "$tmp" --configfile "$root/config/config.yaml" \
  --cores "$cores" --report "$tmp/results/report.html" > "$tmp.log" 2>&1 || { cat "$tmp.log"; exit 1; }
t2=$(now)
jobs=$(find "$tmp/results" -name run.json | wc -l)
summaries=$(find "$tmp/results" -path '*/run' -prune -o -name summary.json -print | wc -l)
size=$(du -sb "$tmp/results" | cut -f1)
dumps=$(find "$tmp/results" -name 'dump.*' -printf '%s\n' | awk '{s += $1} END {print s + 0}')
stamps() { find "$tmp/results" -name run.json -printf '%p %T@\n' | sort | md5sum; }
before=$(stamps)
t3=$(now)
snake --forcerun $first --until $first
snake --forcerun $second --until $second
t4=$(now)
snake --forcerun $analyses
t5=$(now)
[ "$(stamps)" = "$before" ] && rerun=false || rerun=true
cold=$(elapsed "$t0" "$t2")
workflow=$(elapsed "$t0" "$t1")
report=$(elapsed "$t1" "$t2")
reanalyse=$(elapsed "$t3" "$t4")
refigures=$(elapsed "$t4" "$t5")
record workflow "{\"cold_seconds\": $cold, \"workflow_seconds\": $workflow, \"report_seconds\": $report, \"simulations\": $jobs, \"summaries\": $summaries, \"reanalyse_seconds\": $reanalyse, \"reanalyse_and_figures_seconds\": $(elapsed "$t3" "$t5"), \"simulations_rerun_by_reanalysis\": $rerun, \"results_bytes\": $size, \"dump_bytes\": $dumps, \"cores\": $cores, \"targets_seconds\": {\"cold\": 300, \"reanalyse\": 60}}"
echo "every figure from a built engine: ${cold} s (workflow ${workflow} s + report ${report} s; target <= 300 s), $jobs simulations"
echo "re-analysing all $summaries summaries from their dumps: ${reanalyse} s (target <= 60 s); with every figure after it: $(elapsed "$t3" "$t5") s"
echo "results tree: $((size / 1000000)) MB, of it dumps (gzipped) $((dumps / 1000000)) MB, on $cores cores"
# BENCH_KEEP=<dir>: keep the results tree there (to compare it with another one: bench/compare_results.py)
if [ -n "${BENCH_KEEP:-}" ]; then rm -rf "$BENCH_KEEP"; cp -a "$tmp/results" "$BENCH_KEEP"; fi
