#!/usr/bin/env python3
"""Runs `raster compare --backends cpu,exec:ADAPTER` over a small set and checks the classes the
report gives each case against what the adapter is known to get wrong (docs/external.md).

    check_adapter.py RASTER ADAPTER SET OUT EXPECT_JSON

EXPECT_JSON (a file) maps a case name to {"CLASS": [min, max]} pixel ranges ("differing" for the total;
"errors" and "allowed" for the verdicts under the Vulkan rules, "rule:NAME" for one rule's count,
docs/verdicts.md); every case of the set must be in the report, rendered (no render failure)."""
import json
import shutil
import subprocess
import sys

raster, adapter, scene_set, out, expect = sys.argv[1:]
shutil.rmtree(out, ignore_errors=True)
run = subprocess.run([raster, "compare", "--set", scene_set, "--backends", "cpu,exec:" + adapter, "--out", out],
                     capture_output=True, text=True)
print(run.stdout[-4000:], run.stderr[-2000:])
if run.returncode not in (0, 1):
    print(f"FAIL: exit {run.returncode}")
    sys.exit(1)
cases = {c["name"]: c for c in json.load(open(f"{out}/report.json"))["cases"]}
bad = []
for name, classes in json.load(open(expect)).items():
    c = cases.get(name)
    if c is None:
        bad.append(f"{name}: not in the report")
        continue
    if any(f.startswith("render failed") for f in c["failures"]):
        bad.append(f"{name}: {c['failures']}")
    for cls, (lo, hi) in classes.items():
        v = c["verdicts"]
        if cls == "differing":
            n = c["differing"]["pixels"]
        elif cls in ("errors", "allowed"):
            n = v[cls]
        elif cls.startswith("rule:"):
            n = v["by_rule"].get(cls[5:], 0)
        else:
            n = c["classes"][cls]["pixels"]
        if not lo <= n <= hi:
            bad.append(f"{name}: {cls} {n} pixels, expected {lo} to {hi}")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
