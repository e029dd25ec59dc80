#!/usr/bin/env bash
# Runs `skyeditor report` into fresh folders and checks what it wrote:
#   report_check.sh SKYEDITOR PNG_CHECK sweep    a small sweep, run twice
#   report_check.sh SKYEDITOR PNG_CHECK stability
# sweep: the CSV has a header and one row per configuration swept (3 view x 2 light counts of the raymarch,
# 2 LUT sample counts, 1 LUT scale), the error falls as the view samples grow (raymarch with the light march
# on, and lut), the error columns are identical across the two
# runs (the timings are not), report.md names the Pareto front, the plot has its size and is not blank.
# stability: every case of every configuration has 0 non-finite pixels and is not "failed".
# The command's output is printed, so ctest can skip on "no OpenGL context".
set -u
bin=$1 png_check=$2 mode=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

case $mode in
  sweep)
    for run in 1 2; do
      "$bin" report builtin:earth-clear -o "$dir/run$run" --width 64 --height 36 --frames 1 \
        --view-samples 4,16,64 --light-samples 0,8 --lut-view-samples 4,32 --lut-scales 0.5 2>&1 ||
        fail "report exit code $?"
    done
    csv=$dir/run1/report.csv
    [ -f "$csv" ] || fail "no report.csv"
    head -1 "$csv" | grep -q "frame_ms" || fail "no header naming frame_ms"
    rows=$(($(wc -l < "$csv") - 1))
    [ "$rows" -eq 9 ] || fail "$rows rows, expected 9 (6 raymarch, 3 lut)"
    columns=$(head -1 "$csv" | awk -F, '{print NF}')
    awk -F, -v n="$columns" 'NR > 1 && NF != n { exit 1 }' "$csv" || fail "a row has a different column count"
    # Errors (rmse_rel, column 9) with 8 light samples: 4 > 16 > 64 view samples.
    awk -F, 'NR > 1 && $4 == 8 { e[$3] = $9 } END { exit !(e[4] > e[16] && e[16] > e[64]) }' "$csv" ||
      fail "the error does not fall as view samples grow: $(awk -F, '$4 == 8 {print $3, $9}' "$csv" | tr '\n' ' ')"
    awk -F, 'NR > 1 && $2 == "lut" && $1 !~ /LUTs/ { e[$3] = $9 } END { exit !(e[4] > e[32]) }' "$csv" ||
      fail "the LUT method's error does not fall from 4 to 32 samples"
    # Columns 8 to 14 (probes and errors) are deterministic; 6 and 7 are timings.
    cut -d, -f1-5,8-14 "$dir/run1/report.csv" > "$dir/a.txt"
    cut -d, -f1-5,8-14 "$dir/run2/report.csv" > "$dir/b.txt"
    cmp -s "$dir/a.txt" "$dir/b.txt" || fail "error columns differ between runs: $(diff "$dir/a.txt" "$dir/b.txt" | head -4)"
    grep -q "Pareto" "$dir/run1/report.md" || fail "report.md has no Pareto front"
    grep -q "under an error budget" "$dir/run1/report.md" || fail "report.md has no budgets"
    "$png_check" "$dir/run1/error_vs_time.png" 1200 800 || fail "error_vs_time.png"
    ;;
  stability)
    "$bin" report --stability -o "$dir" --width 48 --height 27 --frames 1 2>&1 || fail "report exit code $?"
    csv=$dir/stability.csv
    [ -f "$csv" ] || fail "no stability.csv"
    [ -f "$dir/stability.md" ] || fail "no stability.md"
    rows=$(($(wc -l < "$csv") - 1))
    [ "$rows" -ge 51 ] || fail "$rows rows, expected at least 17 cases x 3 configurations"
    awk -F, 'NR > 1 && $10 != 0 { print "non-finite: " $0; bad = 1 } END { exit bad }' "$csv" || fail "non-finite pixels"
    awk -F, 'NR > 1 && $NF == "failed" { print "failed: " $0; bad = 1 } END { exit bad }' "$csv" || fail "a case failed"
    ;;
  *) fail "unknown mode $mode" ;;
esac
echo "ok: report $mode"
