// Image encoding into memory, chosen by file extension: PNG (8-bit display image), Radiance HDR
// (RGBE) and OpenEXR (32-bit float, ZIP-compressed) for linear radiance; EXR decoding for baselines.
// Writing the bytes is the caller's (atomic).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sky::app {

enum class ImageFormat { kPng, kHdr, kExr };

// The format for a path's extension (.png, .hdr, .exr, any case), or nullopt.
std::optional<ImageFormat> ImageFormatFromPath(const std::filesystem::path& path);
const char* ImageFormatName(ImageFormat format);
// True for the formats that hold linear radiance (no exposure, no tone map).
bool IsLinear(ImageFormat format);

struct EncodedImage {
  std::string bytes;  // the file's contents
  std::string error;  // empty on success
  bool Ok() const { return error.empty(); }
};

// `rgba`: width * height * 4 values, row 0 at the top. Alpha is dropped for HDR and EXR.
EncodedImage EncodePng(std::span<const std::uint8_t> rgba, int width, int height);
EncodedImage EncodeHdr(std::span<const float> rgba, int width, int height);
// Lossless ZIP compression (16-line blocks, zlib).
EncodedImage EncodeExr(std::span<const float> rgba, int width, int height);

struct DecodedImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  // width * height * 4, row 0 at the top; alpha 1 where the file has none
  std::string error;        // empty on success
  bool Ok() const { return error.empty(); }
};

// Decodes an OpenEXR file's contents (any compression tinyexr reads: none, RLE, ZIP, PIZ).
DecodedImage DecodeExr(std::string_view bytes);

}  // namespace sky::app
