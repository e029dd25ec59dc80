#!/usr/bin/env bash
# Installs missing packages, builds the Release editor under build/ and runs it with the given arguments.
set -euo pipefail
root="$(cd "$(dirname "$0")" && pwd)"
"$root/scripts/install_deps.sh"
dir="$("$root/scripts/build.sh" release)"
exec "$root/$dir/skyeditor" "$@"
