#!/usr/bin/env bash
# Runs one editor test under xvfb-run in a fresh temporary folder (also $XDG_CONFIG_HOME), then its checks:
#   run_gui.sh SKYEDITOR PNG_CHECK DATA_DIR PRESETS_DIR CASE
# Cases: screenshot (--frames N --screenshot PATH), session (a scripted session, tests/gui/session.txt),
# presets (Save As names and the overwrite question, reset, dialogs, help: tests/gui/presets_session.txt),
# time_of_day (the time-of-day slider, play and arc, File > Render sequence: tests/gui/time_of_day_session.txt),
# pipeline (File > Export's cube map, SH and Unreal entries, tests/gui/pipeline_session.txt: byte for byte
# what the command line writes).
# history (the labelled undo history, Edit > History, a section's copy and paste: tests/gui/history_session.txt).
# browser (the preset browser, its thumbnails and their cache, a card opened through the unsaved-changes
# question: tests/gui/browser_session.txt).
# layout (the inspector moved, resized, floating or at the left edge, its open sections, across two runs:
# tests/gui/layout_session.txt, layout_again.txt).
# compare (A/B snapshots, the split view's halves against each scene alone: tests/gui/compare_session.txt).
# exposure (auto exposure, the viewport-framed capture, F12's sidecar, the histogram and false colour:
# tests/gui/exposure_session.txt).
# What the editor captures is compared with `skyeditor render` of the same preset at the same size: the
# viewport's screenshots within the golden images' tolerance (png_check --like), the environment map
# byte for byte.
# Exit 77 (skipped) only when xvfb-run is missing, and 1 then with SKY_REQUIRE_GL=1 (CI).
set -u
skyeditor=$1 png_check=$2 data=$3 presets=$4 case=$5
source "$(dirname "$0")/gui_common.sh"
xvfb=(xvfb-run -a -s "-screen 0 1280x800x24")
fail() { echo "FAIL: $*"; exit 1; }

case $case in
  screenshot)
    cp "$presets/earth-sunset.json" .
    "${xvfb[@]}" "$skyeditor" earth-sunset.json --size 320x180 --frames 4 --screenshot shot.png ||
      fail "editor exit code $?"
    "$png_check" shot.png 320 180 || fail "screenshot"
    "$skyeditor" render earth-sunset.json -o rendered.png --width 320 --height 180 >/dev/null || fail "render"
    "$png_check" shot.png 320 180 --like rendered.png || fail "the screenshot is not what render draws"
    [ -f config/skyeditor/imgui.ini ] || fail "no imgui.ini under \$XDG_CONFIG_HOME/skyeditor"
    [ ! -e imgui.ini ] || fail "imgui.ini written to the working directory"
    grep -q "earth-sunset.json" config/skyeditor/recent.json || fail "the opened file is not in recent.json"
    ;;
  session)
    cp "$data/session.txt" "$data/bad_preset.json" .
    "${xvfb[@]}" "$skyeditor" builtin:earth-clear --size 400x240 --script session.txt || fail "editor exit code $?"
    "$png_check" viewport.png 400 240 || fail "viewport screenshot"
    # The script reopened session.json before its screenshots and export.
    "$skyeditor" render session.json -o rendered.png --width 400 --height 240 >/dev/null || fail "render"
    "$png_check" viewport.png 400 240 --like rendered.png || fail "the viewport is not what render draws"
    "$png_check" window.png 400 240 || fail "window screenshot"
    "$png_check" env.hdr 64 32 2>/dev/null && fail "an HDR is not a PNG"
    [ -s env.hdr ] || fail "no environment map"
    head -c 10 env.hdr | grep -q "#?RADIANCE" || fail "env.hdr is not Radiance RGBE"
    head -c 512 env.hdr | grep -aq -- "^-Y 32 +X 64\$" || fail "env.hdr is not 64x32"
    "$skyeditor" render session.json -o rendered.hdr --projection equirect --width 64 --height 32 >/dev/null ||
      fail "render"
    cmp -s env.hdr rendered.hdr || fail "the exported map differs from render's"
    [ -s session.json ] || fail "no saved preset"
    grep -q '"g": 0.7' session.json || fail "the saved preset does not hold the edit"
    ls skyeditor-*.png >/dev/null 2>&1 && fail "a named screenshot was written without F12"
    ;;
  time_of_day)
    cp "$data/time_of_day_session.txt" .
    "${xvfb[@]}" "$skyeditor" --size 320x180 --script time_of_day_session.txt || fail "editor exit code $?"
    grep -q '"noon_elevation_deg": 60' tod.json || fail "the saved preset does not hold the noon elevation"
    grep -q '"north_azimuth_deg": 106.008' tod.json || fail "the saved preset does not hold north"
    for i in 00 01 02; do "$png_check" "frames/tod_$i.png" 64 36 || fail "frame $i"; done
    [ ! -e frames/tod_03.png ] || fail "more frames than the count"
    ls frames/*.gif >/dev/null 2>&1 && fail "a refused sequence wrote a frame"
    cmp -s frames/tod_00.png frames/tod_02.png && fail "the frames of a time sweep are all the same"
    # The editor's frames are the command line's, byte for byte.
    "$skyeditor" render tod.json --sweep /sun/time_of_day_h=16:18:3 -o 'cli/tod_%02d.png' --width 64 --height 36 \
      >/dev/null || fail "render --sweep"
    for i in 00 01 02; do cmp -s "frames/tod_$i.png" "cli/tod_$i.png" || fail "frame $i differs from render --sweep"; done
    ;;
  presets)
    cp "$data/presets_session.txt" .
    "${xvfb[@]}" "$skyeditor" --size 640x400 --script presets_session.txt || fail "editor exit code $?"
    grep -q '"name": "Dawn"' dawn.json || fail "dawn.json does not hold the name"
    grep -q '"g": 0.7' dawn.json || fail "the replaced dawn.json does not hold the edit"
    "$png_check" help.png 640 400 || fail "window screenshot"
    # The hint shows on the first start only (imgui.ini exists now).
    printf 'expect-hint false\n' >second.txt
    "${xvfb[@]}" "$skyeditor" --size 320x180 --script second.txt || fail "the hint showed again"
    ;;
  history)
    cp "$data/history_session.txt" .
    mkdir -p config/skyeditor && : >config/skyeditor/imgui.ini  # not the first start: no hint
    "${xvfb[@]}" "$skyeditor" --size 800x400 --script history_session.txt >out.txt 2>&1 ||
      { cat out.txt; fail "editor exit code $?"; }
    "$png_check" history.png 800 400 || fail "window screenshot"
    # The bad pastes said why, naming the JSON pointer.
    grep -q "not pasted into mie: /mie/g: " out.txt || fail "a paste out of range does not name /mie/g"
    grep -q "not pasted into mie: /mie/gee: " out.txt || fail "an unknown key does not name /mie/gee"
    grep -q "undone: Paste Mie" out.txt || fail "undo does not name the step it undid"
    ;;
  browser)
    cp "$data/browser_session.txt" "$presets/earth-sunset.json" .
    mkdir -p config/skyeditor && : >config/skyeditor/imgui.ini  # not the first start: no hint
    "${xvfb[@]}" "$skyeditor" earth-sunset.json --size 960x520 --script browser_session.txt >out.txt 2>&1 ||
      { cat out.txt; fail "editor exit code $?"; }
    "$png_check" browser.png 960 520 || fail "window screenshot"
    thumbs=cache/skyeditor/thumbnails
    # One file per scene: the recent earth-sunset.json is the built-in's scene, so it shares its thumbnail.
    [ "$(ls "$thumbs"/*-160x90.png | wc -l)" -eq 6 ] || fail "expected 6 cached thumbnails in $thumbs"
    grep -q "7 presets, 6 thumbnails rendered, 1 from the cache" out.txt || fail "the thumbnails were not made once each"
    # Each built-in's thumbnail is what the headless renderer draws at 160 x 90.
    for name in earth-clear earth-orbit mars red-dwarf; do
      "$skyeditor" render "builtin:$name" -o "$name.png" --width 160 --height 90 >/dev/null 2>&1 || fail "render $name"
      found=0
      for thumb in "$thumbs"/*.png; do "$png_check" "$thumb" 160 90 --like "$name.png" >/dev/null && found=1; done
      [ "$found" -eq 1 ] || fail "no cached thumbnail is builtin:$name as render draws it"
    done
    # A second start reads them all from the cache; without XDG_CACHE_HOME they go under ~/.cache.
    printf 'browser true\nbrowser-wait\n' >again.txt
    "${xvfb[@]}" "$skyeditor" earth-sunset.json --size 640x360 --script again.txt >again.out 2>&1 || fail "second start"
    grep -q "7 presets, 0 thumbnails rendered, 7 from the cache" again.out || { cat again.out; fail "the cache was not used"; }
    (unset XDG_CACHE_HOME; HOME="$PWD/home" "${xvfb[@]}" "$skyeditor" --size 640x360 --script again.txt >/dev/null 2>&1) ||
      fail "start without XDG_CACHE_HOME"
    [ "$(ls home/.cache/skyeditor/thumbnails/*.png | wc -l)" -eq 6 ] || fail "no thumbnails under ~/.cache without XDG_CACHE_HOME"
    ;;
  layout)
    cp "$data/layout_session.txt" "$data/layout_again.txt" .
    mkdir -p config/skyeditor && : >config/skyeditor/imgui.ini  # not the first start: no hint
    "${xvfb[@]}" "$skyeditor" --size 960x400 --script layout_session.txt >out.txt 2>&1 ||
      { cat out.txt; fail "editor exit code $?"; }
    grep -q '^screenshot floating.png (960x353 at 0,19,' out.txt || { cat out.txt; fail "a floating inspector still narrows the viewport"; }
    grep -q '"mie"' config/skyeditor/inspector.json || fail "the open sections are not in inspector.json"
    grep -q '^\[Window\]\[Inspector\]' config/skyeditor/imgui.ini || fail "imgui.ini does not hold the inspector"
    "${xvfb[@]}" "$skyeditor" --size 960x400 --script layout_again.txt >again.txt 2>&1 ||
      { cat again.txt; fail "the second run: exit code $?"; }
    grep -q '^screenshot docked.png (580x353 at 380,19,' again.txt || { cat again.txt; fail "the docked inspector's width is not the viewport's left"; }
    # A malformed inspector.json is ignored (the defaults), not fatal.
    printf '{"open_sections": 5' >config/skyeditor/inspector.json
    printf 'expect-section-open sun true\n' >defaults.txt
    "${xvfb[@]}" "$skyeditor" --size 320x180 --script defaults.txt >/dev/null 2>&1 || fail "a malformed inspector.json"
    ;;
  compare)
    cp "$data/compare_session.txt" .
    mkdir -p config/skyeditor && : >config/skyeditor/imgui.ini  # not the first start: no hint
    "${xvfb[@]}" "$skyeditor" builtin:earth-clear --size 960x360 --script compare_session.txt >out.txt 2>&1 ||
      { cat out.txt; fail "editor exit code $?"; }
    read -r w h x y < <(sed -n 's/^screenshot before.png (\([0-9]*\)x\([0-9]*\) at \([0-9]*\),\([0-9]*\),.*/\1 \2 \3 \4/p' out.txt)
    [ -n "${w:-}" ] || fail "no screenshot line in the editor's output"
    # The split: A (the edited scene, after.png) left of the divider, B (the snapshot, before.png) right of
    # it, pixel for pixel what each renders alone in the same frame; and not the other way round.
    left=$(((w - 2) / 2)) right=$(((w - 2) / 2 + 2))
    "$png_check" after.png "$w" "$h" --part 0 "$left" split.png "$x" "$y" || fail "the split's left half is not A"
    "$png_check" before.png "$w" "$h" --part "$right" "$w" split.png "$x" "$y" || fail "the split's right half is not B"
    "$png_check" after.png "$w" "$h" --part "$right" "$w" split.png "$x" "$y" >/dev/null &&
      fail "the split's right half is A, not the snapshot"
    "$png_check" b.png "$w" "$h" --like before.png || fail "with B shown the capture is not the snapshot"
    "$png_check" split-capture.png "$w" "$h" --like after.png || fail "the split view's capture is not A"
    "$png_check" panel.png 960 360 || fail "window screenshot"
    grep -q "at most 4 snapshots" out.txt || fail "a fifth snapshot does not say why it is refused"
    ;;
  exposure)
    cp "$data/exposure_session.txt" .
    mkdir -p config/skyeditor && : >config/skyeditor/imgui.ini  # not the first start: no hint over the viewport
    "${xvfb[@]}" "$skyeditor" builtin:earth-clear --size 800x360 --script exposure_session.txt >out.txt ||
      fail "editor exit code $?"
    # The capture is the viewport as framed: the rectangle right of the inspector, between the menu bar and
    # the status line, pixel for pixel what the window shows there (a capture of the whole window, or of a
    # differently framed view, fails both checks).
    read -r w h x y < <(sed -n 's/^screenshot viewport.png (\([0-9]*\)x\([0-9]*\) at \([0-9]*\),\([0-9]*\),.*/\1 \2 \3 \4/p' out.txt)
    [ -n "${w:-}" ] || fail "no screenshot line in the editor's output"
    [ "$w" -lt 800 ] && [ "$x" -ge 430 ] || fail "the screenshot (${w}x$h at $x,$y) is not the viewport"
    "$png_check" viewport.png "$w" "$h" --in window.png "$x" "$y" || fail "the screenshot is not the viewport"
    # F12's sidecar states the EV used: render of the sidecar at that EV, manual, is the F12 image.
    shot=$(ls skyeditor-*.png | head -n 1)
    sidecar=${shot%.png}.shot.json
    [ -f "$sidecar" ] || fail "no sidecar next to $shot"
    ev=$(tr -d ' \n' <"$sidecar" | sed -n 's/.*"capture":{"exposure_ev":\([-0-9.e+]*\),"exposure_mode":"auto".*/\1/p')
    [ -n "$ev" ] || fail "the sidecar states no auto exposure_ev under capture"
    grep -q "EV auto" out.txt || fail "the status line does not state the auto exposure"
    "$skyeditor" render "$sidecar" -o sidecar.png --width "$w" --height "$h" --set /camera/exposure_mode=manual \
      --set "/camera/exposure_ev=$ev" >/dev/null 2>&1 || fail "render of the sidecar"
    "$png_check" "$shot" "$w" "$h" --like sidecar.png || fail "the sidecar's EV is not the one the screenshot used"
    # The auto exposure shows the dusk sky that +3.5 EV shows black (max pixel 4/255, issue 13).
    "$skyeditor" render "$sidecar" -o manual.png --width "$w" --height "$h" --set /camera/exposure_mode=manual \
      >/dev/null 2>&1 || fail "render at the manual exposure"
    "$png_check" "$shot" "$w" "$h" --like manual.png >/dev/null && fail "auto exposure changed nothing"
    "$png_check" histogram.png 800 360 || fail "window screenshot with the histogram"
    # False colour: the sun's clipped disk red; the normal view of the same frame has no pure red.
    "$png_check" false_colour.png "$w" "$h" --colour 255 0 0 0.001 1 || fail "no red where the sun clips"
    "$png_check" normal.png "$w" "$h" --colour 255 0 0 0 0 || fail "pure red in the normal view"
    # An export is the image, whatever the viewport shows: the one right after the false-colour screenshot
    # is the one after the normal screenshot, byte for byte.
    cmp -s env_false_colour_view.png env_normal_view.png ||
      fail "an environment map exported after a false-colour screenshot differs from one after a normal one"
    ;;
  pipeline)
    cp "$data/pipeline_session.txt" .
    "${xvfb[@]}" "$skyeditor" --size 320x180 --script pipeline_session.txt || fail "editor exit code $?"
    "$skyeditor" render builtin:earth-sunset -o cli-cross.exr --projection cube --width 16 >/dev/null || fail "render"
    cmp -s cross.exr cli-cross.exr || fail "the exported cube map differs from render --projection cube"
    "$skyeditor" export-sh builtin:earth-sunset -o cli-sh.json >/dev/null || fail "export-sh"
    diff <(sed -n '/"irradiance"/,$p' sh.json) <(sed -n '/"irradiance"/,$p' cli-sh.json) >/dev/null ||
      fail "the exported SH coefficients differ from export-sh's"
    "$skyeditor" export builtin:earth-sunset --format unreal -o cli-sky.t3d 2>/dev/null >/dev/null || fail "export"
    cmp -s sky.t3d cli-sky.t3d || fail "the exported T3D differs from export --format unreal"
    grep -q "^import unreal$" sky.py || fail "sky.py is not the Python script"
    [ ! -e sky.txt ] || fail "a bad kind wrote a file"
    ;;
  *) fail "unknown case $case" ;;
esac
echo "ok: $case"
