#!/usr/bin/env bash
# A signal during `render`'s write: the temporary file goes, the old target stays, the exit status is
# the signal's. Polls for the temporary file of a 2048x2048 EXR (50 MB) and signals once it appears.
#   signal_check.sh SKYEDITOR SIGNAL      (SIGNAL: TERM or HUP; a background job ignores INT and QUIT)
# Prints "no OpenGL context" (the skip message) when render cannot run here.
set -u
bin=$1 sig=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
fail() { echo "FAIL: SIG$sig: $*"; exit 1; }
printf 'old' > out.exr
for attempt in 1 2 3; do
  "$bin" render builtin:earth-clear -o out.exr --width 2048 --height 2048 --projection equirect \
    --set /render/method=raymarch --set /render/view_samples=1 --set /render/light_samples=0 > log.txt 2>&1 &
  pid=$!
  seen=0
  while kill -0 "$pid" 2>/dev/null; do
    if compgen -G ".out.exr.tmp-*" > /dev/null; then
      kill -"$sig" "$pid"
      seen=1
      break
    fi
    sleep 0.002
  done
  wait "$pid"
  code=$?
  if grep -q "no OpenGL context" log.txt; then  # the skip pattern, a failure under SKY_REQUIRE_GL=1 (CI)
    cat log.txt
    [ "${SKY_REQUIRE_GL:-}" = 1 ] && fail "no OpenGL context and SKY_REQUIRE_GL=1"
    exit 0
  fi
  if [ "$seen" -eq 0 ]; then  # the write was over before a poll saw it: try again
    printf 'old' > out.exr
    continue
  fi
  expected=$((128 + $(kill -l "$sig")))
  [ "$code" -eq "$expected" ] || { cat log.txt; fail "exit status $code, expected $expected"; }
  [ "$(ls -A)" = "$(printf 'log.txt\nout.exr')" ] || fail "left: $(ls -A | tr '\n' ' ')"
  [ "$(cat out.exr)" = old ] || fail "the target changed"
  echo "ok: SIG$sig during the write left no temporary file and the old target"
  exit 0
done
fail "never saw the temporary file in 3 attempts (the write is too fast to catch here)"
