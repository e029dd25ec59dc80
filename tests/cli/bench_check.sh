#!/usr/bin/env bash
# Runs `skyeditor bench ARGS... --json` and checks the JSON: the keys, positive times, the sizes asked for,
# one frame report per timed frame (a --cold lut frame rebuilds the transmittance LUT); with --pass-wall
# the passes fit inside the frame and include the terrain mesh.
#   bench_check.sh SKYEDITOR EXPECTED_METHOD [BENCH ARGS...]
# The command's stderr is printed, so ctest can skip on "no OpenGL context".
set -u
bin=$1 method=$2
shift 2
json=$("$bin" bench "$@" --json)
code=$?
if [ "$code" -ne 0 ]; then
  echo "FAIL: exit code $code, expected 0"
  exit 1
fi
printf '%s\n' "$json"
BENCH_METHOD="$method" python3 -c '
import json, os, sys
d = json.load(sys.stdin)
for key in ("frame_ms", "wall_ms", "passes", "width", "height", "frames", "renderer", "method",
            "view_samples", "light_samples"):
    assert key in d, "missing key " + key
for key in ("frame_ms", "wall_ms", "width", "height", "frames"):
    assert isinstance(d[key], (int, float)) and d[key] > 0, key + " is not a positive number: " + repr(d[key])
assert d["passes"], "no passes"
for name, ms in d["passes"].items():
    assert isinstance(ms, (int, float)) and ms > 0, "pass " + name + " is not positive: " + repr(ms)
assert d["method"] == os.environ["BENCH_METHOD"], "method " + d["method"]
assert isinstance(d["renderer"], str) and d["renderer"], "empty renderer"
reports = d["frame_reports"]
assert len(reports) == d["frames"], "%d frame reports for %d frames" % (len(reports), d["frames"])
for report in reports:
    assert set(report) == {"ran", "skipped", "variant_key"}, "frame report keys " + repr(sorted(report))
    assert "sky" in report["ran"] or d["method"] == "floor", "no sky pass in " + repr(report["ran"])
    if d["method"] == "lut" and d["cold"]:
        assert "transmittance_lut" in report["ran"], "a cold frame without the transmittance LUT"
if d.get("pass_wall"):
    # Each pass timed between glFinish calls inside the frame: with one timed frame they add up to no more
    # than its wall time, and the terrain mesh (CPU) is among them when terrain is drawn.
    if d["frames"] == 1:
        assert sum(d["passes"].values()) <= d["wall_ms"], "passes %r exceed the frame %r" % (d["passes"], d["wall_ms"])
    if "terrain" in reports[-1]["ran"]:
        assert "terrain_mesh" in d["passes"], "no terrain_mesh in " + repr(sorted(d["passes"]))
print("ok")
' <<<"$json" || { echo "FAIL: bad JSON report"; exit 1; }
