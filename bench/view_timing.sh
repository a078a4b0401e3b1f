#!/usr/bin/env bash
# Frame time of `raster view` per mode and backend, in the window (docs/view.md, "Measured").
# Under Xvfb it starts the viewer with --print-timing, shows each of the 8 modes for SECONDS
# seconds on the cpu backend, then (B) on the gpu backend, then the diff view (D), and prints
# the mean of each state's once-a-second timing lines, the first line of each state left out
# (it holds the switch).
#   xvfb-run -a -s "-screen 0 1920x1080x24" bench/view_timing.sh build/release/app/raster [1600x900] [SECONDS]
set -euo pipefail
raster="${1:?usage: view_timing.sh RASTER [WxH] [SECONDS]}"
size="${2:-1600x900}"
seconds="${3:-5}"
log="$(mktemp)"
trap 'kill "$pid" 2>/dev/null || true; rm -f "$log"' EXIT

"$raster" view --size "$size" --backend cpu --mode wireframe --print-timing >"$log" 2>&1 &
pid=$!
win="$(timeout 30 xdotool search --sync --name ' culled \| ' | head -1)"
press() { xdotool key --window "$win" "$1"; }
for backend in cpu gpu; do
  for _ in 1 2 3 4 5 6 7 8; do
    sleep "$seconds"
    press w
  done
  [[ $backend == cpu ]] && press b
done
# The 8th W wrapped back to wireframe; show texture-smooth for the diff view.
for _ in 1 2 3 4 5 6; do press w; done
press d
sleep "$seconds"
press Escape
wait "$pid"

echo "| mode | backend | diff | render ms | present ms | frame ms | lines |"
echo "|---|---|---|---|---|---|---|"
awk '/^timing / {
  for (i = 2; i <= NF; ++i) { split($i, kv, "="); v[kv[1]] = kv[2] }
  key = v["mode"] " | " v["backend"] " | " v["diff"]
  if (!(key in seen)) { seen[key] = 1; order[++n] = key; next }  # the first line holds the switch
  r[key] += v["render_ms"]; p[key] += v["present_ms"]; f[key] += v["frame_ms"]; c[key]++
}
END {
  for (i = 1; i <= n; ++i) {
    k = order[i]
    if (c[k]) printf "| %s | %.1f | %.1f | %.1f | %d |\n", k, r[k] / c[k], p[k] / c[k], f[k] / c[k], c[k]
  }
}' "$log"
