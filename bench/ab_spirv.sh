#!/bin/bash
# A/B of a shader-only change: one bench_leave_out binary, two folders of compiled SPIR-V
# (RASTER_SPIRV_DIR), the runs alternating so the host's noise falls on both alike. Prints, per
# benchmark and folder, the frame's ms (min and median) and each stage's device ms (median).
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
    RASTER_SPIRV_DIR=$dir "$bench" --benchmark_filter="$filter" --benchmark_min_time=0.15 --benchmark_min_warmup_time=0.1 --benchmark_format=json 2>/dev/null |
      python3 -c '
import json, sys
for b in json.load(sys.stdin)["benchmarks"]:
    stages = ",".join(f"{k}={b[k]}" for k in ("vertex", "setup", "binning", "raster", "resolve") if k in b)
    print(sys.argv[1], b["name"], b["real_time"], stages or "-")' "$dir" >>"$raw"
  done
done
python3 - "$raw" <<'EOF'
import collections, statistics, sys
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    folder, name, total, stages = line.split()
    st = dict((k, float(v)) for k, v in (kv.split("=") for kv in stages.split(","))) if stages != "-" else {}
    runs[(name, folder)].append((float(total), st))
for (name, folder), v in sorted(runs.items()):
    frames = [r[0] for r in v]
    stage_text = " ".join(f"{k} {statistics.median(r[1][k] for r in v):.2f}" for k in v[0][1])
    print(f"{name} {folder}: frame min {min(frames):.1f} median {statistics.median(frames):.1f} ms | {stage_text}")
EOF
