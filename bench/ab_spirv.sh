#!/bin/bash
# A/B of a shader-only change: one bench_leave_out binary, two folders of compiled SPIR-V
# (RASTER_SPIRV_DIR), the runs alternating so the host's noise falls on both alike. Prints, per
# benchmark and folder, the frame's ms and the resolve's and raster's device ms (min and median).
#   cp -r build/release/gpu/spirv /tmp/spv-before   # then change a shader and build
#   bench/ab_spirv.sh '^gpu/[12]/0/(3|6)/0$' 8 /tmp/spv-before build/release/gpu/spirv
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: $0 BENCHMARK_FILTER ROUNDS SPIRV_DIR_A SPIRV_DIR_B [...]" >&2
  exit 2
fi
filter=$1 rounds=$2
shift 2
bench=${BENCH:-build/release/bench/bench_leave_out}
raw=$(mktemp)
trap 'rm -f "$raw"' EXIT
for _ in $(seq "$rounds"); do
  for dir in "$@"; do
    RASTER_SPIRV_DIR=$dir "$bench" --benchmark_filter="$filter" --benchmark_min_time=0.15 --benchmark_format=json 2>/dev/null |
      python3 -c '
import json, sys
for b in json.load(sys.stdin)["benchmarks"]:
    print(sys.argv[1], b["name"], b["real_time"], b.get("resolve", 0), b.get("raster", 0))' "$dir" >>"$raw"
  done
done
python3 - "$raw" <<'EOF'
import collections, statistics, sys
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    folder, name, total, resolve, raster = line.split()
    runs[(name, folder)].append((float(total), float(resolve), float(raster)))
for (name, folder), v in sorted(runs.items()):
    col = lambda i: [r[i] for r in v]
    print(f"{name} {folder}: frame min {min(col(0)):.1f} median {statistics.median(col(0)):.1f} ms | "
          f"resolve min {min(col(1)):.1f} median {statistics.median(col(1)):.1f} | raster median {statistics.median(col(2)):.1f}")
EOF
