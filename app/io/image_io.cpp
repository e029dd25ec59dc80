// Image encoders: stb_image_write (PNG, HDR) through its write-to-function callbacks, tinyexr
// (libtinyexr, already compiled: no TINYEXR_IMPLEMENTATION here) to memory.
#include "app/io/image_io.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

#include <tinyexr.h>

namespace sky::app {
namespace {

void AppendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

bool SizeMatches(std::size_t count, int width, int height) {
  return width > 0 && height > 0 &&
         count == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
}

}  // namespace

std::optional<ImageFormat> ImageFormatFromPath(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".png") return ImageFormat::kPng;
  if (extension == ".hdr") return ImageFormat::kHdr;
  if (extension == ".exr") return ImageFormat::kExr;
  return std::nullopt;
}

const char* ImageFormatName(ImageFormat format) {
  switch (format) {
    case ImageFormat::kPng:
      return "PNG";
    case ImageFormat::kHdr:
      return "Radiance HDR";
    case ImageFormat::kExr:
      return "OpenEXR";
  }
  return "?";
}

bool IsLinear(ImageFormat format) { return format != ImageFormat::kPng; }

EncodedImage EncodePng(std::span<const std::uint8_t> rgba, int width, int height) {
  EncodedImage image;
  if (!SizeMatches(rgba.size(), width, height)) return {{}, "PNG: pixel count does not match the size"};
  if (stbi_write_png_to_func(AppendBytes, &image.bytes, width, height, 4, rgba.data(), width * 4) == 0) {
    return {{}, "PNG: encoding failed"};
  }
  return image;
}

EncodedImage EncodeHdr(std::span<const float> rgba, int width, int height) {
  EncodedImage image;
  if (!SizeMatches(rgba.size(), width, height)) return {{}, "HDR: pixel count does not match the size"};
  std::vector<float> rgb;
  rgb.reserve(rgba.size() / 4 * 3);
  for (std::size_t p = 0; p < rgba.size(); p += 4)
    rgb.insert(rgb.end(), rgba.begin() + p, rgba.begin() + p + 3);
  if (stbi_write_hdr_to_func(AppendBytes, &image.bytes, width, height, 3, rgb.data()) == 0) {
    return {{}, "HDR: encoding failed"};
  }
  return image;
}

EncodedImage EncodeExr(std::span<const float> rgba, int width, int height) {
  if (!SizeMatches(rgba.size(), width, height)) return {{}, "EXR: pixel count does not match the size"};
  // Planar channels in the order readers expect, alphabetical: B, G, R.
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<float> planes[3];
  for (int c = 0; c < 3; ++c) {
    planes[c].resize(count);
    for (std::size_t p = 0; p < count; ++p) planes[c][p] = rgba[p * 4 + static_cast<std::size_t>(2 - c)];
  }
  float* pointers[3] = {planes[0].data(), planes[1].data(), planes[2].data()};

  EXRImage exr_image;
  InitEXRImage(&exr_image);
  exr_image.num_channels = 3;
  exr_image.images = reinterpret_cast<unsigned char**>(pointers);
  exr_image.width = width;
  exr_image.height = height;

  EXRHeader header;
  InitEXRHeader(&header);
  EXRChannelInfo channels[3] = {};
  const char* names[3] = {"B", "G", "R"};
  int pixel_types[3] = {TINYEXR_PIXELTYPE_FLOAT, TINYEXR_PIXELTYPE_FLOAT, TINYEXR_PIXELTYPE_FLOAT};
  for (int c = 0; c < 3; ++c) {
    channels[c].name[0] = names[c][0];
    channels[c].name[1] = '\0';
  }
  header.num_channels = 3;
  header.channels = channels;
  header.pixel_types = pixel_types;
  header.requested_pixel_types = pixel_types;
  header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;

  unsigned char* memory = nullptr;
  const char* error = nullptr;
  const std::size_t size = SaveEXRImageToMemory(&exr_image, &header, &memory, &error);
  if (size == 0) {
    EncodedImage failed{{}, std::string("EXR: ") + (error != nullptr ? error : "encoding failed")};
    if (error != nullptr) FreeEXRErrorMessage(error);
    std::free(memory);
    return failed;
  }
  EncodedImage image{std::string(reinterpret_cast<const char*>(memory), size), {}};
  std::free(memory);
  return image;
}

DecodedImage DecodeExr(std::string_view bytes) {
  DecodedImage image;
  float* rgba = nullptr;
  const char* error = nullptr;
  const int status = LoadEXRFromMemory(&rgba, &image.width, &image.height,
                                       reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), &error);
  if (status != TINYEXR_SUCCESS) {
    image.error = std::string("EXR: ") + (error != nullptr ? error : "cannot decode");
    if (error != nullptr) FreeEXRErrorMessage(error);
    std::free(rgba);
    image.width = image.height = 0;
    return image;
  }
  const std::size_t count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4;
  image.rgba.assign(rgba, rgba + count);
  std::free(rgba);
  return image;
}

}  // namespace sky::app
