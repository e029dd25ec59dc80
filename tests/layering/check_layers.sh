#!/usr/bin/env bash
# Fails when a layer's folder includes what architecture.md forbids it (usage: check_layers.sh ROOT).
set -uo pipefail
root="$1"
status=0
scanned=0
for required in renderer/core presets; do
  [ -d "$root/$required" ] || { echo "layering: $root/$required does not exist"; exit 2; }
done

# folder : forbidden include pattern [: allowed pattern] (extended regexes on the header path; a header that
# matches the allowed pattern passes even when it matches the forbidden one)
rules=(
  "renderer/core:^(epoxy/|GL/|GLES|EGL/|GLFW/|imgui|nlohmann/|presets/|renderer/gl/|renderer/[a-z_]+\.h|ui/|app/)"
  "presets:^(epoxy/|GL/|GLES|EGL/|GLFW/|imgui|renderer/gl/|renderer/[a-z_]+\.h|ui/|app/)"
  "renderer/gl:^(GLFW/|imgui|nlohmann/|presets/|renderer/core/|ui/|app/)"
  "renderer:^(GLFW/|imgui|nlohmann/|presets/|ui/|app/)"
  "ui:^(epoxy/|GL/|GLES|EGL/|GLFW/|nlohmann/|presets/|renderer/gl/|renderer/[a-z_]+\.h|app/|fstream)"
  # app/ (app/CMakeLists.txt): analysis and io sit on core and the renderer, side by side, and know nothing
  # of the editor, the command line or each other; analysis writes no files. The editor knows nothing of the
  # command line; the command line reaches the editor only through app/editor/editor.h (RunEditor). Only the
  # editor has GLFW and ImGui. app/ itself (main.cpp, command.h) sees only the command line.
  "app/analysis:^(GLFW/|imgui|backends/|CLI/|nlohmann/|presets/|ui/|app/(io|cli|editor)/|app/[a-z_]+\.h|fstream)"
  "app/io:^(GLFW/|imgui|backends/|CLI/|ui/|app/(analysis|cli|editor)/|app/[a-z_]+\.h)"
  "app/editor:^(CLI/|app/cli/)"
  "app/cli:^(GLFW/|imgui|backends/|ui/|app/editor/):^app/editor/editor\.h$"
  "app:^(epoxy/|GL/|GLES|EGL/|GLFW/|imgui|backends/|CLI/|ui/|renderer/|presets/|app/(analysis|io|editor)/)"
)

for rule in "${rules[@]}"; do
  folder="${rule%%:*}"
  rest="${rule#*:}"
  pattern="${rest%%:*}"
  allowed=""
  [ "$rest" != "$pattern" ] && allowed="${rest#*:}"
  [ -d "$root/$folder" ] || continue
  # For renderer/ and app/, only their own files (sub-layers have their own rules).
  depth=()
  [ "$folder" = "renderer" ] || [ "$folder" = "app" ] && depth=(-maxdepth 1)
  while IFS= read -r file; do
    scanned=$((scanned + 1))
    while IFS= read -r line; do
      header="$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]([^>"]+)[>"].*/\1/' <<<"${line#*:}")"
      if [[ "$header" =~ $pattern ]] && ! { [ -n "$allowed" ] && [[ "$header" =~ $allowed ]]; }; then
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
