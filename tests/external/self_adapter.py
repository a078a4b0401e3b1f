#!/usr/bin/env python3
"""An exec: adapter that draws each case with `raster render` itself (docs/external.md), and,
with --break KIND, one that is broken on purpose, for tests/CMakeLists.txt's external tests.

    self_adapter.py RASTER [--break KIND] CASE_JSON OUT_DIR

KIND: yflip, column (shifted one pixel right), size (half size), timeout (sleeps), garbage
(random bytes as color.png), crash (SIGSEGV), exit (status 3 with a message), nopng, badpfm
(a truncated ids.pfm)."""
import json
import os
import signal
import subprocess
import sys
import time

args = sys.argv[1:]
raster = args.pop(0)
kind = None
if args[0] == "--break":
    kind = args[1]
    args = args[2:]
case_path, out = args
case = json.load(open(case_path))
if kind == "timeout":
    time.sleep(600)
if kind == "crash":
    os.kill(os.getpid(), signal.SIGSEGV)
if kind == "exit":
    print("self_adapter: failing on purpose", file=sys.stderr)
    sys.exit(3)
if kind == "garbage":
    with open(os.path.join(out, "color.png"), "wb") as f:
        f.write(os.urandom(4096))
    sys.exit(0)
if kind == "nopng":
    sys.exit(0)
png = os.path.join(out, "color.png")
# coarse: draws at 4 subpixel bits and says so (OUT_DIR/info.json): legal, so no verdict error.
numeric = "fixed4" if kind == "coarse" else case["numeric"]
if kind == "coarse":
    json.dump({"subpixel_bits": 4}, open(os.path.join(out, "info.json"), "w"))
if kind == "badinfo":
    open(os.path.join(out, "info.json"), "w").write('{"subpixel_bits": "eight"}')
subprocess.run([raster, "render", "--scene", case["scene_file"], "--mode", case["mode"], "--angle", repr(case["angle_deg"]),
                "--numeric", numeric, "--out", png, "--id-out", os.path.join(out, "ids.pfm"),
                "--depth-out", os.path.join(out, "depth.pfm")], check=True, stdout=subprocess.DEVNULL)
if kind == "badpfm":
    ids = os.path.join(out, "ids.pfm")
    data = open(ids, "rb").read()
    open(ids, "wb").write(data[: len(data) // 2])
edit = {"yflip": ["-flip"], "column": ["-roll", "+1+0"], "size": ["-resize", "50%"]}.get(kind)
if edit:  # the image only: ids and depth are dropped, so the classes come from colour
    subprocess.run(["convert", png] + edit + [png], check=True)
    os.remove(os.path.join(out, "ids.pfm"))
    os.remove(os.path.join(out, "depth.pfm"))
