#!/usr/bin/env bash
# Installs missing packages, builds and runs the whole ctest suite.
#   ./test.sh              Release build under build/
#   ./test.sh --sanitize   Debug build with AddressSanitizer + UndefinedBehaviorSanitizer under build-sanitize/
# Extra arguments after the mode go to ctest (e.g. ./test.sh -L core).
set -euo pipefail
root="$(cd "$(dirname "$0")" && pwd)"
mode=release
if [ "${1:-}" = "--sanitize" ]; then mode=sanitize; shift; fi
"$root/scripts/install_deps.sh"
dir="$("$root/scripts/build.sh" "$mode")"
cd "$root/$dir"
# intercept_tls_get_addr=0: the sanitizer runtime of GCC <= 13 (Debian 12's 12) takes a dynamic TLS block
# (Mesa's llvmpipe, dlopen'ed) that malloc happened to place at a given offset in its page for a glibc 2.19
# header and reads garbage through it, and LeakSanitizer's tracer then dies at exit ("Tracer caught signal
# 11") after the test has passed: 1 process in 934 in a fresh-clone CI run (docs/testing.md). The blocks
# stay reachable for the leak check through the heap (the thread's DTV points at them).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0}"
# Sanitizer runs compile their shaders without Mesa's disk cache: LeakSanitizer's exit-time check stops every
# thread, and its tracer crashed ("Tracer caught signal 11") when the cache's writer thread was still storing
# a shader compiled by the process (docs/testing.md). Costs a compile per variant per test process.
if [ "$mode" = sanitize ]; then export MESA_SHADER_CACHE_DISABLE="${MESA_SHADER_CACHE_DISABLE:-true}"; fi
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --output-on-failure -j"$(nproc)" "$@"
