// The preset browser's thumbnails on disk: small renders of a preset cached as PNG under
// $XDG_CACHE_HOME/skyeditor/thumbnails (else ~/.cache/skyeditor/thumbnails), named by a hash of the
// preset's scene, so an edited preset gets a new thumbnail and an unchanged one is rendered once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "presets/preset.h"

namespace sky::app {

// The browser's thumbnail size, in pixels (16:9).
inline constexpr int kThumbnailWidth = 160;
inline constexpr int kThumbnailHeight = 90;
// A larger cached file is not read (a 160 x 90 PNG is a few tens of kilobytes).
inline constexpr std::size_t kMaxThumbnailBytes = 1u << 20;

// $XDG_CACHE_HOME/skyeditor/thumbnails when XDG_CACHE_HOME is an absolute path, else
// $HOME/.cache/skyeditor/thumbnails; empty when neither is set (thumbnails are then not cached).
std::filesystem::path ThumbnailDirectory();

// "0123456789abcdef-160x90.png": FNV-1a (64 bits) of the scene as preset JSON (name and description
// left out: they do not change the image) with the cache's version, and the size.
std::string ThumbnailFileName(const presets::Preset& preset, int width, int height);

struct Thumbnail {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 at the top
  std::string error;               // why the file could not be read; empty on success
};
// Reads a cached thumbnail with the guarded reader (regular files of at most kMaxThumbnailBytes) and
// decodes it; a missing, oversized or undecodable file is an error, not a crash.
Thumbnail ReadThumbnail(const std::filesystem::path& path);

}  // namespace sky::app
