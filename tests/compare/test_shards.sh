#!/usr/bin/env bash
# Sharding: the small set run whole, then as 3 shards merged (given out of order), must give the
# same report.json (apart from timings), the same exit status, every case's files, and a JUnit
# file that agrees with it.  test_shards.sh RASTER SET WORK_DIR PYTHON SCRIPTS_DIR
set -uo pipefail
raster="$1" set="$2" work="$3" python="$4" scripts="$5"
rm -rf "$work" && mkdir -p "$work"
backends=(--backends cpu,cpu:float32 --threshold shading_1lsb=0)  # the float variant differs a little
"$raster" compare --set "$set" "${backends[@]}" --out "$work/whole" --junit "$work/whole/junit.xml" >"$work/whole.txt"
whole=$?
for k in 1 2 3; do
  "$raster" compare --set "$set" "${backends[@]}" --shard "$k/3" --out "$work/shard$k" >"$work/shard$k.txt"
  status=$?
  [[ $status -le 1 ]] || { cat "$work/shard$k.txt"; echo "shard $k/3: exit status $status"; exit 1; }
done
"$raster" compare --merge "$work/shard3" "$work/shard1" "$work/shard2" --out "$work/merged" --junit "$work/merged/junit.xml" >"$work/merged.txt"
merged=$?
echo "whole run: exit $whole; merged shards: exit $merged"
tail -n 1 "$work/whole.txt" "$work/merged.txt"
[[ $whole -le 1 && $whole -eq $merged ]] || { echo "exit statuses differ"; exit 1; }
"$python" "$scripts/same_report.py" "$work/whole/report.json" "$work/merged/report.json" || exit 1
"$python" "$scripts/check_junit.py" "$work/whole/report.json" "$work/whole/junit.xml" || exit 1
"$python" "$scripts/check_junit.py" "$work/merged/report.json" "$work/merged/junit.xml" || exit 1
"$python" - "$work/merged" <<'PY' || exit 1
import json, os, sys
folder = sys.argv[1]
report = json.load(open(os.path.join(folder, "report.json")))
missing = [f for c in report["cases"] for f in c["files"].values() if f and not os.path.isfile(os.path.join(folder, f))]
print(f"{len(report['cases'])} cases, {report['summary']['failed']} failed, {len(missing)} files missing", missing[:3])
# Shard K/3 holds every 3rd case from the K-th, in order.
wrong = []
for k in (1, 2, 3):
    shard = json.load(open(os.path.join(os.path.dirname(folder), f"shard{k}", "report.json")))
    want = [c["name"] for c in report["cases"]][k - 1::3]
    if [c["name"] for c in shard["cases"]] != want or shard["shard"] != {"index": k, "count": 3}:
        wrong.append(k)
print("shards with the wrong cases:", wrong or "none")
sys.exit(1 if missing or wrong or not report["cases"] else 0)
PY
# A shard given twice, or one missing, is an input error (exit 2).
"$raster" compare --merge "$work/shard1" "$work/shard1" "$work/shard2" --out "$work/bad" >/dev/null 2>&1; [[ $? -eq 2 ]] || { echo "a repeated shard was not refused"; exit 1; }
"$raster" compare --merge "$work/shard1" "$work/shard2" --out "$work/bad" >/dev/null 2>&1; [[ $? -eq 2 ]] || { echo "a missing shard was not refused"; exit 1; }
echo "shards: passed"
