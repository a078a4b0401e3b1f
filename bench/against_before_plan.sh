#!/bin/bash
# Issue 10's gpu target, measured as the issue words it: each mode at 1600x900 against the code
# before the frame plan (c1dd99e, "today" when the issue was filed), on the ogre, the cube and the
# multi-object scene. Builds c1dd99e's bench_gpu in a worktree (adding the multi-object scene to it,
# which it did not have), then alternates that binary and this checkout's bench_leave_out ROUNDS
# times, so the host's noise falls on both alike, and prints medians: before / --full / plan.
#   ./scripts/build release && bench/against_before_plan.sh [ROUNDS=5] [WORKTREE=/tmp/before-plan]
set -euo pipefail
rounds=${1:-5}
old=${2:-/tmp/before-plan}
here=$(pwd)
# The old binary finds the shared meshes (the ogre) only beside its worktree, or here.
if [ -z "${RASTER_SHARED_ASSETS:-}" ] && [ -d "$here/../shared/assets" ]; then
  export RASTER_SHARED_ASSETS="$(cd "$here/../shared/assets" && pwd)"
fi
if [ ! -x "$old/build/release/bench/bench_gpu" ]; then
  [ -d "$old" ] || git worktree add -f "$old" c1dd99e
  python3 - "$old/bench/bench_gpu.cpp" <<'EOF'
import sys
p = sys.argv[1]
s = open(p).read()
if "multi()" not in s:
    s = s.replace("// Stiff cases", """const ro::LoadedScene& multi() {
  static const ro::LoadedScene scene = [] {
    ro::Scene s = ro::load_scene_file(ro::multi_object_scene_path());
    s.width = 1600, s.height = 900;
    return ro::load_scene(s);
  }();
  return scene;
}

// Stiff cases""", 1)
    s = s.replace('{"cube", [] { return &cube(); }}};', '{"cube", [] { return &cube(); }}, {"multi", [] { return &multi(); }}};', 1)
    open(p, "w").write(s)
EOF
  (cd "$old" && cmake --preset release >/dev/null && cmake --build build/release --target bench_gpu)
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in $(seq "$rounds"); do
  run_old() { "$old/build/release/bench/bench_gpu" --benchmark_filter='^(ogre|cube|multi)_1600x900/gpu/' --benchmark_min_time=0.2 --benchmark_min_warmup_time=0.1 \
                --benchmark_out="$out/before_$r.json" --benchmark_out_format=json >/dev/null; }
  run_new() { "$here/build/release/bench/bench_leave_out" --benchmark_filter='^gpu/[0-2]/0/[0-7]/[01]$' --benchmark_min_time=0.2 --benchmark_min_warmup_time=0.1 \
                --benchmark_out="$out/now_$r.json" --benchmark_out_format=json >/dev/null; }
  if [ $((r % 2)) = 1 ]; then run_old; run_new; else run_new; run_old; fi
done
python3 - "$out" <<'EOF'
import collections, glob, json, statistics, sys
modes = ["wireframe", "depth", "faceted", "smooth", "texture", "texture-faceted", "texture-smooth", "multi-object"]
scenes = ["ogre", "cube", "multi"]
before, now = collections.defaultdict(list), collections.defaultdict(list)
for f in glob.glob(sys.argv[1] + "/before_*.json"):
    for b in json.load(open(f))["benchmarks"]:
        scene, _, mode = b["name"].split("/")[:3]
        before[(scene.split("_")[0], mode)].append(b["real_time"])
for f in glob.glob(sys.argv[1] + "/now_*.json"):
    for b in json.load(open(f))["benchmarks"]:
        _, scene, _, mode, full = b["name"].split("/")[:5]
        now[(scenes[int(scene)], modes[int(mode)], int(full))].append(b["real_time"])
print("| mode | " + " | ".join(f"gpu {s} 1600x900: before / --full / plan (before/plan)" for s in scenes) + " |")
print("|---|---|---|---|")
met = 0
for m in modes:
    cells = []
    for s in scenes:
        a, full, plan = statistics.median(before[(s, m)]), statistics.median(now[(s, m, 1)]), statistics.median(now[(s, m, 0)])
        met += a / plan >= 3
        cells.append(f"{a:.1f} / {full:.1f} / {plan:.1f} ({a / plan:.2f}x)")
    print(f"| {m} | " + " | ".join(cells) + " |")
print(f"3x met in {met} of {len(modes) * len(scenes)} cells")
EOF
