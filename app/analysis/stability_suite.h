// The stability study's fixed suite of stiff and extreme scenes (`skyeditor report --stability`):
// each a scene, what it stresses, and the error bound a method must stay under there.
#pragma once

#include <string>
#include <vector>

#include "renderer/core/scene.h"

namespace sky::app {

struct StabilityCase {
  std::string name;         // "scale-height-1m"
  std::string description;  // what it stresses
  core::Scene scene;
  double max_rmse;          // the usual level: a relative RMSE above it is flagged
  // A documented limitation (docs/limitations.md): errors above max_rmse but at most this are reported
  // as "limitation"; above it the case fails. 0 when there is none.
  double limitation_rmse = 0.0;
};

// "ok", "limitation" (above the usual level, within the documented limitation), "failed" (above both, or
// any non-finite pixel).
std::string StabilityStatus(const StabilityCase& stability_case, double rmse, int non_finite);

// The suite (issue 6): a 0.001 km scale height, optical depth above 100 along the view (dense haze),
// g = 0.999 toward and away from the sun, the sun at 0, -6 and -18 degrees, a camera on the ground,
// inside the terrain, at the top of the atmosphere and far in space, a ray grazing the planet, a 1 km
// and a 1e6 km planet, vacuum, a very bright sun at -10 EV and a dim one at +10 EV.
std::vector<StabilityCase> StabilitySuite();

}  // namespace sky::app
