#!/usr/bin/env bash
# Frame after frame in the window (ctest view.frames_equal_render), run under
#   xvfb-run -a -s "-screen 0 1280x720x24" tests/view/test_view_frames.sh RASTER WORKDIR SHARED_ASSETS [BACKENDS]
# For each backend (BACKENDS, default "cpu gpu vk-raster"): start `raster view` in depth mode,
# stop the rotation (R), then save (S) the frame of every mode that W reaches, one after the
# other in the same window. Each saved PNG must be byte-equal to `raster render` of the same
# scene, mode, angle (the state line's angle=) and size, drawn by a fresh process: the window's
# long-lived backend gives every frame what a fresh renderer gives it (issue 27: vk-raster's
# faceted frames were black after another mode). And `raster render --mode all` at that angle
# must write the eight single-mode renders' PNGs, byte for byte (one backend object for the
# eight frames, as the window). Every wait is bounded; on failure the viewer's output is printed.
# Without the validation layer: it wraps every handle in a unique id, which hides a stale handle
# (the old vk-raster code passes this test under the layer and fails it without; view.window
# runs the window with the layer).
# RASTER_FRAMES_SINGLE_RENDERS=0 (the sanitizer build's run) renders `--mode all` only and
# checks the window's frames against its PNGs: two processes instead of ten, and the release
# build's run checks `--mode all` against the single renders.
set -uo pipefail
raster="$1"
work="$2"
shared="$3"
backends="${4:-cpu gpu vk-raster}"
singles="${RASTER_FRAMES_SINGLE_RENDERS:-1}"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
size=320x180
ogre=(--mesh "$shared/meshes/ogre.obj" --texture "$shared/textures/ogre.png")
modes=(depth faceted smooth texture texture-faceted texture-smooth multi-object wireframe)

pid=""
cleanup() { if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then kill "$pid"; fi; }
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  echo "--- stdout:"; cat "$out"
  echo "--- stderr:"; cat "$err"
  exit 1
}

# Waits (at most 30 s) until $out has at least $1 state lines; prints line $1. (Called in $(...),
# so the caller counts the lines, not this subshell.)
wait_state() {
  local i
  for ((i = 0; i < 300; ++i)); do
    (($(grep -c '^state ' "$out") >= $1)) && break
    kill -0 "$pid" 2>/dev/null || fail "the viewer exited early waiting for state line $1"
    sleep 0.1
  done
  grep '^state ' "$out" | sed -n "$1p" | grep . || fail "no state line $1 after 30 s"
}
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$2"; }

for backend in $backends; do
  out="$work/$backend.out" err="$work/$backend.err" saves="$work/$backend"
  mkdir -p "$saves"
  RASTER_VALIDATION=0 timeout 90 "$raster" view --size "$size" --mode depth --backend "$backend" --print-state \
    --save-dir "$saves" >"$out" 2>"$err" &
  pid=$!
  win="$(timeout 30 xdotool search --sync --pid "$pid" --name ' culled \| ' | head -1)"
  [[ -n "$win" ]] || fail "$backend: no viewer window appeared within 30 s"
  states=1
  wait_state $states >/dev/null
  xdotool key --window "$win" r
  ((++states)); line="$(wait_state $states)"
  [[ "$(field rotating "$line")" == 0 ]] || fail "$backend: R did not stop the rotation: $line"
  angle="$(field angle "$line")"
  [[ "$(field size "$line")" == "$size" ]] || fail "$backend: the window is not $size: $line"
  for i in "${!modes[@]}"; do
    if ((i > 0)); then xdotool key --window "$win" w; ((++states)); line="$(wait_state $states)"; fi
    [[ "$(field mode "$line")" == "${modes[$i]}" ]] || fail "$backend: expected mode ${modes[$i]}: $line"
    [[ "$(field angle "$line")" == "$angle" ]] || fail "$backend: the angle moved while stopped: $line"
    xdotool key --window "$win" s
    wait_state $((++states)) >/dev/null
  done
  xdotool key --window "$win" Escape
  wait "$pid"; status=$?; pid=""
  [[ "$status" == 0 ]] || fail "$backend: the viewer exited with status $status"
  grep -qi 'validation' "$out" "$err" && fail "$backend: validation messages were printed"
  mapfile -t saved < <(grep '^saved ' "$out" | cut -d' ' -f2)
  ((${#saved[@]} == ${#modes[@]})) || fail "$backend: ${#saved[@]} frames saved, expected ${#modes[@]}"
  # Fresh single-mode renders, the model the window draws (the ogre; in multi-object mode the
  # bundled scene, drawn as the window draws it), and every mode with the ogre for --mode all.
  render() { RASTER_VALIDATION=0 "$raster" render --backend "$backend" --angle "$angle" --size "$size" "$@" >/dev/null 2>>"$err"; }
  render --mode all "${ogre[@]}" --out-dir "$saves/all" || fail "$backend: raster render --mode all failed"
  render --mode multi-object --out "$saves/render-multi-object-bundled.png" || fail "$backend: raster render --mode multi-object failed"
  reference="--mode all's"
  if [[ "$singles" == 1 ]]; then
    reference="single-mode"
    for mode in "${modes[@]}"; do
      render --mode "$mode" "${ogre[@]}" --out "$saves/render-$mode.png" || fail "$backend: raster render --mode $mode failed"
      cmp -s "$saves/all/$mode.png" "$saves/render-$mode.png" || fail "$backend: raster render --mode all's $mode.png differs from raster render --mode $mode: $(compare -metric AE "$saves/all/$mode.png" "$saves/render-$mode.png" null: 2>&1) pixels"
    done
    echo "ok: $backend: raster render --mode all writes the eight single-mode renders' PNGs, byte for byte"
  fi
  for i in "${!modes[@]}"; do
    mode="${modes[$i]}" ref="$saves/all/$mode.png"
    [[ "$singles" == 1 ]] && ref="$saves/render-$mode.png"
    [[ "$mode" == multi-object ]] && ref="$saves/render-multi-object-bundled.png"  # the view draws the bundled scene
    cmp -s "${saved[$i]}" "$ref" || fail "$backend: the window's $mode frame (${saved[$i]}, after ${modes[*]:0:$i}) differs from raster render's at angle $angle ($ref): $(compare -metric AE "${saved[$i]}" "$ref" null: 2>&1) pixels"
  done
  echo "ok: $backend: the window's frames of ${modes[*]} at angle $angle equal raster render's ($reference), byte for byte"
done
echo "PASS: every backend's window frames equal a fresh raster render"
