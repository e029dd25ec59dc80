# Sourced by the editor tests (run_gui.sh, robustness.sh): without xvfb-run, skip (exit 77), or fail under
# SKY_REQUIRE_GL=1 (CI); then a fresh temporary folder, removed at exit, as the working directory and as
# $XDG_CONFIG_HOME's and $XDG_CACHE_HOME's parent ($work).
if ! command -v xvfb-run >/dev/null; then
  if [ "${SKY_REQUIRE_GL:-}" = 1 ]; then
    echo "FAIL: xvfb-run not found (scripts/install_deps.sh installs xvfb) and SKY_REQUIRE_GL=1"
    exit 1
  fi
  echo "xvfb-run not found (scripts/install_deps.sh installs xvfb): skipped"
  exit 77
fi
work=$(mktemp -d /tmp/skyeditor-gui.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
export XDG_CONFIG_HOME="$work/config"
export XDG_CACHE_HOME="$work/cache"  # the preset browser's thumbnails
