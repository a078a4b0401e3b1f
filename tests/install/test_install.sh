#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then the installed raster renders, compares and
# views from an unrelated folder with no environment overrides; it must read its data from the
# prefix (shown by breaking the installed copies and seeing the error name them).
#   test_install.sh CMAKE BUILD_DIR WORK_DIR SMALL_SET
set -euo pipefail
cmake="$1" build="$2" work="$3" set="$4"
rm -rf "$work"
mkdir -p "$work/elsewhere"
prefix="$work/prefix"
"$cmake" --install "$build" --prefix "$prefix"
raster="$prefix/bin/raster" data="$prefix/share/raster-oracle"
test -x "$raster" && test -f "$data/spirv/rasterizer.spv" && test -f "$data/assets/meshes/torus_knot.obj"
unset RASTER_ASSETS RASTER_SPIRV_DIR
cd "$work/elsewhere"

run() { echo "+ raster $*"; "$raster" "$@"; }
run render --mode texture-smooth --size 160x90 --out cpu.png
run render --backend gpu --mode texture-smooth --size 160x90 --out gpu.png
run render --backend vk-raster --mode texture-smooth --size 160x90 --out vk.png
set +e
run compare --set "$set" --out report --junit report/junit.xml; status=$?  # 1: a case over its thresholds
set -e
[[ $status -le 1 ]]
test -s cpu.png && test -s gpu.png && test -s vk.png && test -s report/report.json && test -s report/index.html && test -s report/junit.xml
if command -v xvfb-run >/dev/null; then
  run_view() { xvfb-run -a -s "-screen 0 640x480x24" "$raster" view --size 64x36 --frames 3; }
  echo "+ raster view --size 64x36 --frames 3 (under xvfb-run)"
  run_view
else
  echo "no xvfb-run: raster view not run"
fi

# The data really comes from the prefix: without its mesh, or with a broken shader, the
# installed raster fails (status 2) and names the installed file.
mv "$data/assets/meshes/torus_knot.obj" "$work/torus_knot.obj"
set +e
"$raster" render --mode faceted --size 160x90 --out missing.png 2>err.txt; status=$?
set -e
mv "$work/torus_knot.obj" "$data/assets/meshes/torus_knot.obj"
cat err.txt
test "$status" -eq 2 && grep -qF "$data/assets/meshes/torus_knot.obj" err.txt
printf 'not spir-v' >"$data/spirv/rasterizer.spv"
set +e
"$raster" render --backend gpu --mode faceted --size 160x90 --out broken.png 2>err.txt; status=$?
set -e
cat err.txt
test "$status" -eq 2 && grep -qF "$data/spirv/rasterizer.spv" err.txt
printf 'not spir-v' >"$data/spirv/vk_raster.frag.spv"
set +e
"$raster" render --backend vk-raster --mode faceted --size 160x90 --out broken_vk.png 2>err.txt; status=$?
set -e
cat err.txt
test "$status" -eq 2 && grep -qF "$data/spirv/vk_raster.frag.spv" err.txt
test ! -e missing.png && test ! -e broken.png && test ! -e broken_vk.png
echo "install test: passed"
