#!/usr/bin/env bash
# Renders linear images with `skyeditor render` into a fresh folder and checks their pixels with
# linear_image_check (decoded, not just their headers):
#   linear_check.sh SKYEDITOR CHECKER reference EXT TOLERANCE PRESET [--set P=V]...
#     a 48x24 equirect of PRESET with the overrides (raymarch 128 x 32, single scattering, no disk) against
#     the CPU oracle of the same preset and overrides: an override the renderer ignored fails here.
#   linear_check.sh SKYEDITOR CHECKER cube EXT TOLERANCE PRESET [--set P=V]...
#     the same for a cube map (--projection cube, 16-pixel faces, one horizontal cross).
#   linear_check.sh SKYEDITOR CHECKER scaled
#     the sun's irradiance 1 and 2.5 (EXR): every value 2.5 times, nowhere else different.
#   linear_check.sh SKYEDITOR CHECKER disk METHOD
#     96x48, without and with a sun disk of 10 degrees radius (EXR): brighter inside the disk, identical
#     outside it.
# The command's output is printed, so ctest can skip on "no OpenGL context".
set -u
bin=$1 check=$2 mode=$3
shift 3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
size=(--width 48 --height 24)
render() { "$bin" render "$@" --projection equirect "${size[@]}" 2>&1 || fail "render exit code $?"; }

case $mode in
  reference)
    ext=$1 tolerance=$2 preset=$3
    shift 3
    pinned=(--set /render/method=raymarch --set /render/view_samples=128 --set /render/light_samples=32
            --set /render/multiple_scattering=false --set /sun/show_disk=false)
    render "$preset" "$@" "${pinned[@]}" -o "$dir/out.$ext"
    "$check" reference "$dir/out.$ext" "$tolerance" "$preset" "$@" "${pinned[@]}" || fail "pixels"
    ;;
  cube)
    ext=$1 tolerance=$2 preset=$3
    shift 3
    pinned=(--set /render/method=raymarch --set /render/view_samples=128 --set /render/light_samples=32
            --set /render/multiple_scattering=false --set /sun/show_disk=false)
    "$bin" render "$preset" "$@" "${pinned[@]}" --projection cube --width 16 -o "$dir/out.$ext" 2>&1 ||
      fail "render exit code $?"
    "$check" cube "$dir/out.$ext" "$tolerance" "$preset" "$@" "${pinned[@]}" || fail "pixels"
    ;;
  scaled)
    render builtin:earth-clear --set '/sun/irradiance=[1, 1, 1]' -o "$dir/a.exr"
    render builtin:earth-clear --set '/sun/irradiance=[2.5, 2.5, 2.5]' -o "$dir/b.exr"
    "$check" scaled "$dir/a.exr" "$dir/b.exr" 2.5 || fail "pixels"
    ;;
  disk)
    size=(--width 96 --height 48)
    sets=(--set /render/method=$1 --set /sun/angular_radius_deg=10 --set /sun/elevation_deg=30)
    render builtin:earth-clear "${sets[@]}" --set /sun/show_disk=false -o "$dir/a.exr"
    render builtin:earth-clear "${sets[@]}" --set /sun/show_disk=true -o "$dir/b.exr"
    "$check" disk "$dir/a.exr" "$dir/b.exr" builtin:earth-clear "${sets[@]}" || fail "pixels"
    ;;
  *) fail "unknown mode $mode" ;;
esac
echo "ok: $mode"
