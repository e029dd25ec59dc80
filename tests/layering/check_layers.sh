#!/usr/bin/env bash
# Fails when a layer's folder includes what architecture.md forbids it (usage: check_layers.sh ROOT).
set -uo pipefail
root="$1"
status=0
scanned=0
for required in renderer/core presets; do
  [ -d "$root/$required" ] || { echo "layering: $root/$required does not exist"; exit 2; }
done

# folder : forbidden include pattern (extended regex on the header path)
rules=(
  "renderer/core:^(epoxy/|GL/|GLES|EGL/|GLFW/|imgui|nlohmann/|presets/|renderer/gl/|renderer/[a-z_]+\.h|ui/|app/)"
  "presets:^(epoxy/|GL/|GLES|EGL/|GLFW/|imgui|renderer/gl/|renderer/[a-z_]+\.h|ui/|app/)"
  "renderer/gl:^(GLFW/|imgui|nlohmann/|presets/|renderer/core/|ui/|app/)"
  "renderer:^(GLFW/|imgui|nlohmann/|presets/|ui/|app/)"
  "ui:^(epoxy/|GL/|GLES|EGL/|GLFW/|nlohmann/|presets/|renderer/gl/|renderer/[a-z_]+\.h|app/|fstream)"
)

for rule in "${rules[@]}"; do
  folder="${rule%%:*}"
  pattern="${rule#*:}"
  [ -d "$root/$folder" ] || continue
  # For renderer/, only its own files (sub-layers have their own rules).
  depth=()
  [ "$folder" = "renderer" ] && depth=(-maxdepth 1)
  while IFS= read -r file; do
    scanned=$((scanned + 1))
    while IFS= read -r line; do
      header="$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]([^>"]+)[>"].*/\1/' <<<"${line#*:}")"
      if [[ "$header" =~ $pattern ]]; then
        echo "${file#"$root"/}:${line%%:*}: layer '$folder' may not include <$header>"
        status=1
      fi
    done < <(grep -nE '^[[:space:]]*#[[:space:]]*include' "$file")
  done < <(find "$root/$folder" "${depth[@]}" -type f \( -name '*.h' -o -name '*.hpp' -o -name '*.cpp' -o -name '*.glsl' \))
done

if [ "$scanned" -eq 0 ]; then
  echo "layering: no source files found under $root"
  exit 2
fi
[ "$status" -eq 0 ] && echo "layering: all includes allowed in $scanned files"
exit "$status"
