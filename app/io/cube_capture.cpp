// Cube-map rendering into files; see cube_capture.h.
#include "app/io/cube_capture.h"

#include <array>
#include <exception>
#include <filesystem>
#include <optional>

#include "app/io/cube_map.h"
#include "presets/atomic_file.h"

namespace sky::app {

std::vector<std::string> CubeFacePaths(const std::string& path) {
  const std::filesystem::path base(path);
  std::vector<std::string> paths;
  for (const CubeFace face : kCubeFaces) {
    std::filesystem::path face_path = base;
    face_path.replace_filename(base.stem().string() + "_" + CubeFaceSuffix(face) + base.extension().string());
    paths.push_back(face_path.string());
  }
  return paths;
}

core::Result RenderCubeMapFiles(render::SkyRenderer& renderer, const core::Scene& scene, int size,
                                CubeLayout layout, const std::string& path,
                                std::vector<std::string>* written) {
  const std::optional<ImageFormat> format = ImageFormatFromPath(path);
  if (!format) return core::Result::Error(path + ": unknown image extension (use .png, .hdr or .exr)");
  const bool linear = IsLinear(*format);
  std::array<std::vector<float>, 6> linear_faces;
  std::array<std::vector<std::uint8_t>, 6> display_faces;
  try {
    for (std::size_t f = 0; f < 6; ++f) {
      const CubeFaceView view = CubeFaceCamera(kCubeFaces[f]);
      core::Scene face_scene = scene;
      face_scene.camera.yaw_deg = view.yaw_deg;
      face_scene.camera.pitch_deg = view.pitch_deg;
      face_scene.camera.fov_y_deg = kCubeFaceFovDeg;
      face_scene.terrain.enabled = false;
      renderer.Render(face_scene, size, size, render::Projection::kPerspective);
      if (linear) {
        linear_faces[f] = renderer.ReadLinearRgba();
        MirrorRows<float>(linear_faces[f], size, size);
      } else {
        display_faces[f] = renderer.ReadDisplayRgba8();
        MirrorRows<std::uint8_t>(display_faces[f], size, size);
      }
    }
  } catch (const std::exception& error) {
    return core::Result::Error(std::string("rendering failed: ") + error.what());
  }

  const auto encode = [&](std::span<const float> rgba, std::span<const std::uint8_t> rgba8, int width,
                          int height) {
    switch (*format) {
      case ImageFormat::kPng:
        return EncodePng(rgba8, width, height);
      case ImageFormat::kHdr:
        return EncodeHdr(rgba, width, height);
      case ImageFormat::kExr:
        return EncodeExr(rgba, width, height);
    }
    return EncodedImage{{}, "unknown format"};
  };
  std::vector<std::pair<std::string, EncodedImage>> files;
  if (layout == CubeLayout::kCross) {
    const std::vector<float> cross = linear ? AssembleCross(linear_faces, size, 0.0f) : std::vector<float>();
    const std::vector<std::uint8_t> cross8 =
        linear ? std::vector<std::uint8_t>() : AssembleCross(display_faces, size, std::uint8_t{0});
    files.emplace_back(path, encode(cross, cross8, size * kCrossColumns, size * kCrossRows));
  } else {
    const std::vector<std::string> paths = CubeFacePaths(path);
    for (std::size_t f = 0; f < 6; ++f)
      files.emplace_back(paths[f], encode(linear_faces[f], display_faces[f], size, size));
  }
  for (const auto& [file, image] : files) {
    if (!image.Ok()) return core::Result::Error(file + ": " + image.error);
  }
  for (const auto& [file, image] : files) {
    const presets::WriteResult result = presets::WriteFileAtomically(file, image.bytes);
    if (!result.Ok()) return core::Result::Error(result.error);
    written->push_back(file);
  }
  return core::Result::Ok();
}

}  // namespace sky::app
