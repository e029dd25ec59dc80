// File > Export for other pipelines; see pipeline_export.h.
#include "app/editor/pipeline_export.h"

#include <exception>
#include <vector>

#include "app/io/cube_capture.h"
#include "app/io/sh_export.h"
#include "app/io/unreal_export.h"
#include "presets/atomic_file.h"

namespace sky::app {

PipelineExportResult ExportForPipeline(render::SkyRenderer& renderer, const core::Scene& scene,
                                       const std::string& name, PipelineExport kind, const std::string& path,
                                       int size) {
  PipelineExportResult result;
  switch (kind) {
    case PipelineExport::kCubeMap: {
      std::vector<std::string> written;
      result.result = RenderCubeMapFiles(renderer, scene, size, CubeLayout::kCross, path, &written);
      result.status = "cube map " + path + " (" + std::to_string(size) +
                      " pixels a face, horizontal cross, " + "OpenGL +X -X +Y -Y +Z -Z)";
      break;
    }
    case PipelineExport::kSh: {
      constexpr int kMapWidth = 256;
      try {
        const ShRgb radiance = RenderShRadiance(renderer, scene, kMapWidth);
        const presets::WriteResult written =
            presets::WriteFileAtomically(path, ShIrradianceJson(name, radiance, kMapWidth, kMapWidth / 2));
        if (!written.Ok()) result.result = core::Result::Error(written.error);
      } catch (const std::exception& error) {
        result.result = core::Result::Error(std::string("rendering failed: ") + error.what());
      }
      result.status = "SH irradiance " + path + " (order 2, JSON)";
      break;
    }
    case PipelineExport::kUnreal: {
      const UnrealExport exported = ToUnreal(scene);
      const bool python = path.size() >= 3 && path.compare(path.size() - 3, 3, ".py") == 0;
      const presets::WriteResult written = presets::WriteFileAtomically(
          path, python ? FormatUnrealPython(exported.component) : FormatUnrealT3d(exported.component));
      if (!written.Ok()) result.result = core::Result::Error(written.error);
      result.status = "Unreal SkyAtmosphere " + path +
                      (python ? " (editor Python script)" : " (T3D properties)") +
                      (exported.warnings.empty() ? ""
                                                 : "; " + std::to_string(exported.warnings.size()) +
                                                       " warning(s), first: " + exported.warnings.front());
      break;
    }
  }
  return result;
}

}  // namespace sky::app
