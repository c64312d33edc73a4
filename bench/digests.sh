#!/usr/bin/env bash
# The digests that show a refactor changed no result: every result of `make figures` and of the quick
# fouling map, and the job list of `make -n studies`, for the checkout CHECKOUT, into OUT.
#
#   bash bench/digests.sh CHECKOUT OUT          # about 6 minutes on 2 cores (from nothing)
#   .venv/bin/python tools/digest.py --compare OLD/figures.json NEW/figures.json
#   .venv/bin/python tools/digest.py --compare OLD/quick.json NEW/quick.json
#   diff OLD/studies_jobs.txt NEW/studies_jobs.txt
#
# CHECKOUT is a clone or a worktree of the version to digest; its build/ may be a link to a built
# engine (the engine is not what a refactor changes). The runs go to OUT/figures and OUT/quick, each a
# working directory of its own (--directory), so that the two checkouts' results can stand side by side.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
checkout="$(cd "$1" && pwd)"
out="$(mkdir -p "$2" && cd "$2" && pwd)"
cores="${CORES:-$(nproc)}"
snake=("$here/.venv/bin/snakemake" --snakefile "$checkout/Snakefile" --cores "$cores")
py="$here/.venv/bin/python"
# the checkout's own package, before any installed one
export PYTHONPATH="$checkout${PYTHONPATH:+:$PYTHONPATH}"

"${snake[@]}" --directory "$out/figures" all --quiet rules
"${snake[@]}" --directory "$out/quick" results/fouling/main/outcomes.csv --quiet rules \
  --configfile "$checkout/config/fouling_quick.yaml"
"$py" "$here/tools/digest.py" "$out/figures/results" --source "$checkout" > "$out/figures.json"
"$py" "$here/tools/digest.py" "$out/quick/results" --source "$checkout" > "$out/quick.json"
# the job list of `make -n studies` on an empty tree: every output file with the rule that makes it
mkdir -p "$out/empty"
"${snake[@]}" --directory "$out/empty" studies --detailed-summary 2>/dev/null |
  awk -F'\t' 'NR > 1 {print $1 "\t" $3}' | sed "s|$checkout|<source>|g" | sort > "$out/studies_jobs.txt"
wc -l "$out/studies_jobs.txt"
echo "digests in $out: figures.json ($(grep -c '": "' "$out/figures.json") files), quick.json ($(grep -c '": "' "$out/quick.json") files), studies_jobs.txt"
