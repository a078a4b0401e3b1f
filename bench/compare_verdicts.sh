#!/usr/bin/env bash
# What the verdicts cost (docs/benchmarks.md, "Verdicts"): `raster compare` over a scene set with
# its verdicts and with `--rules none`, alternated ROUNDS times in one run, each pair of backends
# (cpu,gpu under the contract; cpu,vk-raster under the Vulkan rules). Prints every wall time and
# the minima's ratio; the target is at most 1.5x. Not a test: nothing asserts a time.
#   bench/compare_verdicts.sh [RASTER] [SET] [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
raster="${1:-build/release/app/raster}"
set_file="${2:-assets/scenes/sets/ci.json}"
rounds="${3:-3}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
seconds() {  # wall seconds of one compare; its exit status 0 or 1 (a case over) is not an error here
  local start end
  start=$(date +%s%N)
  "$raster" compare --set "$set_file" "$@" --out "$out/report" > "$out/log" 2>&1 || [[ $? -eq 1 ]]
  end=$(date +%s%N)
  awk -v ns=$((end - start)) 'BEGIN { printf "%.2f", ns / 1e9 }'
}
for backends in cpu,gpu cpu,vk-raster; do
  with=() without=()
  seconds --backends "$backends" > /dev/null  # warm: the shader cache, the files
  for ((r = 0; r < rounds; ++r)); do
    with+=("$(seconds --backends "$backends")")
    without+=("$(seconds --backends "$backends" --rules none)")
  done
  min_with=$(printf '%s\n' "${with[@]}" | sort -g | head -1)
  min_without=$(printf '%s\n' "${without[@]}" | sort -g | head -1)
  echo "$backends: with verdicts ${with[*]} s; --rules none ${without[*]} s; minima $min_with / $min_without = $(awk -v a="$min_with" -v b="$min_without" 'BEGIN { printf "%.2f", a / b }')x"
done
