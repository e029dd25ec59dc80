// The image encoders decode back to what they were given: PNG bytes exactly, EXR floats exactly
// (channel order R, G, B), HDR within RGBE's 8-bit mantissa; extensions pick the format.
#include "app/io/image_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include <stb/stb_image.h>
#include <tinyexr.h>

namespace sky::app {
namespace {

constexpr int kWidth = 5;
constexpr int kHeight = 3;

std::vector<float> TestRadiance() {
  std::vector<float> rgba;
  for (int p = 0; p < kWidth * kHeight; ++p) {
    rgba.insert(rgba.end(), {0.01f * static_cast<float>(p + 1), 2.5f + static_cast<float>(p), 1e-3f, 1.0f});
  }
  return rgba;
}

TEST(ImageFormat, FromExtension) {
  EXPECT_EQ(ImageFormatFromPath("a/b.PNG"), ImageFormat::kPng);
  EXPECT_EQ(ImageFormatFromPath("x.hdr"), ImageFormat::kHdr);
  EXPECT_EQ(ImageFormatFromPath("x.exr"), ImageFormat::kExr);
  EXPECT_FALSE(ImageFormatFromPath("x.jpg").has_value());
  EXPECT_FALSE(ImageFormatFromPath("png").has_value());
}

TEST(EncodePng, DecodesToTheSameBytes) {
  std::vector<std::uint8_t> rgba;
  for (int i = 0; i < kWidth * kHeight * 4; ++i) rgba.push_back(static_cast<std::uint8_t>(i * 7));
  const EncodedImage image = EncodePng(rgba, kWidth, kHeight);
  ASSERT_TRUE(image.Ok()) << image.error;
  int width = 0;
  int height = 0;
  int channels = 0;
  stbi_uc* decoded = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(image.bytes.data()),
                                           static_cast<int>(image.bytes.size()), &width, &height, &channels, 4);
  ASSERT_NE(decoded, nullptr);
  EXPECT_EQ(width, kWidth);
  EXPECT_EQ(height, kHeight);
  EXPECT_EQ(std::vector<std::uint8_t>(decoded, decoded + rgba.size()), rgba);
  stbi_image_free(decoded);
}

TEST(EncodeExr, DecodesToTheSameFloats) {
  const std::vector<float> rgba = TestRadiance();
  const EncodedImage image = EncodeExr(rgba, kWidth, kHeight);
  ASSERT_TRUE(image.Ok()) << image.error;
  float* decoded = nullptr;
  int width = 0;
  int height = 0;
  const char* error = nullptr;
  ASSERT_EQ(LoadEXRFromMemory(&decoded, &width, &height, reinterpret_cast<const unsigned char*>(image.bytes.data()),
                              image.bytes.size(), &error),
            TINYEXR_SUCCESS);
  EXPECT_EQ(width, kWidth);
  EXPECT_EQ(height, kHeight);
  for (std::size_t i = 0; i < rgba.size(); ++i) EXPECT_EQ(decoded[i], rgba[i]) << i;
  std::free(decoded);
}

// The file says ZIP (lossless), and a smooth sky-like image takes well under its raw float size.
TEST(EncodeExr, IsZipCompressed) {
  constexpr int kW = 256;
  constexpr int kH = 128;
  std::vector<float> rgba(static_cast<std::size_t>(kW) * kH * 4, 1.0f);
  for (int j = 0; j < kH; ++j) {
    for (int i = 0; i < kW; ++i) {
      float* p = &rgba[(static_cast<std::size_t>(j) * kW + i) * 4];
      p[0] = 0.02f + 0.0001f * static_cast<float>(j);
      p[1] = 0.05f;
      p[2] = 0.1f + 0.00001f * static_cast<float>(i);
    }
  }
  const EncodedImage image = EncodeExr(rgba, kW, kH);
  ASSERT_TRUE(image.Ok()) << image.error;
  EXRVersion version;
  ASSERT_EQ(ParseEXRVersionFromMemory(&version, reinterpret_cast<const unsigned char*>(image.bytes.data()),
                                      image.bytes.size()),
            TINYEXR_SUCCESS);
  EXRHeader header;
  InitEXRHeader(&header);
  const char* error = nullptr;
  ASSERT_EQ(ParseEXRHeaderFromMemory(&header, &version, reinterpret_cast<const unsigned char*>(image.bytes.data()),
                                     image.bytes.size(), &error),
            TINYEXR_SUCCESS);
  EXPECT_EQ(header.compression_type, TINYEXR_COMPRESSIONTYPE_ZIP);
  FreeEXRHeader(&header);
  EXPECT_LT(image.bytes.size(), static_cast<std::size_t>(kW) * kH * 12 / 2);
  const DecodedImage decoded = DecodeExr(image.bytes);
  ASSERT_TRUE(decoded.Ok()) << decoded.error;
  EXPECT_EQ(decoded.rgba, rgba);
}

TEST(DecodeExr, ReadsWhatEncodeExrWrote) {
  const std::vector<float> rgba = TestRadiance();
  const DecodedImage decoded = DecodeExr(EncodeExr(rgba, kWidth, kHeight).bytes);
  ASSERT_TRUE(decoded.Ok()) << decoded.error;
  EXPECT_EQ(decoded.width, kWidth);
  EXPECT_EQ(decoded.height, kHeight);
  ASSERT_EQ(decoded.rgba.size(), rgba.size());
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    if (i % 4 != 3) {
      EXPECT_EQ(decoded.rgba[i], rgba[i]) << i;
    }
  }
}

TEST(DecodeExr, RejectsWhatIsNoExr) {
  const DecodedImage decoded = DecodeExr("not an EXR file");
  EXPECT_FALSE(decoded.Ok());
  EXPECT_EQ(decoded.error.rfind("EXR: ", 0), 0u) << decoded.error;
}

TEST(EncodeHdr, DecodesWithinRgbePrecision) {
  const std::vector<float> rgba = TestRadiance();
  const EncodedImage image = EncodeHdr(rgba, kWidth, kHeight);
  ASSERT_TRUE(image.Ok()) << image.error;
  int width = 0;
  int height = 0;
  int channels = 0;
  float* decoded = stbi_loadf_from_memory(reinterpret_cast<const stbi_uc*>(image.bytes.data()),
                                          static_cast<int>(image.bytes.size()), &width, &height, &channels, 4);
  ASSERT_NE(decoded, nullptr);
  EXPECT_EQ(width, kWidth);
  EXPECT_EQ(height, kHeight);
  // RGBE shares one exponent: each channel is exact to 1/256 of the largest channel of its pixel.
  for (std::size_t p = 0; p < rgba.size(); p += 4) {
    const float largest = std::max({rgba[p], rgba[p + 1], rgba[p + 2]});
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(decoded[p + c], rgba[p + c], largest / 128.0f) << p / 4;
  }
  stbi_image_free(decoded);
}

TEST(Encode, RefusesAMismatchedSize) {
  EXPECT_FALSE(EncodePng(std::vector<std::uint8_t>(8), kWidth, kHeight).Ok());
  EXPECT_FALSE(EncodeExr(std::vector<float>(8), kWidth, kHeight).Ok());
  EXPECT_FALSE(EncodeHdr(std::vector<float>(8), 0, 2).Ok());
}

}  // namespace
}  // namespace sky::app
