#!/usr/bin/env bash
# Runs `skyeditor report` into fresh folders and checks what it wrote:
#   report_check.sh SKYEDITOR PNG_CHECK sweep    a small sweep, run twice
#   report_check.sh SKYEDITOR PNG_CHECK stability DOCUMENTED_CSV
#   report_check.sh SKYEDITOR PNG_CHECK documented PERFORMANCE_MD
# sweep: the CSV has a header and one row per configuration swept (3 view x 2 light counts of the raymarch,
# 2 LUT sample counts, 1 LUT scale), the error falls as the view samples grow (raymarch with the light march
# on, and lut), the error columns are identical across the two
# runs (the timings are not), report.md names the Pareto front, the plot has its size and is not blank.
# stability: every case of every configuration has 0 non-finite pixels and is not "failed", and its RMSE is
# within 25 % (+0.01 %) of the figure docs/limitations.md states (DOCUMENTED_CSV, one row per case and
# configuration; a case missing there, or there and not run, fails).
# documented: the default preset's LUT errors as docs/performance.md's Pareto table states them (lut 32,
# and with half-size LUTs; 320x180, 142 probes): RMSE and p95 within 10 % of the table's.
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
    documented=$4
    awk -F, '
      FNR == NR { if ($0 !~ /^#/ && $1 != "case") { want[$1 "," $2] = $3 } next }
      FNR > 1 {
        label = $3; gsub(/"/, "", label); key = $1 "," label; seen[key] = 1
        if (!(key in want)) { print "not documented: " key; bad = 1; next }
        d = $6 - want[key]; if (d < 0) d = -d
        if (d > 0.25 * want[key] + 1e-4) { printf "%s: RMSE %.4g %%, documented %.4g %%\n", key, 100 * $6, 100 * want[key]; bad = 1 }
      }
      END { for (key in want) if (!(key in seen)) { print "documented, not run: " key; bad = 1 } exit bad }
    ' "$documented" "$csv" || fail "the suite's errors are not the documented ones (docs/limitations.md)"
    ;;
  documented)
    doc=$4
    "$bin" report builtin:earth-clear -o "$dir" --frames 1 --view-samples 4 --light-samples 0 \
      --lut-view-samples 32 --lut-scales 0.5 2>&1 || fail "report exit code $?"
    csv=$dir/report.csv
    # A table row of the doc: "| lut 32 (the default) | 50.67 | 0.133 % | 0.232 % |" -> "0.133 0.232".
    row() { grep -F "| $1 |" "$doc" | head -1 | awk -F'|' '{ gsub(/[ %]/, "", $4); gsub(/[ %]/, "", $5); print $4, $5 }'; }
    check() {  # LABEL_IN_CSV DOC_LABEL
      read -r rmse p95 <<< "$(row "$2")"
      [ -n "$rmse" ] || fail "docs/performance.md has no row \"$2\""
      awk -F, -v label="\"$1\"" -v rmse="$rmse" -v p95="$p95" -v name="$2" '
        $1 == label { found = 1; r = 100 * $9; p = 100 * $11
          printf "%s: RMSE %.4g %% (documented %s %%), p95 %.4g %% (documented %s %%)\n", name, r, rmse, p, p95
          if (r > 1.1 * rmse || r < 0.9 * rmse || p > 1.1 * p95 || p < 0.9 * p95) bad = 1 }
        END { exit !found || bad }' "$csv" || fail "$2 is not as documented"
    }
    check "lut 32" "lut 32 (the default)"
    check "lut 32 (LUTs x0.5)" "lut 32, LUTs × 0.5"
    ;;
  *) fail "unknown mode $mode" ;;
esac
echo "ok: report $mode"
