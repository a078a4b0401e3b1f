#!/usr/bin/env python3
"""`raster study --backends cpu,exec:ADAPTER` (docs/study.md): with the self adapter (the
contract, drawn by `raster render`) its point's error against exact equals fixed8's on every
case; broken (exit 3), every case's external run is "not run" with the reason and the study
still exits 0. Both reports validate against docs/study.schema.json.

    check_study.py RASTER SET OUT SCHEMA"""
import json
import os
import subprocess
import sys

raster, scene_set, out, schema = sys.argv[1:]
here = os.path.dirname(os.path.abspath(__file__))
bad = []
for kind in ("ok", "exit"):
    adapter = f"{sys.executable} {here}/self_adapter.py {raster}" + ("" if kind == "ok" else " --break exit")
    folder = f"{out}-{kind}"
    run = subprocess.run([raster, "study", "--set", scene_set, "--numeric", "fixed8,exact", "--backends", "cpu,exec:" + adapter,
                          "--frames", "1", "--out", folder], capture_output=True, text=True)
    print(run.stdout[-2000:], run.stderr[-2000:])
    if run.returncode != 0:
        bad.append(f"{kind}: exit {run.returncode}")
        continue
    valid = subprocess.run([sys.executable, f"{here}/../study/validate_schema.py", schema, f"{folder}/study.json"])
    if valid.returncode != 0:
        bad.append(f"{kind}: study.json does not validate")
    report = json.load(open(f"{folder}/study.json"))
    for scene in report["scenes"]:
        for c in scene["cases"]:
            ext = c["external"]
            where = f"{kind} {scene['name']}/{c['mode']}/{c['angle_deg']}"
            if ext is None:
                bad.append(f"{where}: no external run")
                continue
            if kind == "exit":
                if ext["ran"] or "exited with status 3" not in ext["skipped"]:
                    bad.append(f"{where}: expected not run with the reason, got {ext}")
                continue
            fixed8 = next(v for v in c["variants"] if v["numeric"] == "fixed8")["runs"][0]
            if not ext["ran"] or ext["classes"] != fixed8["classes"]:
                bad.append(f"{where}: the self adapter's classes {ext.get('classes')} differ from fixed8's {fixed8['classes']}")
            if kind == "ok" and fixed8["classes"]["coverage"] + fixed8["classes"]["visibility"] == 0:
                bad.append(f"{where}: fixed8 gets nothing wrong here, so the comparison proves nothing")
        points = [p for p in scene["points"] if p["numeric"] == "external"]
        if kind == "ok" and (len(points) != 1 or points[0]["pareto"]):
            bad.append(f"{kind} {scene['name']}: expected one external point, off the Pareto front: {points}")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
