# The layer rules of architecture.md and app/CMakeLists.txt, checked on the tree; and the checker itself on a
# fixture that breaks one rule for core, presets and each of app/'s libraries (each must be named, with exit
# code 1), next to includes that are allowed (none of them may be named): the renderer from analysis, atomic
# writes from io, app/editor/editor.h from the command line, GLFW from the editor, the command line from
# app/main.cpp.
add_test(NAME layering.includes
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh" "${PROJECT_SOURCE_DIR}")
add_test(NAME layering.detects_violations
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/cli/expect.sh" 1
    "^renderer/core/bad.h:2: layer 'renderer/core' may not include <nlohmann/json.hpp>$"
    "^presets/bad.cpp:2: layer 'presets' may not include <epoxy/gl.h>$"
    "^app/analysis/bad.h:2: layer 'app/analysis' may not include <app/cli/commands.h>$"
    "^app/io/bad.cpp:2: layer 'app/io' may not include <app/analysis/report.h>$"
    "^app/cli/bad.cpp:3: layer 'app/cli' may not include <app/editor/editor_script.h>$"
    "^app/editor/bad.cpp:3: layer 'app/editor' may not include <app/cli/scene_options.h>$"
    "^app/main.cpp:3: layer 'app' may not include <GLFW/glfw3.h>$"
    "!^app/analysis/bad.h:3:" "!^app/io/bad.cpp:3:" "!^app/cli/bad.cpp:2:" "!^app/editor/bad.cpp:2:"
    "!^app/main.cpp:2:" "!^app/(analysis|io|cli|editor)/bad[.a-z]+:[0-9]+: layer 'app'"
    -- bash "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh" "${CMAKE_CURRENT_SOURCE_DIR}/fixture")
add_test(NAME layering.missing_root_fails
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/cli/expect.sh" 2 "does not exist"
    -- bash "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh" "${CMAKE_CURRENT_BINARY_DIR}/no-such-root")
set_tests_properties(layering.includes layering.detects_violations layering.missing_root_fails
  PROPERTIES LABELS "layering;core")
