// Replays every input the fuzzers once broke (tests/fuzz/regressions/NAME/) and the seed corpus
// (tests/fuzz/corpus/NAME/) through the fuzz targets' properties, under the regular compiler, so a
// fixed crash stays fixed where clang is not installed too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "tests/fuzz/fuzz_checks.h"

namespace sky::fuzz {
namespace {

const std::filesystem::path kFuzzDir = std::filesystem::path(SKY_SOURCE_DIR) / "tests" / "fuzz";

// Runs `check` on every file under tests/fuzz/{regressions,corpus}/NAME; returns how many it read.
std::size_t Replay(const std::string& name, const std::function<std::string(std::string_view)>& check) {
  std::size_t count = 0;
  for (const char* kind : {"regressions", "corpus"}) {
    const std::filesystem::path dir = kFuzzDir / kind / name;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      EXPECT_EQ(check(bytes.str()), "") << entry.path();
      ++count;
    }
  }
  return count;
}

TEST(FuzzReplay, PresetReader) { EXPECT_GE(Replay("preset", CheckPresetText), 2u); }
TEST(FuzzReplay, OverrideParser) { EXPECT_GE(Replay("override", CheckOverrideText), 7u); }
TEST(FuzzReplay, ScriptParser) { EXPECT_GE(Replay("script", CheckScriptText), 3u); }

// The properties themselves can fail.
TEST(FuzzReplay, ThePropertiesDetectBrokenInput) {
  EXPECT_EQ(CheckPresetText("{"), "");  // an error is fine
  NullEditor editor;
  editor.RenderFrames(0);
  EXPECT_EQ(editor.problem, "frames out of range");
  EXPECT_EQ(CheckDiagnostics({{presets::Severity::kError, "", ""}}), "a diagnostic without a message");
  EXPECT_NE(CheckDiagnostics({{presets::Severity::kError, "/a", "m\x01"}}), "");
}

}  // namespace
}  // namespace sky::fuzz
