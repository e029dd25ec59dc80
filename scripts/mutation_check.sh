#!/usr/bin/env bash
# The mutation check (docs/testing.md), run by hand, not in CI: scales one term of the renderer at a time
# (never the CPU reference), rebuilds, runs the GL-side tests and lists which fail; every mutation must make
# at least one fail. Works on the checkout it is in and restores each file (git checkout) afterwards.
#   scripts/mutation_check.sh [BUILD_DIR]   (default build/, configured by scripts/build.sh release)
# Prints one Markdown table row per mutation; exits 1 when a mutation fails no test.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[ -z "$(git status --porcelain -- resources renderer)" ] || { echo "resources/ or renderer/ has local changes" >&2; exit 2; }

# name | file | sed expression (must change the file)
mutations=(
  "Rayleigh phase x1.006|resources/shaders/atmosphere_common.glsl|s|return 3.0 / (16.0 \* kPi) \* (1.0 + c \* c);|return 1.006 * 3.0 / (16.0 * kPi) * (1.0 + c * c);|"
  "Mie phase x1.02|resources/shaders/atmosphere_common.glsl|s|^\(  return \)\(.*k32);\)$|\11.02 * \2|"
  "Mie g x1.01|renderer/sky_params.cpp|s|std::clamp(atmosphere.mie.g,|std::clamp(1.01 * atmosphere.mie.g,|"
  "ozone absorption x1.05|renderer/sky_params.cpp|s|Vec4(atmosphere.ozone.absorption_per_km,|Vec4(1.05 * atmosphere.ozone.absorption_per_km,|"
  "Rayleigh scattering x1.005|renderer/sky_params.cpp|s|Vec4(atmosphere.rayleigh.scattering_per_km,|Vec4(1.005 * atmosphere.rayleigh.scattering_per_km,|"
  "Mie scattering x1.005|renderer/sky_params.cpp|s|Vec4(atmosphere.mie.scattering_per_km, atmosphere.mie.scale|Vec4(1.005 * atmosphere.mie.scattering_per_km, atmosphere.mie.scale|"
)

status=0
echo "| mutation | failing tests | of them |"
echo "| --- | ---: | --- |"
for entry in "${mutations[@]}"; do
  IFS='|' read -r name file expression <<< "$entry"
  expression=${entry#*|*|}
  cp "$file" "$file.orig"
  sed -i "$expression" "$file"
  if cmp -s "$file" "$file.orig"; then
    echo "| $name | the mutation did not apply to $file | |"
    rm "$file.orig"; status=1; continue
  fi
  rm "$file.orig"
  if ! cmake --build "$build" >/dev/null 2>&1; then
    echo "| $name | does not build | |"
    git checkout -- "$file"; status=1; continue
  fi
  (cd "$build" && ctest -L gl -E '^gl33\.' -j"$(nproc)" >/dev/null 2>&1)
  failed_log="$build/Testing/Temporary/LastTestsFailed.log"
  count=0; names=""
  if [ -f "$failed_log" ]; then
    count=$(wc -l < "$failed_log")
    names=$(cut -d: -f2 "$failed_log" | sed 's/ *#.*//; s/^Scenes\///; s/\.MatchesCpuReference//' | head -12 | tr '\n' ' ')
    rm -f "$failed_log"
  fi
  echo "| $name | $count | $names |"
  [ "$count" -gt 0 ] || status=1
  git checkout -- "$file"
done
cmake --build "$build" >/dev/null 2>&1
exit $status
