// The editor's File > Export entries for other pipelines: a cube map (app/io/cube_capture.h), the SH
// irradiance (app/io/sh_export.h) and Unreal's SkyAtmosphere (app/io/unreal_export.h), the same code as the
// command line's.
#pragma once

#include <string>

#include "renderer/core/result.h"
#include "renderer/sky_renderer.h"

namespace sky::app {

enum class PipelineExport {
  kCubeMap,  // horizontal cross, `size` pixels a face; .png, .hdr or .exr
  kSh,       // JSON, as skyeditor export-sh
  kUnreal,   // .py: the editor script (export --format unreal-python); anything else: T3D (--format unreal)
};

struct PipelineExportResult {
  core::Result result;  // the error names the path
  std::string status;   // what was written, for the status line
};

// `name` is the document's name for the SH document's "preset" field.
PipelineExportResult ExportForPipeline(render::SkyRenderer& renderer, const core::Scene& scene,
                                       const std::string& name, PipelineExport kind, const std::string& path,
                                       int size);

}  // namespace sky::app
