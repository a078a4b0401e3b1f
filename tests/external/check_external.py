#!/usr/bin/env python3
"""Runs `raster compare --backends cpu,exec:ADAPTER` over tests/external/external.json with the
self adapter working or broken one way, and checks what the report says (docs/external.md).

    check_external.py RASTER SET OUT KIND

KIND: ok (0 differing with --strict), yflip and column (colour differences, exit 1), size,
garbage, nopng, badpfm, badinfo, crash, exit, timeout (every case fails with its reason, the run goes on, exit 1),
missing (a command that cannot start: exit 2 naming it, no report), coarse (drawn at 4 subpixel bits
and declared in info.json: differing pixels, all allowed by the Vulkan rules, exit 0)."""
import json
import os
import shutil
import subprocess
import sys

raster, scene_set, out, kind = sys.argv[1:]
here = os.path.dirname(os.path.abspath(__file__))
adapter = f"{sys.executable} {here}/self_adapter.py {raster}" + ("" if kind == "ok" else f" --break {kind}")
if kind == "missing":
    adapter = "/nonexistent/raster-adapter"
shutil.rmtree(out, ignore_errors=True)
junit = os.path.join(out, "junit.xml")
cmd = [raster, "compare", "--set", scene_set, "--backends", "cpu,exec:" + adapter, "--out", out, "--junit", junit,
       "--exec-timeout", "3"] + (["--strict"] if kind == "ok" else [])
run = subprocess.run(cmd, capture_output=True, text=True)
print(run.stdout[-3000:], run.stderr[-2000:])


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


if kind == "missing":
    if run.returncode != 2 or "/nonexistent/raster-adapter" not in run.stderr:
        fail(f"expected exit 2 naming the command, got {run.returncode}")
    if os.path.exists(os.path.join(out, "report.json")):
        fail("a report was written for a run that could not start")
    sys.exit(0)

report = json.load(open(os.path.join(out, "report.json")))
cases = report["cases"]
if len(cases) != 2:
    fail(f"expected both cases in the report, got {len(cases)}")
xml = open(junit).read()
if kind == "coarse":
    differing = sum(c["differing"]["pixels"] for c in cases)
    if run.returncode != 0 or differing == 0 or any(c["verdicts"]["errors"] for c in cases):
        fail(f"4-bit snapping declared: expected differing pixels, none an error, exit 0; got exit {run.returncode}, "
             f"{differing} differing, errors {[c['verdicts']['errors'] for c in cases]}")
    if any(c["verdicts"]["parameters"]["subpixel_bits"] != 4 for c in cases):
        fail("the declared subpixel_bits did not reach the verdicts")
    sys.exit(0)
if kind == "ok":
    if run.returncode != 0 or any(c["differing"]["pixels"] for c in cases):
        fail(f"the self adapter should give 0 differing pixels, exit 0; got exit {run.returncode}")
    sys.exit(0)
if run.returncode != 1:
    fail(f"expected exit 1, got {run.returncode}")
if kind in ("yflip", "column"):
    for c in cases:
        # Colour alone (the broken adapter drops its ids), so the differences are colour classes.
        if c["classes"]["shading_more"]["pixels"] == 0:
            fail(f"{c['name']}: a {kind} image must differ in colour")
        if c["failures"] and any(f.startswith("render failed") for f in c["failures"]):
            fail(f"{c['name']}: rendered, so no render failure expected")
    sys.exit(0)
expected = {"size": "size 80x45, the case is 160x90", "garbage": "not a PNG", "nopng": "wrote no color.png", "badpfm": "ids.pfm: ",
            "badinfo": "info.json: subpixel_bits must be an integer from 1 to 16",
            "crash": "killed by signal 11", "exit": "exited with status 3; stderr: self_adapter: failing on purpose",
            "timeout": "ran past the --exec-timeout of 3 s"}[kind]
for c in cases:
    lines = [f for f in c["failures"] if f.startswith("render failed: exec:")]
    if not lines or expected not in lines[0]:
        fail(f"{c['name']}: expected a render failure with '{expected}', got {c['failures']}")
    if expected.split(";")[0] not in xml:
        fail("the JUnit file does not give the reason")
if expected.split(";")[0] not in run.stdout:
    fail("the console does not give the reason")
index = open(os.path.join(out, "index.html")).read()
if expected.split(";")[0].replace("<", "&lt;") not in index:
    fail("index.html does not give the reason")
