#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time on its committed seeds (ctest -L fuzz):
#   run_fuzzer.sh FUZZER NAME SECONDS WORK_DIR SEED_DIR...
# New inputs go to a fresh WORK_DIR/NAME (never into the source tree). A crash or a broken property
# fails the test and leaves the input in WORK_DIR/artifacts: add it to tests/fuzz/regressions/NAME/,
# where tests/fuzz/fuzz_replay_test.cpp replays it under g++ on every run.
set -u
fuzzer=$1 name=$2 seconds=$3 work=$4
shift 4
rm -rf "$work/$name"
mkdir -p "$work/$name" "$work/artifacts"
"$fuzzer" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/$name-" "$work/$name" "$@" 2>&1 | grep -Ev '^#[0-9]+.*(NEW|REDUCE|pulse)' | tail -40
code=${PIPESTATUS[0]}
if [ "$code" -ne 0 ]; then
  echo "FAIL: $name fuzzer exit code $code; the input is in $work/artifacts:"
  ls -l "$work/artifacts" | grep -- "$name-"
  echo "add it to tests/fuzz/regressions/$name/ once fixed, so that the replay test keeps it fixed"
  exit 1
fi
echo "ok: $name fuzzed for $seconds s"
