#!/usr/bin/env bash
# The editor under hostile input and faults, under xvfb-run in a fresh folder (also $XDG_CONFIG_HOME):
#   robustness.sh SKYEDITOR PRESETS_DIR CASE
# Cases: non_utf8_paths, name_is_an_edit, window_screenshot_failures, recent_files_not_regular (and imgui.ini),
# sizes_past_the_limit. Each asserts exit codes, messages and files; a hang fails through `timeout`.
# Exit 77 (skipped) only when xvfb-run is missing, and 1 then with SKY_REQUIRE_GL=1 (CI).
set -u
skyeditor=$1 presets=$2 case=$3
source "$(dirname "$0")/gui_common.sh"
fail() { echo "FAIL: $case: $*"; exit 1; }
# editor EXPECTED_CODE ARGS...: runs the editor at 64x64, prints its output into $output. The editor's
# exit code is printed inside xvfb-run, which can fail its own clean-up when a program exits at once.
editor() {
  local expected=$1
  shift
  output=$(timeout 120 xvfb-run -a -s "-screen 0 640x480x24" \
    sh -c '"$@"; echo "editor exit code $?"' sh "$skyeditor" --size 64x64 "$@" 2>&1)
  local code=$?
  printf '%s\n' "$output"
  [ "$code" -ne 124 ] || fail "timed out (a hang)"
  grep -q "^editor exit code $expected\$" <<<"$output" || fail "expected exit code $expected"
}

case $case in
  non_utf8_paths)
    latin=$(printf 'lat\xe9.json')
    saved=$(printf 'sav\xe9.json')
    cp "$presets/earth-sunset.json" "$latin"
    printf 'set /mie/g 0.7\nsave %s\nopen %s\nexpect /mie/g 0.8\nopen %s\nexpect /mie/g 0.7\n' \
      "$saved" "$latin" "$saved" > session.txt
    editor 0 "$latin" --script session.txt
    [ -s "$saved" ] || fail "the non-UTF-8 path was not saved"
    python3 -c "import json,sys; json.load(open(sys.argv[1]))" config/skyeditor/recent.json ||
      fail "recent.json is not valid JSON"
    ;;
  name_is_an_edit)
    cat > session.txt <<'SCRIPT'
set /name Renamed
expect-dirty true
undo
expect-dirty false
set /description dusty
expect-dirty true
undo
expect-dirty false
redo
save described.json
expect-dirty false
expect-fail set /name [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
expect-dirty false
SCRIPT
    editor 0 builtin:earth-clear --script session.txt
    grep -q '"description": "dusty"' described.json || fail "the description edit was not saved"
    ;;
  window_screenshot_failures)
    printf 'window-screenshot w.hdr\n' > hdr.txt
    editor 1 --script hdr.txt
    grep -q "hdr.txt:1: w.hdr: a window screenshot is a PNG" <<<"$output" || fail "no message for .hdr"
    [ ! -e w.hdr ] || fail "w.hdr written"
    printf 'window-screenshot /nonexistent-skyeditor-dir/w.png\nexpect-dirty false\n' > missing.txt
    editor 1 --script missing.txt
    grep -q "missing.txt:1: window screenshot failed: /nonexistent-skyeditor-dir/w.png" <<<"$output" ||
      fail "no message for an unwritable window screenshot"
    ;;
  recent_files_not_regular)
    cp "$presets/mars.json" mars.json
    mkdir -p config/skyeditor
    mkfifo config/skyeditor/recent.json
    editor 0 mars.json --frames 2
    rm config/skyeditor/recent.json
    ln -s /dev/zero config/skyeditor/recent.json
    editor 0 mars.json --frames 2
    # ImGui's layout file is read the same way (and a FIFO is not written to either).
    rm -f config/skyeditor/recent.json config/skyeditor/imgui.ini
    mkfifo config/skyeditor/imgui.ini
    editor 0 mars.json --frames 2
    [ -p config/skyeditor/imgui.ini ] || fail "the imgui.ini FIFO was replaced"
    grep -q "mars.json" config/skyeditor/recent.json || fail "recent.json not written"
    rm config/skyeditor/imgui.ini
    editor 0 mars.json --frames 2
    [ -f config/skyeditor/imgui.ini ] || fail "no imgui.ini written at the end"
    ;;
  sizes_past_the_limit)
    # Refused before any GL work, the editor and its document stay.
    cat > session.txt <<'SCRIPT'
set /mie/g 0.7
expect-fail export e.exr 16384 16384
expect-fail export e.exr 8192 8193
expect /mie/g 0.7
expect-dirty true
export small.hdr 16 8
SCRIPT
    editor 0 --script session.txt
    grep -q "8192x8193 is 67117056 pixels, more than the 67108864" <<<"$output" || fail "no size message"
    [ ! -e e.exr ] || fail "e.exr written"
    [ -s small.hdr ] || fail "the editor did not go on to export"
    ;;
  *) fail "unknown case" ;;
esac
echo "ok: $case"
