#!/usr/bin/env bash
# Every benchmark of the project; results in results/bench/*.json (bench/README.md quotes them).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/bench/engine_build.sh"
bash "$root/bench/single_collision_figures.sh"
bash "$root/bench/bed_figures.sh"
bash "$root/bench/steel_bed_bottom.sh"
bash "$root/bench/law_comparison.sh"
bash "$root/bench/workflow.sh"
bash "$root/bench/ledger.sh"
"$root/.venv/bin/python" "$root/bench/scale.py"
"$root/.venv/bin/python" "$root/bench/time_per_step.py"
.venv/bin/python "$root/bench/launch_stress.py"
