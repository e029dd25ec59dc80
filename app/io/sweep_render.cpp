// Rendering a sweep frame by frame (app/io/sweep_render.h).
#include "app/io/sweep_render.h"

#include <filesystem>
#include <system_error>

#include "app/io/capture.h"
#include "renderer/core/scene_fields.h"

namespace sky::app {
namespace {

bool IsLutPass(const std::string& pass) {
  return pass == render::kTransmittancePass || pass == render::kMultipleScatteringPass ||
         pass == render::kSkyViewPass || pass == render::kAerialPerspectivePass;
}

}  // namespace

SweepRender::SweepRender(presets::Preset preset, Sweep sweep, std::string pattern, int width, int height,
                         render::Projection projection)
    : preset_(std::move(preset)),
      sweep_(std::move(sweep)),
      pattern_(std::move(pattern)),
      width_(width),
      height_(height),
      projection_(projection) {}

SweepFrame SweepRender::Step(render::SkyRenderer& renderer) {
  SweepFrame frame;
  frame.index = next_++;
  frame.value = SweepValue(sweep_, frame.index);
  frame.path = FrameFileName(pattern_, frame.index);
  const presets::LoadResult applied = ApplySweepValue(preset_, sweep_, frame.value);
  if (!applied.Ok()) {
    frame.result = core::Result::Error(presets::JoinDiagnostics(applied.diagnostics));
    return frame;
  }
  const std::filesystem::path folder = std::filesystem::path(frame.path).parent_path();
  if (!folder.empty()) {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) {
      frame.result = core::Result::Error(folder.string() + ": " + error.message());
      return frame;
    }
  }
  frame.result = RenderImageFile(renderer, applied.preset->scene, width_, height_, projection_, frame.path);
  for (const std::string& pass : renderer.report().skipped) {
    if (IsLutPass(pass) && built_.contains(pass)) frame.reused.push_back(pass);
  }
  for (const std::string& pass : renderer.report().ran) {
    if (IsLutPass(pass)) built_.insert(pass);
  }
  return frame;
}

std::string SweepRender::Progress(const SweepFrame& frame) const {
  std::string line = "frame " + std::to_string(frame.index + 1) + "/" + std::to_string(sweep_.count) + " " +
                     sweep_.pointer + "=" + core::FormatNumber(frame.value) + " -> " + frame.path;
  if (!frame.result) return line + ": " + frame.result.error();
  line += " (LUTs reused:";
  for (const std::string& pass : frame.reused) line += " " + pass;
  return line + (frame.reused.empty() ? " none)" : ")");
}

}  // namespace sky::app
