// The preset browser's thumbnail cache (app/editor/thumbnail_cache.h).
#include "app/editor/thumbnail_cache.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "presets/file_reader.h"

// stb_image's decoder, private to this file (the tests link their own copy).
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#endif
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace sky::app {
namespace {

// Bumped when what a thumbnail shows changes for the same scene (its framing, the display's settings).
constexpr const char* kCacheVersion = "skyeditor-thumbnail-1";

std::uint64_t Fnv1a(std::string_view text, std::uint64_t hash = 14695981039346656037ull) {
  for (const unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace

std::filesystem::path ThumbnailDirectory() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && xdg[0] == '/') return std::filesystem::path(xdg) / "skyeditor" / "thumbnails";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] != '\0')
    return std::filesystem::path(home) / ".cache" / "skyeditor" / "thumbnails";
  return {};
}

std::string ThumbnailFileName(const presets::Preset& preset, int width, int height) {
  presets::Preset scene_only;
  scene_only.scene = preset.scene;
  const std::uint64_t hash = Fnv1a(presets::ToJson(scene_only), Fnv1a(kCacheVersion));
  char name[64];
  std::snprintf(name, sizeof name, "%016llx-%dx%d.png", static_cast<unsigned long long>(hash), width, height);
  return name;
}

Thumbnail ReadThumbnail(const std::filesystem::path& path) {
  Thumbnail thumbnail;
  const presets::ReadResult read = presets::ReadRegularFile(path, kMaxThumbnailBytes, "a thumbnail");
  if (!read.Ok()) {
    thumbnail.error = read.error;
    return thumbnail;
  }
  int width = 0;
  int height = 0;
  int channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(read.text.data()),
                                          static_cast<int>(read.text.size()), &width, &height, &channels, 4);
  if (pixels == nullptr) {
    thumbnail.error = path.string() + ": not a PNG (" + stbi_failure_reason() + ")";
    return thumbnail;
  }
  thumbnail.width = width;
  thumbnail.height = height;
  thumbnail.rgba.assign(pixels,
                        pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  stbi_image_free(pixels);
  return thumbnail;
}

}  // namespace sky::app
