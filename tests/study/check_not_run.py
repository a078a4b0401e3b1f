#!/usr/bin/env python3
"""study.not_run_is_a_result: a study whose frame is beyond one variant's guard band finishes
(exit 0, checked by ctest) and reports that variant as not run, with the reason, on every
backend, while the others ran. Also checks the driver's row: ran with its path, or not run
with a reason."""
import json
import sys

report = json.load(open(sys.argv[1]))
failures = []
runs = {}
for scene in report["scenes"]:
    for case in scene["cases"]:
        for variant in case["variants"]:
            for run in variant["runs"]:
                runs[(variant["numeric"], run["backend"])] = run
        if case["driver"] is not None:
            runs[("driver", case["driver"]["backend"])] = case["driver"]
for backend in report["backends"]:
    if backend == "vk-raster":
        # The driver's row is there: run, or not run with the device's reason (lavapipe's
        # maxViewportDimensions, 16384, is below the 32768 viewport this frame needs).
        driver = runs.get(("driver", "vk-raster"))
        if not driver or (driver["ran"] and driver["path"] != "the driver's graphics pipeline") or \
                (not driver["ran"] and not driver["skipped"]):
            failures.append(f"vk-raster's run: {driver}")
        else:
            print("ok: vk-raster:", "ran" if driver["ran"] else "not run (" + driver["skipped"] + ")")
        continue
    beyond = runs.get(("fixed16", backend))
    if not beyond or beyond["ran"] or "guard band of 8192 pixels" not in beyond["skipped"]:
        failures.append(f"fixed16 on {backend}: expected not run beyond its guard band, got {beyond}")
    inside = runs.get(("fixed8", backend))
    if not inside or not inside["ran"]:
        failures.append(f"fixed8 on {backend}: expected a run, got {inside}")
for f in failures:
    print("FAIL:", f)
if not failures:
    print("ok: fixed16 not run (", runs[("fixed16", report["backends"][0])]["skipped"], "); the others ran")
sys.exit(1 if failures else 0)
