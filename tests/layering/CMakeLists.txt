# The layer rules of architecture.md, checked on the tree; and the checker itself on a fixture that
# breaks one rule for core and one for presets (both must be named, with exit code 1).
add_test(NAME layering.includes
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh" "${PROJECT_SOURCE_DIR}")
add_test(NAME layering.detects_violations
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/cli/expect.sh" 1
    "^renderer/core/bad.h:2: layer 'renderer/core' may not include <nlohmann/json.hpp>$"
    "^presets/bad.cpp:2: layer 'presets' may not include <epoxy/gl.h>$"
    -- bash "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh" "${CMAKE_CURRENT_SOURCE_DIR}/fixture")
add_test(NAME layering.missing_root_fails
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/cli/expect.sh" 2 "does not exist"
    -- bash "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh" "${CMAKE_CURRENT_BINARY_DIR}/no-such-root")
set_tests_properties(layering.includes layering.detects_violations layering.missing_root_fails
  PROPERTIES LABELS "layering;core")
