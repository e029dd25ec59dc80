// Decodes the linear images `skyeditor render` writes (Radiance HDR, OpenEXR) and checks their pixels:
//   linear_image_check reference IMAGE TOLERANCE PRESET [--set POINTER=VALUE]...
//     an equirect image against the CPU oracle (render::ExpectedRadiance, single scattering, no sun disk) of
//     PRESET with the same overrides, at every 6th pixel more than 5 degrees from the sun: each probe's
//     relative RGB error at most TOLERANCE.
//   linear_image_check cube IMAGE TOLERANCE PRESET [--set POINTER=VALUE]...
//     the same for a horizontal-cross cube map (app/io/cube_map.h: each texel's direction from OpenGL's face
//     table), so a face in the wrong place or orientation fails; the six empty cells must be black.
//   linear_image_check scaled A B FACTOR
//     B = FACTOR x A in every channel of every pixel (within 1e-5 relative).
//   linear_image_check disk A B PRESET [--set ...]
//     equirect images without (A) and with (B) the sun disk: B is brighter than A at every pixel whose
//     centre lies inside the disk by more than a pixel, and equal to A (1e-5 relative) at every pixel
//     farther than two pixels outside it.
// Exit 0 when the check holds, 1 when it does not (with the figures), 2 on bad arguments or files.
#include <tinyexr.h>

#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "app/io/cube_map.h"
#include "presets/builtin_presets.h"
#include "presets/overrides.h"
#include "renderer/core/geometry.h"
#include "renderer/core/reference_integrator.h"
#include "renderer/expected_radiance.h"
#include "renderer/sky_params.h"

namespace {

struct LinearImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // row 0 at the top
  glm::dvec3 At(int i, int j) const {
    const std::size_t p =
        (static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i)) * 3;
    return {rgb[p], rgb[p + 1], rgb[p + 2]};
  }
};

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool Load(const std::string& path, LinearImage* image) {
  if (EndsWith(path, ".hdr")) {
    int channels = 0;
    float* data = stbi_loadf(path.c_str(), &image->width, &image->height, &channels, 3);
    if (data == nullptr) {
      std::fprintf(stderr, "%s: cannot decode: %s\n", path.c_str(), stbi_failure_reason());
      return false;
    }
    image->rgb.assign(data, data + static_cast<std::size_t>(image->width) * image->height * 3);
    stbi_image_free(data);
    return true;
  }
  if (EndsWith(path, ".exr")) {
    float* rgba = nullptr;
    const char* error = nullptr;
    if (LoadEXR(&rgba, &image->width, &image->height, path.c_str(), &error) != TINYEXR_SUCCESS) {
      std::fprintf(stderr, "%s: cannot decode: %s\n", path.c_str(), error != nullptr ? error : "?");
      FreeEXRErrorMessage(error);
      return false;
    }
    const std::size_t pixels = static_cast<std::size_t>(image->width) * image->height;
    image->rgb.resize(pixels * 3);
    for (std::size_t p = 0; p < pixels; ++p) {
      for (std::size_t c = 0; c < 3; ++c) image->rgb[p * 3 + c] = rgba[p * 4 + c];
    }
    std::free(rgba);
    return true;
  }
  std::fprintf(stderr, "%s: expected .hdr or .exr\n", path.c_str());
  return false;
}

// PRESET and its --set overrides, loaded as `skyeditor render` loads them.
bool LoadScene(int argc, char** argv, int first, sky::core::Scene* scene) {
  sky::presets::LoadResult loaded = sky::presets::LoadPreset(argv[first]);
  std::vector<sky::presets::Override> overrides;
  for (int k = first + 1; k < argc; ++k) {
    if (std::string(argv[k]) != "--set" || k + 1 >= argc) {
      std::fprintf(stderr, "expected --set POINTER=VALUE, got %s\n", argv[k]);
      return false;
    }
    const auto parsed = sky::presets::ParseOverride(argv[++k]);
    if (!parsed) {
      std::fprintf(stderr, "bad override %s\n", argv[k]);
      return false;
    }
    overrides.push_back(*parsed);
  }
  if (loaded.Ok() && !overrides.empty()) loaded = sky::presets::ApplyOverrides(*loaded.preset, overrides);
  if (!loaded.Ok()) {
    std::fprintf(stderr, "%s: cannot load\n", argv[first]);
    return false;
  }
  *scene = loaded.preset->scene;
  return true;
}

double RelativeDifference(const glm::dvec3& a, const glm::dvec3& b) {
  const double scale = std::max(glm::length(a), glm::length(b));
  return scale > 0.0 ? glm::length(a - b) / scale : 0.0;
}

// The direction of pixel (i, j) of `image`: equirect, or a horizontal cross (nullopt in its empty cells).
std::optional<glm::dvec3> PixelDirection(const LinearImage& image, bool cube, int i, int j) {
  if (!cube) return sky::render::EquirectDirection(i, j, image.width, image.height);
  const int size = image.width / sky::app::kCrossColumns;
  for (const sky::app::CubeFace face : sky::app::kCubeFaces) {
    const sky::app::CrossCell cell = sky::app::CrossCellOf(face);
    if (i / size == cell.column && j / size == cell.row) {
      return sky::app::CubeFaceDirection(face, i % size, j % size, size);
    }
  }
  return std::nullopt;
}

int Reference(int argc, char** argv, bool cube) {
  LinearImage image;
  if (!Load(argv[2], &image)) return 2;
  if (cube && image.width * sky::app::kCrossRows != image.height * sky::app::kCrossColumns) {
    std::printf("%s: %dx%d is no 4:3 horizontal cross\n", argv[2], image.width, image.height);
    return 1;
  }
  int lit_empty_cells = 0;
  const double tolerance = std::atof(argv[3]);
  sky::core::Scene scene;
  if (!LoadScene(argc, argv, 4, &scene)) return 2;
  const sky::core::ReferenceIntegrator reference(scene.atmosphere);
  const glm::dvec3 sun = sky::core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  int probes = 0;
  int failed = 0;
  double worst = 0.0;
  for (int j = 3; j < image.height; j += 6) {
    for (int i = 3; i < image.width; i += 6) {
      const std::optional<glm::dvec3> pixel_direction = PixelDirection(image, cube, i, j);
      if (!pixel_direction) {
        if (glm::length(image.At(i, j)) != 0.0) ++lit_empty_cells;
        continue;
      }
      const glm::dvec3 direction = *pixel_direction;
      if (glm::dot(direction, sun) > std::cos(sky::core::Radians(5.0))) continue;
      const glm::dvec3 expected = sky::render::ExpectedRadiance(reference, scene, direction);
      if (glm::length(expected) < 1e-6) continue;  // night side: nothing to compare
      const glm::dvec3 actual = image.At(i, j);
      const double error = glm::length(actual - expected) / glm::length(expected);
      worst = std::max(worst, error);
      ++probes;
      if (error > tolerance) {
        ++failed;
        std::printf("probe (%d, %d): image (%.5g, %.5g, %.5g), reference (%.5g, %.5g, %.5g), error %.3f %%\n",
                    i, j, actual.r, actual.g, actual.b, expected.r, expected.g, expected.b, 100.0 * error);
      }
    }
  }
  std::printf("%s: %d probes against the reference, worst error %.3f %% (tolerance %.3f %%)\n", argv[2], probes,
              100.0 * worst, 100.0 * tolerance);
  if (lit_empty_cells > 0) std::printf("%d probes in the cross's empty cells are not black\n", lit_empty_cells);
  return probes >= 8 && failed == 0 && lit_empty_cells == 0 ? 0 : 1;
}

int Scaled(char** argv) {
  LinearImage a;
  LinearImage b;
  if (!Load(argv[2], &a) || !Load(argv[3], &b)) return 2;
  const double factor = std::atof(argv[4]);
  if (a.width != b.width || a.height != b.height) {
    std::printf("sizes differ: %dx%d and %dx%d\n", a.width, a.height, b.width, b.height);
    return 1;
  }
  int mismatches = 0;
  int nonzero = 0;
  for (std::size_t k = 0; k < a.rgb.size(); ++k) {
    const double expected = factor * a.rgb[k];
    if (a.rgb[k] > 0.0f) ++nonzero;
    if (std::abs(b.rgb[k] - expected) > 1e-5 * std::abs(expected) + 1e-30) ++mismatches;
  }
  std::printf("%zu values, %d non-zero, %d not %g times the first image's\n", a.rgb.size(), nonzero,
              mismatches, factor);
  return mismatches == 0 && nonzero > static_cast<int>(a.rgb.size() / 2) ? 0 : 1;
}

int Disk(int argc, char** argv) {
  LinearImage without;
  LinearImage with;
  if (!Load(argv[2], &without) || !Load(argv[3], &with)) return 2;
  sky::core::Scene scene;
  if (!LoadScene(argc, argv, 4, &scene)) return 2;
  const glm::dvec3 sun = sky::core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  const double radius = sky::core::Radians(scene.sun.angular_radius_deg);
  const double pixel = 2.0 * sky::core::kPi / with.width;  // the equirect's longitude step
  int inside = 0;
  int inside_brighter = 0;
  int outside = 0;
  int outside_changed = 0;
  for (int j = 0; j < with.height; ++j) {
    for (int i = 0; i < with.width; ++i) {
      const glm::dvec3 direction = sky::render::EquirectDirection(i, j, with.width, with.height);
      const double angle = std::acos(std::clamp(glm::dot(direction, sun), -1.0, 1.0));
      const glm::dvec3 a = without.At(i, j);
      const glm::dvec3 b = with.At(i, j);
      if (angle < radius - pixel) {
        ++inside;
        if (b.r > a.r && b.g > a.g && b.b > a.b) ++inside_brighter;
      } else if (angle > radius + 2.0 * pixel) {
        ++outside;
        if (RelativeDifference(a, b) > 1e-5) ++outside_changed;
      }
    }
  }
  std::printf("inside the disk %d pixels (%d brighter), outside %d (%d changed)\n", inside, inside_brighter,
              outside, outside_changed);
  return inside >= 4 && inside_brighter == inside && outside_changed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "reference" && argc >= 5) return Reference(argc, argv, false);
  if (mode == "cube" && argc >= 5) return Reference(argc, argv, true);
  if (mode == "scaled" && argc == 5) return Scaled(argv);
  if (mode == "disk" && argc >= 5) return Disk(argc, argv);
  std::fprintf(stderr, "usage: linear_image_check reference|cube IMAGE TOLERANCE PRESET [--set P=V]... | scaled A B FACTOR | "
                       "disk A B PRESET [--set P=V]...\n");
  return 2;
}
