#!/usr/bin/env bash
# The window test of `raster view` (ctest view.window), run under
#   xvfb-run -a -s "-screen 0 1920x1080x24" tests/view/test_view.sh RASTER WORKDIR
# It starts the viewer with the validation layer on and --print-state, finds its window with
# xdotool, sends keys, takes screenshots with ImageMagick's `import`, and checks what each key did:
# in the state lines, in the title and in the pixels. Every wait is bounded, the whole run by
# `timeout 60` on the viewer; on any failure the viewer is killed and its output printed.
set -uo pipefail
raster="$1"
work="$2"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

pid=""
cleanup() { if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then kill "$pid"; fi; }
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  echo "--- title: $(xdotool getwindowname "${win:-0}" 2>/dev/null)"
  echo "--- stdout:"; cat out.txt
  echo "--- stderr:"; cat err.txt
  exit 1
}
ok() { echo "ok: $*"; }

# Waits (at most 15 s) until stdout has at least $1 state lines; the last one must match $2.
# A state line is printed after the frame showing that state has been presented and titled.
expect_state() {
  local want="$1" pattern="$2" i
  for ((i = 0; i < 150; ++i)); do
    (($(grep -c '^state ' out.txt) >= want)) && break
    kill -0 "$pid" 2>/dev/null || fail "the viewer exited early waiting for state line $want"
    sleep 0.1
  done
  local line
  line="$(grep '^state ' out.txt | sed -n "${want}p")"
  [[ -n "$line" ]] || fail "no state line $want after 15 s"
  [[ "$line" =~ $pattern ]] || fail "state line $want is '$line', expected /$pattern/"
  sleep 0.3  # let the X server finish drawing the presented image
}
title_has() {
  local t
  t="$(xdotool getwindowname "$win")"
  [[ "$t" == *"$1"* ]] || fail "title '$t' lacks '$1'"
}
shot() { timeout 10 import -window "$win" "$1" || fail "import -window $win $1"; }
# Pixels that differ between two screenshots (ImageMagick prints the AE count on stderr).
differ() { compare -metric AE "$1" "$2" null: 2>&1 | sed 's/ .*//'; }
key() { xdotool key --window "$win" "$1" || fail "xdotool key $1"; }
# Screenshots 0.3 s apart until two in a row are identical (at most ~5 s); $1 is the last.
shot_stable() {
  local i
  shot "$1"
  for ((i = 0; i < 16; ++i)); do
    sleep 0.3; shot "$1.next.png"
    [[ "$(differ "$1" "$1.next.png")" == 0 ]] && return 0
    mv "$1.next.png" "$1"
  done
  return 1
}
# Screenshots into $2 until one differs from $1 (at most ~5 s: a loaded X server may still show
# the frame before); sets `changed` to the number of differing pixels, 0 if none did.
shot_changed() {
  local i
  for ((i = 0; i < 16; ++i)); do
    shot "$2"; changed="$(differ "$1" "$2")"
    ((changed > 0)) && return 0
    sleep 0.3
  done
}
states=1
changed=0

# Synchronization validation too: it checks the presenter's barriers and semaphores (hazards).
# RASTER_VIEW_SYNC_VALIDATION=0 turns it off (for a run by hand).
layer_enables=""
[[ "${RASTER_VIEW_SYNC_VALIDATION:-1}" == 1 ]] && layer_enables=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT
echo "synchronization validation: ${layer_enables:-off}"
RASTER_VALIDATION=1 VK_LAYER_ENABLES="$layer_enables" \
  timeout 60 "$raster" view --size 640x360 --mode faceted --backend cpu --print-state \
  --save-dir "$work" >out.txt 2>err.txt &
pid=$!
win="$(timeout 20 xdotool search --sync --name ' culled \| ' | head -1)"
[[ -n "$win" ]] || fail "no viewer window appeared within 20 s"
expect_state 1 'mode=faceted backend=cpu .* rotating=1 .* size=640x360'
title_has "| faceted | cpu |"
model="$(xdotool getwindowname "$win" | sed 's/ |.*//')"
ok "window $win is up: $(xdotool getwindowname "$win")"

key r; expect_state $((++states)) 'rotating=0'
shot_stable still1.png || fail "R did not stop the animation (no two frames 0.3 s apart were identical in 5 s)"
ok "R stops the rotation: two frames 0.3 s apart are identical"

# The saved frame (encode_png, as `raster render` writes) against the screen: 0 pixels differ
# only if the presenter flips the rows and orders the channels right.
key s; expect_state $((++states)) 'rotating=0'
saved="$(grep '^saved ' out.txt | sed -n 1p | cut -d' ' -f2)"
[[ -f "$saved" ]] || fail "S: no saved file reported or it does not exist"
[[ "$(identify -format '%wx%h' "$saved")" == 640x360 ]] || fail "S: $saved is not 640x360"
n="$(differ still1.png "$saved")"
[[ "$n" == 0 ]] || fail "the screen differs from the saved frame in $n pixels (flip or channel order wrong)"
ok "S: wrote $saved (640x360), identical to the screenshot (rows and channels presented right)"

key l; expect_state $((++states)) 'rotating=0 .* light=1'
shot light1.png; sleep 0.3; shot_changed light1.png light2.png
((changed > 0)) || fail "L: the still model's lighting did not change in 5 s"
key l; expect_state $((++states)) 'light=0'
ok "L: the light turns about the still model ($changed pixels changed), L again stops it"

# Axis keys act only while rotating: X now is ignored (no state line), so R's line still says y.
key x; key r; expect_state $((++states)) 'rotating=1 axis=0,1,0 '
key x; expect_state $((++states)) 'axis=1,1,0 '
key z; expect_state $((++states)) 'axis=1,1,1 '
key y; expect_state $((++states)) 'axis=0,1,0 '
key r; expect_state $((++states)) 'rotating=0 axis=0,1,0 '
ok "X, Z, Y set the axis (1,1,0), (1,1,1), (0,1,0) while rotating and are ignored while still"

shot_stable faceted.png || fail "the frame is not still (rotation and light are off)"
key w; expect_state $((++states)) 'mode=smooth'
title_has "| smooth | cpu |"
shot_changed faceted.png smooth.png; ((changed > 0)) || fail "W did not change the image"
shot_stable smooth.png || fail "the smooth frame is not still"
ok "W: faceted -> smooth in the title and state, $changed pixels changed"

key m; expect_state $((++states)) 'model=cube'
title_has "cube | "
shot_changed smooth.png cube.png; ((changed > 0)) || fail "M did not change the image"
key m; expect_state $((++states)) "model=$model "
title_has "$model | "
ok "M: $model -> cube -> $model in the title, $changed pixels changed"

key b; expect_state $((++states)) 'backend=gpu'
title_has "| smooth | gpu |"
shot_stable gpu.png || fail "the gpu frame is not still"
n="$(differ smooth.png gpu.png)"
[[ "$n" == 0 ]] || fail "the gpu frame differs from the cpu frame in $n pixels (lavapipe agrees bit for bit)"
ok "B: cpu -> gpu in the title; the gpu frame on screen equals the cpu frame (0 pixels differ)"

key d; expect_state $((++states)) 'diff=1 .* diff_px=0'
title_has "| diff: 0 px"
shot_changed gpu.png diff.png; ((changed > 0)) || fail "D did not change the image"
shot_stable diff.png || fail "the heatmap is not still"
# CPU and GPU agree, so the heatmap is magma's darkest colour everywhere, with its legend strip
# (bright at the scale's top end) at the bottom: letterboxed, 640x384 shown in 640x360.
body="$(convert diff.png -crop 640x300+0+0 +repage -colorspace Gray -format '%[fx:mean]' info:)"
legend="$(convert diff.png -crop 640x30+0+330 +repage -colorspace Gray -format '%[fx:maxima]' info:)"
awk -v b="$body" 'BEGIN { exit !(b < 0.05) }' || fail "the heatmap is not dark (mean grey $body) though cpu and gpu agree"
awk -v l="$legend" 'BEGIN { exit !(l > 0.5) }' || fail "no bright legend strip at the bottom (max grey $legend)"
ok "D: heatmap shown, 'diff: 0 px' in the title, body mean grey $body, legend max grey $legend"

key s; expect_state $((++states)) 'diff=1'
saved="$(grep '^saved ' out.txt | sed -n 2p | cut -d' ' -f2)"
[[ -f "$saved" ]] || fail "S in the diff view: no second saved file reported or it does not exist"
size="$(identify -format '%wx%h' "$saved")"
[[ "$size" == 640x384 ]] || fail "S: saved $saved is $size, expected the 640x384 heatmap"
ok "S in the diff view: wrote $saved ($size, the heatmap with its legend)"

key d; expect_state $((++states)) 'diff=0'
# P: perspective (fovy 40, near 1, far 100, the seed's eye) and back; the title says which.
key p; expect_state $((++states)) 'projection=perspective'
title_has "| gpu | perspective |"
shot_stable persp.png || fail "the perspective frame is not still"
n="$(differ gpu.png persp.png)"
((n > 0)) || fail "P did not change the image"
key p; expect_state $((++states)) 'projection=orthographic'
shot_stable ortho_again.png || fail "the orthographic frame is not still"
n2="$(differ gpu.png ortho_again.png)"
[[ "$n2" == 0 ]] || fail "P twice does not give the orthographic frame back ($n2 pixels differ)"
ok "P: orthographic -> perspective ($n pixels changed) -> orthographic (the same frame again) in the title and state"
key b; expect_state $((++states)) 'backend=vk-raster'
title_has "| smooth | vk-raster |"
ok "B: gpu -> vk-raster (the driver's own rasterizer) in the title"
key b; expect_state $((++states)) 'backend=cpu'
xdotool windowsize "$win" 480 270 || fail "xdotool windowsize"
expect_state $((++states)) 'size=480x270'
shot small.png
[[ "$(identify -format '%wx%h' small.png)" == 480x270 ]] || fail "the window did not become 480x270"
ok "resize to 480x270: frames follow the window size"

expected=(texture texture-faceted texture-smooth multi-object wireframe depth faceted smooth)
for m in "${expected[@]}"; do
  key w; expect_state $((++states)) "mode=$m "
done
title_has "| smooth | cpu |"
ok "W cycles all 8 modes in order and wraps: ${expected[*]}"

key Escape
for ((i = 0; i < 100; ++i)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$pid" 2>/dev/null && fail "Esc did not close the viewer within 10 s"
wait "$pid"; status=$?; pid=""
[[ "$status" == 0 ]] || fail "the viewer exited with status $status after Esc"
if grep -qi 'validation' out.txt err.txt; then fail "validation messages were printed"; fi
ok "Esc: exit status 0, no validation message in stdout or stderr"
echo "PASS: raster view window test ($states state lines)"
