// Hostile input that once crashed or produced unloadable files: deep values and huge numbers given
// as --set values, NUL bytes and UTF-16 text, and presets whose saved form would break the reader's
// limits. The invariant under test: a preset that loads saves to a file that loads back equal.
#include <gtest/gtest.h>

#include <string>

#include "presets/overrides.h"
#include "presets/preset.h"
#include "tests/presets/test_support.h"

namespace sky::presets {
namespace {

using testing::Dump;
using testing::PresetText;
using testing::ScratchDir;

LoadResult Apply(const std::string& pointer, const std::string& value) {
  const Override item{pointer, value};
  return ApplyOverrides(Preset{}, std::span(&item, 1));
}

std::string ErrorsOf(const LoadResult& result) { return Dump(result.diagnostics); }

// "\"uI\": VALUE" for I in [0, count), comma-separated (appends, sidestepping GCC 12's -Wrestrict).
std::string UnknownMembers(int count, const std::string& value) {
  std::string out;
  for (int i = 0; i < count; ++i) {
    if (i > 0) out += ',';
    out += "\"u";
    out += std::to_string(i);
    out += "\": ";
    out += value;
  }
  return out;
}

TEST(ApplyOverrides, ADeeplyNestedValueIsAnErrorNotACrash) {
  for (const std::string pointer : {"/name", "/description", "/mie/g", "/sun/irradiance/0"}) {
    for (const std::size_t depth : {65u, 1000u, 65000u}) {
      SCOPED_TRACE(pointer + " depth " + std::to_string(depth));
      const LoadResult arrays = Apply(pointer, std::string(depth, '[') + std::string(depth, ']'));
      EXPECT_FALSE(arrays.Ok());
      EXPECT_NE(ErrorsOf(arrays).find("nesting is deeper than 64 levels"), std::string::npos)
          << ErrorsOf(arrays);
      std::string objects;
      for (std::size_t i = 0; i < depth; ++i) objects += "{\"a\":";
      objects += '1';
      objects.append(depth, '}');
      EXPECT_FALSE(Apply(pointer, objects).Ok());
    }
  }
}

TEST(ApplyOverrides, NumbersBeyondADoubleSayFiniteNumberLikeAFile) {
  for (const char* value : {"1e999", "-1e999", "[1e999, 1, 1]"}) {
    const LoadResult result = Apply(value[0] == '[' ? "/sun/irradiance" : "/mie/g", value);
    EXPECT_FALSE(result.Ok());
    EXPECT_NE(ErrorsOf(result).find("must be a finite number, got "), std::string::npos) << ErrorsOf(result);
  }
  EXPECT_EQ(ErrorsOf(Apply("/mie/g", "1e999")), "error: /mie/g: must be a finite number, got 1e999\n");
}

TEST(ApplyOverrides, DuplicateKeysAndBareWordsAndEmptyText) {
  EXPECT_NE(ErrorsOf(Apply("/name", R"({"a": 1, "a": 2})")).find("/name/a: duplicate key"),
            std::string::npos);
  const LoadResult word = Apply("/name", "not json [");
  ASSERT_TRUE(word.Ok()) << ErrorsOf(word);
  EXPECT_EQ(word.preset->name, "not json [");
  const LoadResult empty = Apply("/description", "");
  ASSERT_TRUE(empty.Ok()) << ErrorsOf(empty);
  EXPECT_EQ(empty.preset->description, "");
  EXPECT_NE(ErrorsOf(Apply("/mie/g", "abc")).find("/mie/g: must be a number, got \"abc\""),
            std::string::npos);
}

TEST(ApplyOverrides, KeepsUnknownKeysWhateverTheirNumberNotation) {
  const LoadResult loaded = ParsePreset(PresetText(
      R"("sun": {"x": 1e5, "y": 1E-7, "z": -0, "w": 12345678901234567890}, "extra": {"n": [1e5, 2.5e300]})"));
  ASSERT_TRUE(loaded.Ok()) << ErrorsOf(loaded);
  const Override item{"/mie/g", "0.5"};
  const LoadResult applied = ApplyOverrides(*loaded.preset, std::span(&item, 1));
  ASSERT_TRUE(applied.Ok()) << ErrorsOf(applied);
  EXPECT_EQ(applied.preset->unknown_json, loaded.preset->unknown_json);
  ScratchDir dir;
  ASSERT_TRUE(SavePresetFile(dir.Path() / "p.json", *applied.preset).Ok());
  const LoadResult reloaded = LoadPresetFile(dir.Path() / "p.json");
  ASSERT_TRUE(reloaded.Ok()) << ErrorsOf(reloaded);
  EXPECT_EQ(*reloaded.preset, *applied.preset);
}

TEST(ParsePreset, TextAfterANulByteIsAnError) {
  const std::string valid = PresetText("");
  for (const std::string& text : {valid + std::string("\0garbage", 8), valid + std::string(1, '\0'),
                                  valid + "\n" + std::string("\0", 1)}) {
    const LoadResult result = ParsePreset(text);
    EXPECT_FALSE(result.Ok());
    EXPECT_NE(ErrorsOf(result).find("a NUL byte"), std::string::npos) << ErrorsOf(result);
  }
  const std::string at = "line 1, column " + std::to_string(valid.size() + 1) + ": a NUL byte";
  EXPECT_NE(ErrorsOf(ParsePreset(valid + std::string("\0x", 2))).find(at), std::string::npos);
}

// A UTF-16 or UTF-32 version of `ascii`, with or without a byte-order mark.
std::string Widen(const std::string& ascii, int width, bool big_endian, bool bom) {
  std::string out;
  const auto put = [&](char c) {
    std::string unit(static_cast<std::size_t>(width), '\0');
    unit[big_endian ? unit.size() - 1 : 0] = c;
    out += unit;
  };
  if (bom) {
    if (width == 2) out += big_endian ? "\xFE\xFF" : "\xFF\xFE";
    if (width == 4) out += big_endian ? std::string("\0\0\xFE\xFF", 4) : std::string("\xFF\xFE\0\0", 4);
  }
  for (const char c : ascii) put(c);
  return out;
}

TEST(ParsePreset, Utf16AndUtf32AreNamed) {
  const std::string text = PresetText("");
  for (const int width : {2, 4}) {
    for (const bool big : {false, true}) {
      for (const bool bom : {false, true}) {
        const LoadResult result = ParsePreset(Widen(text, width, big, bom));
        const std::string expected =
            std::string(width == 2 ? "UTF-16" : "UTF-32") + (big ? " (big" : " (little");
        EXPECT_NE(ErrorsOf(result).find(expected), std::string::npos)
            << width << big << bom << ErrorsOf(result);
        EXPECT_NE(ErrorsOf(result).find("save it as UTF-8"), std::string::npos);
      }
    }
  }
}

// Save -> load must work for every preset that loads (and never give a file the loader refuses).
void ExpectSavesAndReloads(const std::string& text) {
  const LoadResult loaded = ParsePreset(text);
  ASSERT_TRUE(loaded.Ok()) << ErrorsOf(loaded);
  ScratchDir dir;
  const WriteResult saved = SavePresetFile(dir.Path() / "p.json", *loaded.preset);
  ASSERT_TRUE(saved.Ok()) << saved.error;
  EXPECT_LE(std::filesystem::file_size(dir.Path() / "p.json"), text.size() + 4096);
  const LoadResult reloaded = LoadPresetFile(dir.Path() / "p.json");
  ASSERT_TRUE(reloaded.Ok()) << ErrorsOf(reloaded);
  EXPECT_EQ(*reloaded.preset, *loaded.preset);
}

TEST(SavePresetFile, NestedUnknownKeysDoNotGrowPastTheLoadLimit) {
  // ~300 KB of unknown objects nested 60 deep: indented, this once saved as megabytes.
  std::string nested;
  for (int i = 0; i < 60; ++i) nested += "{\"k\":";
  nested += '1';
  nested.append(60, '}');
  std::string members = "\"sun\": {";
  std::string bracketed = "[";
  bracketed += nested;
  bracketed += ']';
  members += UnknownMembers(200, bracketed);
  members += "}, \"extra\": [";
  for (int i = 0; i < 200; ++i) {
    if (i > 0) members += ',';
    members += nested;
  }
  members += "]";
  const std::string text = PresetText(members);
  ASSERT_GT(text.size(), 100000u);
  ExpectSavesAndReloads(text);
}

TEST(ParsePreset, APresetWhoseSavedFormBreaksALimitIsRefusedAtLoad) {
  // 256 unknown keys in a section: the saved form adds the section's fields (more than 256 keys).
  const LoadResult many = ParsePreset(PresetText("\"sun\": {" + UnknownMembers(256, "1") + "}"));
  EXPECT_FALSE(many.Ok());
  EXPECT_NE(ErrorsOf(many).find("an object may have at most 256 keys once saved"), std::string::npos)
      << ErrorsOf(many);
  // 248 unknown keys and the 8 fields of sun: 256, saved and reloaded fine.
  ExpectSavesAndReloads(PresetText("\"sun\": {" + UnknownMembers(248, "1") + "}"));

  // A file just under the size limit whose saved form (every field written) is over it.
  std::string big = PresetText("\"description\": \"\"");
  big.insert(big.size() - 2, std::string((1u << 20) - 1 - big.size(), 'd'));
  ASSERT_EQ(big.size(), (1u << 20) - 1);
  const LoadResult large = ParsePreset(big);
  EXPECT_FALSE(large.Ok());
  EXPECT_NE(ErrorsOf(large).find("saved, this preset would be "), std::string::npos)
      << ErrorsOf(large).substr(0, 300);
}

TEST(ApplyOverrides, ADescriptionTooLargeToSaveIsRefused) {
  const LoadResult result = Apply("/description", std::string(1u << 20, 'd'));
  EXPECT_FALSE(result.Ok());
}

TEST(SavePresetFile, RefusesAFileOverTheLoadLimit) {
  Preset preset;
  preset.description = std::string(1u << 20, 'd');  // set through the API, bypassing the loader
  ScratchDir dir;
  const WriteResult saved = SavePresetFile(dir.Path() / "p.json", preset);
  EXPECT_FALSE(saved.Ok());
  EXPECT_NE(saved.error.find("could not be opened again"), std::string::npos) << saved.error;
  EXPECT_FALSE(std::filesystem::exists(dir.Path() / "p.json"));
}

}  // namespace
}  // namespace sky::presets
