#!/usr/bin/env bash
# Installs the Debian packages skyeditor builds and tests with, only those that are missing.
# libegl-mesa0 and libgl1-mesa-dri are named because --no-install-recommends leaves Mesa's EGL vendor
# library and its software rasterizer (llvmpipe, the tests' GL) out on a bare machine.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libglm-dev nlohmann-json3-dev libboost-dev libcli11-dev libgtest-dev libbenchmark-dev
  libglfw3-dev libimgui-dev libstb-dev libegl-dev libepoxy-dev libtinyexr-dev
  libegl-mesa0 libgl1-mesa-dri
  xvfb xauth
  clang libclang-rt-14-dev
  libxml2-utils
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]} == 0)) && exit 0

echo "skyeditor: installing missing packages: ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
