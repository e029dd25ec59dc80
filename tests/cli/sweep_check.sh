#!/usr/bin/env bash
# `skyeditor render --sweep` in a fresh temporary folder: sweep_check.sh SKYEDITOR CASE
#   sun: three frames of /sun/elevation_deg into a folder the command creates, one progress line each,
#        the atmosphere's LUTs reused from the second frame on, and each frame byte for byte the single
#        render of its value (reuse changes nothing in the image).
#   atmosphere: a /mie/g sweep reuses no LUT (the transmittance and multiple-scattering LUTs depend on it).
#   time_of_day: /sun/time_of_day_h moves the sun along its arc: the frames differ, the ends included.
# The command's output is printed, so ctest can skip on "no OpenGL context".
set -u
bin=$1 case=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
size=(--width 32 --height 18)
case $case in
  sun)
    out=$("$bin" render builtin:earth-clear --sweep /sun/elevation_deg=-6:60:3 -o 'frames/sky_%04d.png' "${size[@]}" 2>&1)
    code=$?
    echo "$out"
    [ "$code" -eq 0 ] || fail "exit code $code"
    [ "$(ls frames | tr '\n' ' ')" = "sky_0000.png sky_0001.png sky_0002.png " ] || fail "frames: $(ls frames)"
    grep -q '^frame 1/3 /sun/elevation_deg=-6 -> frames/sky_0000.png (LUTs reused: none)$' <<<"$out" || fail "frame 1 line"
    grep -q '^frame 2/3 /sun/elevation_deg=27 -> frames/sky_0001.png (LUTs reused: transmittance_lut multiple_scattering_lut' \
      <<<"$out" || fail "frame 2 does not reuse the atmosphere's LUTs"
    grep -q '^frame 3/3 /sun/elevation_deg=60 ' <<<"$out" || fail "the last value is not TO"
    grep -q 'sky_view_lut)' <<<"$out" && fail "the sky-view LUT depends on the sun: it cannot be reused"
    grep -q '^wrote 3 frames frames/sky_%04d.png (32x18, /sun/elevation_deg from -6 to 60)$' <<<"$out" || fail "summary"
    i=0
    for value in -6 27 60; do
      "$bin" render builtin:earth-clear --set /sun/elevation_deg=$value -o single.png "${size[@]}" >/dev/null || fail "render $value"
      cmp -s single.png "frames/sky_000$i.png" || fail "frame $i differs from the single render of $value"
      i=$((i + 1))
    done
    cmp -s frames/sky_0000.png frames/sky_0002.png && fail "the frames are all the same"
    ;;
  atmosphere)
    out=$("$bin" render builtin:earth-clear --sweep /mie/g=0.2:0.8:2 -o 'g_%d.png' "${size[@]}" 2>&1)
    code=$?
    echo "$out"
    [ "$code" -eq 0 ] || fail "exit code $code"
    grep -q '^frame 2/2 /mie/g=0.8 -> g_1.png (LUTs reused: none)$' <<<"$out" || fail "an atmosphere sweep reused a LUT"
    ;;
  time_of_day)
    out=$("$bin" render builtin:earth-sunset --sweep /sun/time_of_day_h=6:18:3 -o 't_%02d.exr' "${size[@]}" 2>&1)
    code=$?
    echo "$out"
    [ "$code" -eq 0 ] || fail "exit code $code"
    [ -f t_00.exr ] && [ -f t_01.exr ] && [ -f t_02.exr ] || fail "frames: $(ls)"
    grep -q '^frame 2/3 /sun/time_of_day_h=12 -> t_01.exr' <<<"$out" || fail "frame 2 line"
    cmp -s t_00.exr t_01.exr && fail "sunrise and noon are the same image"
    ;;
  *) fail "unknown case $case" ;;
esac
exit 0
