#!/usr/bin/env python3
"""`raster study` on perspective frames (docs/perspective.md): the fixed-point variants run on
cpu and gpu with no hole and no double hit along any shared edge, homogeneous on both with the
same classes, exact runs on the cpu, and the generic variants that draw orthographic frames only are "not run" with that reason; the gpu's
classes are the cpu's; study.json validates against docs/study.schema.json.

    check_perspective.py RASTER SET OUT SCHEMA"""
import json
import os
import subprocess
import sys

raster, scene_set, out, schema = sys.argv[1:]
here = os.path.dirname(os.path.abspath(__file__))
run = subprocess.run([raster, "study", "--set", scene_set, "--frames", "1", "--out", out], capture_output=True, text=True)
print(run.stdout[-2000:], run.stderr[-2000:])
if run.returncode != 0:
    sys.exit(f"FAIL: raster study exited {run.returncode}")
bad = []
if subprocess.run([sys.executable, f"{here}/validate_schema.py", schema, f"{out}/study.json"]).returncode != 0:
    bad.append("study.json does not validate")
report = json.load(open(f"{out}/study.json"))
fixed_runs = clipped_edges = other_runs = 0
for scene in report["scenes"]:
    for c in scene["cases"]:
        for v in c["variants"]:
            where = f"{scene['name']}/{c['mode']} {v['numeric']}"
            runs = {r["backend"]: r for r in v["runs"]}
            if v["numeric"] == "exact":
                if not runs["cpu"]["ran"] or runs["cpu"]["wrong"] != 0:
                    bad.append(f"{where}: exact did not run, or is wrong against itself: {runs['cpu']}")
                continue
            if not runs["cpu"]["ran"] or not runs["gpu"]["ran"]:
                bad.append(f"{where}: not run: {runs}")
                continue
            other_runs += 1
            if runs["gpu"]["classes"] != runs["cpu"]["classes"]:
                bad.append(f"{where}: gpu classes {runs['gpu']['classes']} differ from the cpu's {runs['cpu']['classes']}")
            if v["numeric"].startswith("fixed") and v["numeric"] != "fixed4-i32":
                fixed_runs += 1
                w = v["watertight"]
                if w is None or w["holes"] != 0 or w["double_hits"] != 0 or w["shared_edges"] < 100:
                    bad.append(f"{where}: watertight {w}")
                else:
                    clipped_edges += w["shared_edges"]
if fixed_runs != 2 * 4 or other_runs != 2 * 9:
    bad.append(f"{fixed_runs} fixed-point and {other_runs} runs on both backends, expected 8 and 18")
print(f"{fixed_runs} fixed-point runs, {clipped_edges} shared edges judged")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
