#!/usr/bin/env python3
"""Runs `raster bench` over a tiny set (tests/bench/tiny.json: the cube at 64x64, two modes) and
checks what it prints and writes (docs/benchmarks.md, "raster bench"). No wall-clock figure is
asserted: only that every cell has its samples, median >= min > 0.

    check_bench.py RASTER SET OUT KIND

KIND: ok (cpu at 1 and all threads and gpu, no anchor: every cell, the table), bad_options
(each exits 2 with its message and writes no JSON), anchor (the build's gl-raster, auto: its
columns timed like the others), anchor_unavailable (no gl-raster beside this raster, or an
adapter that fails: its cells "not available" with the reason, exit 0)."""
import json
import os
import shutil
import statistics
import subprocess
import sys

raster, scene_set, out, kind = sys.argv[1:]
REPEAT = 2
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


def bench(*args, binary=raster, name="bench.json"):
    path = os.path.join(out, name)
    run = subprocess.run([binary, "bench", "--set", scene_set, "--repeat", str(REPEAT), "--out", path, *args],
                         capture_output=True, text=True)
    print(" ".join(["raster bench", *args]), "->", run.returncode)
    print(run.stdout[-3000:], run.stderr[-2000:])
    return run, path


def load(run, path, columns):
    """The run's JSON, checked: exit 0, the columns named, every case and cell; returns it."""
    if run.returncode != 0:
        fail(f"exit {run.returncode}")
    j = json.load(open(path))
    if j.get("schema") != "raster-oracle-bench" or j.get("version") != 1 or j.get("repeat") != REPEAT:
        fail(f"schema, version or repeat: {j.get('schema')} {j.get('version')} {j.get('repeat')}")
    names = [c["name"] for c in j["columns"]]
    if names != columns:
        fail(f"columns {names}, expected {columns}")
    cases = [(c["scene"], c["mode"], c["width"], c["height"]) for c in j["cases"]]
    if cases != [("cube", "depth", 64, 64), ("cube", "texture-smooth", 64, 64)]:
        fail(f"cases {cases}")
    header = "| scene | size | mode | " + " | ".join(columns) + " |"
    if header not in run.stdout:
        fail(f"no table header {header!r}")
    for c in j["cases"]:
        if f"| cube | 64x64 | {c['mode']} |" not in run.stdout:
            fail(f"no table row for {c['mode']}")
        if [cell["column"] for cell in c["cells"]] != columns:
            fail(f"{c['mode']}: cells {c['cells']}")
    return j


def check_timed(j, column):
    k = [c["name"] for c in j["columns"]].index(column)
    for c in j["cases"]:
        cell = c["cells"][k]
        ms = cell.get("ms", [])
        if len(ms) != REPEAT or "not_available" in cell:
            fail(f"{c['mode']}/{column}: {len(ms)} samples, expected {REPEAT}: {cell}")
        if not (cell["median_ms"] >= cell["min_ms"] > 0):
            fail(f"{c['mode']}/{column}: median {cell['median_ms']} min {cell['min_ms']}")
        if abs(cell["median_ms"] - statistics.median(ms)) > 1e-9 or cell["min_ms"] != min(ms):
            fail(f"{c['mode']}/{column}: median or min is not its samples'")


def check_unavailable(j, column, reason):
    k = [c["name"] for c in j["columns"]].index(column)
    for c in j["cases"]:
        cell = c["cells"][k]
        if cell.get("ms") or reason not in cell.get("not_available", ""):
            fail(f"{c['mode']}/{column}: expected not available with {reason!r}: {cell}")


hardware = os.cpu_count() or 1
cpu = ["cpu 1 thr"] + ([f"cpu {hardware} thr"] if hardware > 1 else [])
gl = ([f"llvmpipe GL {hardware} thr"] if hardware > 1 else []) + ["llvmpipe GL 1 thr"]

if kind == "ok":
    run, path = bench("--backends", "cpu,gpu", "--threads", "1,all", "--anchor", "none")
    j = load(run, path, cpu + ["gpu"])
    for column in cpu + ["gpu"]:
        check_timed(j, column)
    if j["outputs"] != "colour" or j["hardware_threads"] != hardware:
        fail(f"outputs {j['outputs']}, hardware_threads {j['hardware_threads']}")
elif kind == "bad_options":
    for args, message in [(["--backends", "cpu,foo"], "--backends: unknown backend 'foo'"),
                          (["--backends", ","], "--backends: expected"),
                          (["--repeat", "0"], "--repeat: expected 1 to 1000"),
                          (["--threads", "0"], "--threads: '0' is not a thread count"),
                          (["--threads", "two"], "--threads: 'two' is not a thread count"),
                          (["--anchor", "/nonexistent/gl-raster"], "--anchor: cannot run '/nonexistent/gl-raster'"),
                          (["--anchor", "'unterminated"], "unterminated")]:
        run = subprocess.run([raster, "bench", "--set", scene_set, "--out", os.path.join(out, "bad.json"), *args],
                             capture_output=True, text=True)
        print(args, run.returncode, run.stderr.strip())
        if run.returncode != 2 or message not in run.stderr:
            fail(f"{args}: exit {run.returncode}, expected 2 with {message!r}")
        if os.path.exists(os.path.join(out, "bad.json")):
            fail(f"{args}: wrote its JSON")
elif kind == "anchor":
    run, path = bench("--backends", "cpu", "--threads", "1,all", "--anchor", "auto")
    j = load(run, path, gl + cpu)
    for column in gl + cpu:
        check_timed(j, column)
    if any(c["interleaved"] for c in j["columns"][:len(gl)]) or any(not c["interleaved"] for c in j["columns"][len(gl):]):
        fail("the anchor's columns are the ones not interleaved")
elif kind == "anchor_unavailable":
    # A raster with no examples/gl-raster beside it (its build tree's layout), then an adapter that fails.
    os.makedirs(os.path.join(out, "copy", "app"))
    alone = os.path.join(out, "copy", "app", "raster")
    shutil.copy(raster, alone)
    run, path = bench("--backends", "cpu", "--threads", "1", binary=alone)
    j = load(run, path, ["llvmpipe GL 1 thr", "cpu 1 thr"])
    check_unavailable(j, "llvmpipe GL 1 thr", "gl-raster is not built")
    check_timed(j, "cpu 1 thr")
    if "not available in 2 of 2 cases: gl-raster is not built" not in run.stdout:
        fail("the table does not say why the anchor is not available")
    run, path = bench("--backends", "cpu", "--threads", "1", "--anchor", "false", name="failing.json")
    j = load(run, path, ["llvmpipe GL 1 thr", "cpu 1 thr"])
    check_unavailable(j, "llvmpipe GL 1 thr", "exited with status 1")
    check_timed(j, "cpu 1 thr")
else:
    fail(f"unknown kind {kind}")
print("ok")
