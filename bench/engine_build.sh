#!/usr/bin/env bash
# Cold engine build on this machine: fetch Debian's source package, patch, compile,
# into an empty temporary cache (the real cache is untouched). Target: <= 5 min on 2 cores.
#   bash bench/engine_build.sh      -> results/bench/engine_build.json
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# a throw-away clone target for build/bin, so the working tree's link is not touched
git -C "$root" archive HEAD custom_contact | tar -x -C "$tmp"
t0=$(date +%s.%N)
BED_IMPACT_CACHE="$tmp/cache" bash "$tmp/custom_contact/build_engine.sh"
t1=$(date +%s.%N)
secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.1f", b-a}')
mkdir -p "$root/results/bench"
printf '{"cold_build_seconds": %.1f, "cores": %d, "target_seconds": 300}\n' "$secs" "$(nproc)" \
  > "$root/results/bench/engine_build.json"
echo "cold engine build: ${secs} s on $(nproc) cores (target <= 300 s)"
