// Malformed input never crashes and always gives an error with useful text: the files under
// corpus/ (each with its expected message in corpus/expected.txt), deep nesting, random bytes and
// every truncation of the built-in presets.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>
#include <regex>

#include "presets/builtin_presets.h"
#include "presets/preset.h"
#include "tests/presets/test_support.h"

namespace sky::presets {
namespace {

using testing::Dump;
using testing::PresetText;

const std::filesystem::path kCorpus = testing::kSourceDir / "tests" / "presets" / "corpus";

std::map<std::string, std::string> ExpectedMessages() {
  std::map<std::string, std::string> expected;
  std::ifstream in(kCorpus / "expected.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    if (tab != std::string::npos) expected[line.substr(0, tab)] = line.substr(tab + 1);
  }
  return expected;
}

TEST(Corpus, EveryFileFailsWithItsExpectedMessage) {
  const std::map<std::string, std::string> expected = ExpectedMessages();
  ASSERT_GE(expected.size(), 10u);
  std::size_t checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
    const std::string name = entry.path().filename().string();
    if (name == "expected.txt") continue;
    SCOPED_TRACE(name);
    const auto it = expected.find(name);
    ASSERT_NE(it, expected.end()) << "corpus/expected.txt has no line for " << name;
    const LoadResult result = LoadPresetFile(entry.path());
    EXPECT_FALSE(result.Ok());
    EXPECT_TRUE(HasErrors(result.diagnostics)) << Dump(result.diagnostics);
    const std::regex pattern(it->second);
    bool matched = false;
    for (const Diagnostic& d : result.diagnostics) {
      EXPECT_FALSE(d.message.empty());
      for (const char c : d.ToString())
        EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "unprintable byte in: " << d.ToString();
      matched = matched || std::regex_search(d.ToString(), pattern);
    }
    EXPECT_TRUE(matched) << "no diagnostic matches /" << it->second << "/:\n" << Dump(result.diagnostics);
    ++checked;
  }
  EXPECT_EQ(checked, expected.size()) << "corpus/expected.txt names a file that is missing";
}

TEST(Corpus, WrongTypesReportsEveryField) {
  const LoadResult result = LoadPresetFile(kCorpus / "wrong_types.json");
  for (const char* pointer : {"/name", "/planet/radius_km", "/planet/ground_albedo", "/sun/elevation_deg",
                              "/sun/show_disk", "/render/view_samples", "/render/tonemap"}) {
    EXPECT_NE(testing::Find(result.diagnostics, pointer), nullptr) << pointer << "\n"
                                                                   << Dump(result.diagnostics);
  }
}

std::string NestedArrays(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// {"a":{"a":...{"a":0}...}}
std::string NestedObjects(std::size_t depth) {
  std::string text;
  text.reserve(depth * 6 + 1);
  for (std::size_t i = 0; i < depth; ++i) text += "{\"a\":";
  return text + "0" + std::string(depth, '}');
}

TEST(Corpus, DeepNestingIsRefusedWithoutOverflowingTheStack) {
  for (const std::size_t depth : {10'000u, 100'000u}) {
    for (const std::string& nested : {NestedArrays(depth), NestedObjects(depth)}) {
      for (const std::string& document : {nested, PresetText("\"x-deep\": " + nested)}) {
        const LoadResult result = ParsePreset(document);
        EXPECT_FALSE(result.Ok()) << depth << " " << nested.substr(0, 10);
        ASSERT_FALSE(result.diagnostics.empty());
        const Diagnostic& last = result.diagnostics.back();
        EXPECT_NE(last.message.find("nesting is deeper than 64 levels"), std::string::npos)
            << last.ToString();
      }
    }
  }
  const LoadResult deep_unknown = ParsePreset(PresetText("\"x-deep\": " + NestedArrays(10'000)));
  ASSERT_FALSE(deep_unknown.diagnostics.empty());
  EXPECT_EQ(deep_unknown.diagnostics.back().pointer.rfind("/x-deep/0/0/0/", 0), 0u);
}

TEST(Corpus, NestingUpToTheLimitIsAccepted) {
  // The root object is level 1, so an unknown value may nest 63 arrays deep.
  const LoadResult at_limit = ParsePreset(PresetText("\"x-deep\": " + NestedArrays(63)));
  EXPECT_TRUE(at_limit.Ok()) << Dump(at_limit.diagnostics);
  ASSERT_TRUE(at_limit.preset.has_value());
  const LoadResult saved = ParsePreset(ToJson(*at_limit.preset));
  EXPECT_TRUE(saved.Ok()) << Dump(saved.diagnostics);

  const LoadResult over = ParsePreset(PresetText("\"x-deep\": " + NestedArrays(64)));
  EXPECT_FALSE(over.Ok());
}

TEST(Corpus, HugeInputsAreRefusedQuickly) {
  std::string wide = "{";
  for (int i = 0; i < 257; ++i) wide += (i ? ", \"k" : "\"k") + std::to_string(i) + "\": 0";
  const LoadResult too_many_keys = ParsePreset(PresetText("\"x-wide\": " + wide + "}"));
  EXPECT_FALSE(too_many_keys.Ok());
  ASSERT_FALSE(too_many_keys.diagnostics.empty());
  EXPECT_EQ(too_many_keys.diagnostics.back().ToString().rfind(
                "/x-wide/k256: an object may have at most 256 keys", 0),
            0u)
      << Dump(too_many_keys.diagnostics);

  std::string many_objects = "[";  // just under 1 MiB of 256-key objects: parses in well under a second
  while (many_objects.size() + wide.size() + 4 < (1u << 20) - 100)
    many_objects += wide.substr(0, wide.rfind(',')) + "},";
  many_objects.back() = ']';
  const LoadResult big = ParsePreset(PresetText("\"x-big\": " + many_objects));
  EXPECT_TRUE(big.Ok()) << Dump(big.diagnostics);

  const LoadResult too_big = ParsePreset(PresetText("\"x-pad\": \"" + std::string(1u << 20, 'a') + "\""));
  EXPECT_FALSE(too_big.Ok());
  ASSERT_EQ(too_big.diagnostics.size(), 1u);
  EXPECT_NE(too_big.diagnostics[0].message.find("bytes"), std::string::npos);
}

TEST(Corpus, RandomBytesAlwaysGiveAnError) {
  std::mt19937 random(20240611);
  for (int trial = 0; trial < 400; ++trial) {
    std::string bytes(1 + random() % 300, '\0');
    for (char& c : bytes) c = static_cast<char>(random() & 0xff);
    if (trial % 2 == 1)
      bytes.insert(0, "{\"format\": \"skyeditor-preset\", \"version\": 1, ");  // garbage later
    const LoadResult result = ParsePreset(bytes);
    EXPECT_FALSE(result.Ok()) << "trial " << trial;
    EXPECT_TRUE(HasErrors(result.diagnostics)) << "trial " << trial;
  }
}

TEST(Corpus, EveryTruncationOfABuiltinPresetIsAnError) {
  for (const BuiltinPresetInfo& info : ListBuiltinPresets()) {
    const std::string_view text = *BuiltinPresetText(info.name);
    const std::size_t complete = text.rfind('}') + 1;
    for (std::size_t length = 0; length < complete; ++length) {
      const LoadResult result = ParsePreset(text.substr(0, length));
      ASSERT_FALSE(result.Ok()) << info.name << " cut at " << length;
      ASSERT_TRUE(HasErrors(result.diagnostics)) << info.name << " cut at " << length;
    }
    EXPECT_TRUE(ParsePreset(text.substr(0, complete)).Ok()) << info.name;
  }
}

}  // namespace
}  // namespace sky::presets
