add_test(NAME layering.includes
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh" "${PROJECT_SOURCE_DIR}")
add_test(NAME layering.detects_violations
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh" "${CMAKE_CURRENT_SOURCE_DIR}/fixture")
set_tests_properties(layering.includes PROPERTIES LABELS "layering;core")
# The fixture holds one violation per layer rule kind; both must be named.
set_tests_properties(layering.detects_violations PROPERTIES LABELS "layering;core"
  PASS_REGULAR_EXPRESSION "renderer/core/bad.h:2: layer 'renderer/core' may not include <nlohmann/json.hpp>\npresets/bad.cpp:2: layer 'presets' may not include <epoxy/gl.h>")
