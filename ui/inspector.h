// The inspector panel: one collapsible section per preset section, a control for every field of the
// field table (renderer/core/scene_fields.h) with its unit and range, coefficients as an HDR colour
// times a logarithmic scale with the raw per-km values beside, a reset per field, and the sun's
// time-of-day arc. It edits a copy of the scene and returns what happened; the app commits it.
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/core/scene.h"
#include "renderer/core/scene_fields.h"
#include "ui/field_names.h"

namespace sky::ui {

// The merge key of time-of-day edits (the slider and playing): consecutive ones are one undo step.
inline constexpr std::string_view kTimeOfDayMergeKey = "/sun/time_of_day";
// The range of the time-of-day playing speed, in hours of the day per second.
inline constexpr double kMinHoursPerSecond = 0.01;
inline constexpr double kMaxHoursPerSecond = 24.0;

struct InspectorState {
  bool playing = false;              // the time of day plays (the app advances it each frame)
  double hours_per_second = 1.0;     // its speed, in [kMinHoursPerSecond, kMaxHoursPerSecond]
  bool expand_all = false;           // open every section this frame ("Expand all", and tests)
  // The open sections ("sun"): the inspector records them each frame and sets `sections_changed` when
  // one opens or closes (the app remembers them across runs); `apply_sections` opens and closes the
  // headers to match them on the next frame (the remembered state at start, a script's `section`).
  std::set<std::string> open_sections = {"sun", "camera"};
  bool apply_sections = false;
  bool sections_changed = false;
};

struct InspectorResult {
  bool changed = false;       // `scene` was modified this frame
  std::string merge_key;      // the edited field's pointer: consecutive edits of it are one undo step
  bool edit_finished = false;  // a control was released after an edit: the undo step is complete
  std::vector<std::string> messages;  // clamped values, for the status line
  bool reset_camera = false;          // "Preset camera" was pressed: the app restores the opened camera
  std::string copy_section;   // a section's Copy was pressed ("mie"): the app puts its JSON on the clipboard
  std::string paste_section;  // a section's Paste was pressed: the app pastes the clipboard into it
};

// Draws the inspector into the current ImGui window. A field's R goes back to its value in `opened`
// (the document as it was opened); R's right-click menu to its value in `defaults`.
InspectorResult DrawInspector(core::Scene& scene, const core::Scene& opened, const core::Scene& defaults,
                              InspectorState& state);

// Sets `field` of `scene` to its value in `source` (the inspector's R, the script's reset).
void ResetField(const core::FieldDescriptor& field, core::Scene& scene, const core::Scene& source);

// The preset's name and description as text fields at the top of the inspector.
struct PresetTextEdit {
  bool name_changed = false;
  bool description_changed = false;
  std::string name;
  std::string description;
  bool finished = false;  // a field lost focus after an edit: the undo step is complete
};
PresetTextEdit DrawPresetText(const std::string& name, const std::string& description);

// Why a field's control is disabled by another one in `scene` ("no Mie scattering or absorption"), or
// empty when it is enabled.
std::string DisabledReason(const core::FieldDescriptor& field, const core::Scene& scene);

// A coefficient-like colour (1/km, or the sun's irradiance) is edited as colour x scale; an albedo
// (range [0, 1]) as a plain colour.
bool EditsAsColorScale(const core::FieldDescriptor& field);

}  // namespace sky::ui
