#!/usr/bin/env bash
# Renders into a fresh temporary folder and checks the file the command leaves there:
#   render_check.sh SKYEDITOR EXT WIDTH HEIGHT EXPECTED_CODE [RENDER ARGS...]
# EXPECTED_CODE 0: exit 0 and OUT.EXT exists with the size (PNG IHDR, HDR resolution line, EXR magic and
# ZIP compression; its pixels are decoded by linear_image_check); otherwise: that exit code and nothing at all in the folder.
# The command's output is printed, so ctest can skip on "no OpenGL context".
set -u
bin=$1 ext=$2 width=$3 height=$4 expected=$5
shift 5
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
out="$dir/out.$ext"
"$bin" render "$@" -o "$out" --width "$width" --height "$height" 2>&1
code=$?
fail() { echo "FAIL: $*"; exit 1; }
[ "$code" -eq "$expected" ] || fail "exit code $code, expected $expected"
if [ "$expected" -ne 0 ]; then
  [ -z "$(ls -A "$dir")" ] || fail "files left behind: $(ls -A "$dir")"
  exit 0
fi
[ -f "$out" ] || fail "no $out"
case "$ext" in
  png)
    magic=$(od -An -tx1 -N8 "$out" | tr -d ' \n')
    [ "$magic" = "89504e470d0a1a0a" ] || fail "not a PNG"
    w=$(( 16#$(od -An -tx1 -j16 -N4 "$out" | tr -d ' \n') ))
    h=$(( 16#$(od -An -tx1 -j20 -N4 "$out" | tr -d ' \n') ))
    [ "$w" -eq "$width" ] && [ "$h" -eq "$height" ] || fail "PNG is ${w}x${h}, expected ${width}x${height}"
    ;;
  hdr)
    head -c 2 "$out" | grep -q '#?' || fail "not a Radiance HDR file"
    head -c 512 "$out" | grep -aq -- "^-Y $height +X $width\$" || fail "HDR resolution line is not -Y $height +X $width"
    ;;
  exr)
    magic=$(od -An -tx1 -N4 "$out" | tr -d ' \n')
    [ "$magic" = "762f3101" ] || fail "not an OpenEXR file"
    # The header's compression attribute: name, type "compression", size 1, value 3 (ZIP_COMPRESSION).
    head -c 4096 "$out" | od -An -tx1 -v | tr -d ' \n' |
      grep -q "636f6d7072657373696f6e00636f6d7072657373696f6e000100000003" || fail "EXR is not ZIP-compressed"
    ;;
esac
echo "ok: $out ${width}x${height}"
