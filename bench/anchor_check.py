#!/usr/bin/env python3
"""raster bench's llvmpipe anchor (gl-raster --time) beside the plain OpenGL program that
DEVELOPERS.md names (../shared/anchors/llvmpipe_gl_bench.py), in one run: the ogre at 1600x900
and 3840x2160, depth, smooth, texture and texture-smooth, LP_NUM_THREADS 1 and 2, each by its
minimum frame. Prints a table of anchor / plain program per cell; the target (issue 41) is at
most 1.15x in every cell. A benchmark, not a test: nothing asserts a time.

    bench/anchor_check.py [RASTER] [FRAMES] [ROUNDS]     (default build/release/app/raster, 9 frames, 3 rounds)

The plain program needs moderngl, numpy and pillow: a venv is made under build/anchor-venv on
first use (pip, from PyPI). The two run alternately, ROUNDS times for each size and thread count,
and each cell keeps the minimum over every round's frames, so both see the same machine (whose
speed moves by up to 2x between minutes)."""
import json
import os
import re
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
raster = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build/release/app/raster")
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 9
rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 3
shared = os.environ.get("RASTER_SHARED_ASSETS") or os.path.join(os.path.dirname(root), "shared", "assets")
plain = os.path.join(os.path.dirname(shared), "anchors", "llvmpipe_gl_bench.py")
gl_raster = os.path.join(os.path.dirname(os.path.dirname(raster)), "examples", "gl-raster")
mesh, texture = os.path.join(shared, "meshes/ogre.obj"), os.path.join(shared, "textures/ogre.png")
venv = os.path.join(root, "build", "anchor-venv")
python = os.path.join(venv, "bin", "python")
if not os.path.exists(python):
    subprocess.run([sys.executable, "-m", "venv", venv], check=True)
    subprocess.run([python, "-m", "pip", "install", "-q", "moderngl", "numpy", "pillow"], check=True)

MODES = ["depth", "smooth", "texture", "texture-smooth"]


def plain_minima(w, h, threads):
    env = dict(os.environ, LP_NUM_THREADS=str(threads))
    out = subprocess.run([python, plain, mesh, texture, str(w), str(h), str(frames)], env=env, check=True,
                         capture_output=True, text=True).stdout
    found = {m: float(x) for m, x in re.findall(r"^(\w+)\s+median\s+[\d.]+ ms\s+min\s+([\d.]+) ms", out, re.M)}
    return {mode: found[mode.replace("-", "_")] for mode in MODES}


def anchor_minima(w, h, threads, work):
    # The case files as raster compare writes them (the same ogre, camera and size), then
    # gl-raster's timing mode on each, as raster bench runs its anchor.
    set_file = os.path.join(work, "set.json")
    json.dump({"modes": MODES, "angles": [0], "size": f"{w}x{h}",
               "scenes": [{"name": "ogre", "mesh": mesh, "texture": texture}]}, open(set_file, "w"))
    out = os.path.join(work, f"cases-{w}")
    if not os.path.exists(out):
        subprocess.run([raster, "compare", "--set", set_file, "--backends", "cpu,exec:" + gl_raster, "--rules", "none",
                        "--out", out], check=False, capture_output=True)
    minima = {}
    for mode in MODES:
        case_dir = os.path.join(out, "cases", "ogre", f"{mode}_0", "exec-test")
        timed = os.path.join(work, f"timed-{w}-{mode}-{threads}")
        os.makedirs(timed, exist_ok=True)
        subprocess.run([gl_raster, "--time", str(frames), os.path.join(case_dir, "case.json"), timed],
                       env=dict(os.environ, LP_NUM_THREADS=str(threads)), check=True, capture_output=True)
        minima[mode] = min(json.load(open(os.path.join(timed, "times.json")))["frames_ms"])
    return minima


print(f"gl-raster --time against the plain program, minimum of {rounds} x {frames} frames (ms); target <= 1.15x")
print("| size | threads | mode | gl-raster | plain | ratio |")
print("|---|---|---|---|---|---|")
worst = 0.0
with tempfile.TemporaryDirectory() as work:
    for w, h in ((1600, 900), (3840, 2160)):
        for threads in (1, 2):
            a, p = {}, {}
            for _ in range(rounds):
                for into, got in ((a, anchor_minima(w, h, threads, work)), (p, plain_minima(w, h, threads))):
                    for mode, ms in got.items():
                        into[mode] = min(into.get(mode, ms), ms)
            for mode in MODES:
                ratio = a[mode] / p[mode]
                worst = max(worst, ratio)
                print(f"| {w}x{h} | {threads} | {mode} | {a[mode]:.2f} | {p[mode]:.2f} | {ratio:.2f}x |", flush=True)
print(f"worst {worst:.2f}x: {'met' if worst <= 1.15 else 'missed'}")
