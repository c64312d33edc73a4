# Shared by the benchmark scripts (sourced): Snakemake targets run in a fresh working directory
# from a built engine, timed. Defines root, tmp, cores, now, elapsed, snake, record.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp" "$tmp.log"' EXIT
cores=$(nproc)
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN{printf "%.1f", b-a}'; }
# targets first: --quiet takes optional words after it
snake() {
  "$root/.venv/bin/snakemake" "$@" --snakefile "$root/Snakefile" --directory "$tmp" \
    --configfile "$root/config/config.yaml" --cores "$cores" --quiet all > "$tmp.log" 2>&1 || { cat "$tmp.log"; exit 1; }
}
# record NAME JSON: results/bench/NAME.json
record() { mkdir -p "$root/results/bench"; echo "$2" > "$root/results/bench/$1.json"; }
