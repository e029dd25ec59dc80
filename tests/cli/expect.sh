#!/usr/bin/env bash
# Runs a command and checks its exit code and its output (stdout and stderr together):
#   expect.sh EXIT_CODE REGEX... -- COMMAND [ARGS...]
# Every REGEX (grep -E, matched per line) must match some line; one starting with '!' must match none.
set -u
if [ $# -lt 3 ]; then
  echo "usage: expect.sh EXIT_CODE REGEX... -- COMMAND [ARGS...]" >&2
  exit 2
fi
expected_code=$1
shift
regexes=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  regexes+=("$1")
  shift
done
if [ $# -lt 2 ]; then
  echo "expect.sh: expected -- and a command after the regexes" >&2
  exit 2
fi
shift

output=$("$@" 2>&1)
code=$?

failed=0
if [ "$code" -ne "$expected_code" ]; then
  echo "FAIL: exit code $code, expected $expected_code"
  failed=1
fi
for regex in "${regexes[@]}"; do
  if [ "${regex:0:1}" = "!" ]; then
    if grep -Eq -- "${regex:1}" <<<"$output"; then
      echo "FAIL: output matches the forbidden /${regex:1}/"
      failed=1
    fi
  elif ! grep -Eq -- "$regex" <<<"$output"; then
    echo "FAIL: output does not match /$regex/"
    failed=1
  fi
done
if [ "$failed" -ne 0 ]; then
  echo "command: $*"
  echo "--- output ---"
  printf '%s\n' "$output"
  exit 1
fi
