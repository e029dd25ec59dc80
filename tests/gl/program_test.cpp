// Program building and caching: errors name the chunk and line, builds fail without throwing where asked,
// the cache compiles each (chunks, defines) variant once, and reload keeps the last good program.
#include "renderer/gl/program.h"
#include "renderer/gl/embedded_shaders.h"
#include "renderer/gl/program_cache.h"
#include "tests/gl/gl_test_context.h"

#include <gmock/gmock.h>

#include <map>
#include <regex>
#include <string>

namespace sky::gl {
namespace {

using test::GlTest;
using ::testing::HasSubstr;

const char kVertex[] = "void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }\n";
const char kCommon[] =
    "// common code\n"
    "float Twice(float x) { return 2.0 * x; }\n"
    "const float kHalf = 0.5;\n";
const char kPassWithError[] =
    "out vec4 frag_color;\n"
    "void main() {\n"
    "  float ok = Twice(kHalf);\n"
    "  frag_color = vec4(undeclared_name);\n"
    "}\n";

ProgramSource WithFragment(std::string fragment) {
  const ShaderChunk version{"<version>", std::string(kGlslVersion)};
  const ShaderChunk defines{"<defines>", "#define UNUSED 1\n"};
  return {"test program",
          {version, defines, {"test.vert.glsl", kVertex}},
          {version, defines, {"common.glsl", kCommon}, {"pass.frag.glsl", std::move(fragment)}}};
}

TEST_F(GlTest, CompileErrorNamesChunkAndLine) {
  const ProgramBuild build = TryBuildProgram(WithFragment(kPassWithError));
  EXPECT_FALSE(build.ok());
  EXPECT_THAT(build.log, HasSubstr("fragment shader of 'test program' does not compile"));
  // Mesa: "pass.frag.glsl:4(22): error: ..."; NVIDIA: "pass.frag.glsl(4) : error ...".
  EXPECT_TRUE(std::regex_search(build.log, std::regex(R"(pass\.frag\.glsl[:(]4\b)"))) << build.log;
  EXPECT_THAT(build.log, HasSubstr("undeclared_name")) << build.log;
  EXPECT_FALSE(std::regex_search(build.log, std::regex(R"((^|\n)\s*0[:(]\d)"))) << build.log;
}

TEST_F(GlTest, CompileErrorInAnEarlierChunk) {
  ProgramSource source =
      WithFragment("out vec4 frag_color;\nvoid main() { frag_color = vec4(Twice(kHalf)); }\n");
  source.fragment[2].text = "float Twice(float x) { return 2.0 * x; }\nfloat Broken() { return missing; }\n";
  const ProgramBuild build = TryBuildProgram(source);
  EXPECT_FALSE(build.ok());
  EXPECT_TRUE(std::regex_search(build.log, std::regex(R"(common\.glsl[:(]2\b)"))) << build.log;
}

TEST_F(GlTest, BuildProgramThrowsShaderErrorWithTheLog) {
  try {
    BuildProgram(WithFragment(kPassWithError));
    ADD_FAILURE() << "no ShaderError";
  } catch (const ShaderError& error) {
    EXPECT_THAT(error.what(), HasSubstr("pass.frag.glsl"));
  }
}

TEST_F(GlTest, LinkErrorIsReported) {
  // The fragment stage has no main(): compiles, does not link.
  const ProgramBuild build = TryBuildProgram(WithFragment("out vec4 frag_color;\nvoid NotMain() {}\n"));
  EXPECT_FALSE(build.ok());
  EXPECT_THAT(build.log, HasSubstr("program 'test program' does not link"));
}

TEST_F(GlTest, ValidProgramBuilds) {
  const ProgramBuild build = TryBuildProgram(
      WithFragment("out vec4 frag_color;\nvoid main() { frag_color = vec4(Twice(kHalf)); }\n"));
  ASSERT_TRUE(build.ok()) << build.log;
  EXPECT_TRUE(glIsProgram(build.program.id()));
  EXPECT_EQ(build.program.label(), "test program");
  EXPECT_EQ(build.program.UniformLocation("not_there"), -1);
}

TEST(MapShaderLogTest, MapsEachDriverFormat) {
  const std::vector<ShaderChunk> chunks{
      {"<version>", "#version 330 core\n"}, {"<defines>", ""}, {"a.glsl", "1\n2\n3\n"}, {"b.glsl", "1\n2"}};
  // Concatenated numbering (Mesa): <version> is line 1, a.glsl lines 2-4, b.glsl lines 5-6.
  EXPECT_EQ(MapShaderLog("0:3(7): error: x", chunks), "a.glsl:2(7): error: x");
  EXPECT_EQ(MapShaderLog("0:5(1): error: y", chunks), "b.glsl:1(1): error: y");
  EXPECT_EQ(MapShaderLog("0:1(1): error: v", chunks), "<version>:1(1): error: v");
  // Per-string numbering (NVIDIA, AMD).
  EXPECT_EQ(MapShaderLog("3(2) : error C0000: z", chunks), "b.glsl(2) : error C0000: z");
  EXPECT_EQ(MapShaderLog("ERROR: 2:3: 'w' : undeclared", chunks), "ERROR: a.glsl:3: 'w' : undeclared");
  // Other lines, and locations past every chunk, are left alone.
  EXPECT_EQ(MapShaderLog("warning: something\n0:99(1): error", chunks), "warning: something\n0:99(1): error");
}

TEST(EmbeddedShadersTest, FindsShadersAndNamesMissingOnes) {
  EXPECT_THAT(std::string(EmbeddedShader("fullscreen.vert.glsl")), HasSubstr("gl_VertexID"));
  EXPECT_THAT(std::string(EmbeddedShader("solid_color.frag.glsl")), HasSubstr("uniform vec4 color"));
  try {
    EmbeddedShader("no_such.glsl");
    ADD_FAILURE() << "no exception";
  } catch (const std::out_of_range& error) {
    EXPECT_THAT(error.what(), HasSubstr("no_such.glsl"));
  }
}

TEST(ProgramCacheTest, DescribeNamesChunksAndDefines) {
  const ProgramKey key{{"fullscreen.vert.glsl"}, {"a.glsl", "b.glsl"}, {{"MIE", "1"}, {"OZONE", ""}}};
  EXPECT_EQ(Describe(key), "fullscreen.vert.glsl | a.glsl + b.glsl [MIE=1 OZONE]");
  const ProgramSource source =
      AssembleProgram(key, [](std::string_view path) { return "// " + std::string(path); });
  ASSERT_EQ(source.fragment.size(), 4u);
  EXPECT_EQ(source.fragment[0].text, kGlslVersion);
  EXPECT_EQ(source.fragment[1].name, "<defines>");
  EXPECT_EQ(source.fragment[1].text, "#define MIE 1\n#define OZONE\n");
  EXPECT_EQ(source.fragment[3].text, "// b.glsl");
}

TEST_F(GlTest, CacheReturnsSameProgramForSameKeyAndNewOneForNewDefines) {
  ProgramCache cache;
  const ProgramKey plain{{"fullscreen.vert.glsl"}, {"solid_color.frag.glsl"}, {}};
  ProgramKey variant = plain;
  variant.defines["VARIANT"] = "2";
  const Program& first = cache.Get(plain);
  const Program& again = cache.Get(plain);
  const Program& other = cache.Get(variant);
  EXPECT_EQ(&first, &again);
  EXPECT_EQ(first.id(), again.id());
  EXPECT_NE(first.id(), other.id());
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(first.label(), "fullscreen.vert.glsl | solid_color.frag.glsl");
}

TEST_F(GlTest, CacheThrowsForMissingChunkOrBadShader) {
  std::map<std::string, std::string, std::less<>> files{{"bad.frag.glsl", "void main() { nope; }\n"}};
  ProgramCache cache([&files](std::string_view path) {
    if (const auto it = files.find(path); it != files.end()) return it->second;
    return std::string(EmbeddedShader(path));
  });
  EXPECT_THROW(cache.Get({{"fullscreen.vert.glsl"}, {"missing.frag.glsl"}, {}}), std::out_of_range);
  EXPECT_THROW(cache.Get({{"fullscreen.vert.glsl"}, {"bad.frag.glsl"}, {}}), ShaderError);
  EXPECT_EQ(cache.size(), 0u);
}

TEST_F(GlTest, ReloadRebuildsAndKeepsLastGoodProgramOnFailure) {
  std::map<std::string, std::string, std::less<>> files{
      {"pass.frag.glsl", "out vec4 frag_color;\nvoid main() { frag_color = vec4(1.0); }\n"}};
  ProgramCache cache([&files](std::string_view path) {
    if (const auto it = files.find(path); it != files.end()) return it->second;
    return std::string(EmbeddedShader(path));
  });
  const Program& program = cache.Get({{"fullscreen.vert.glsl"}, {"pass.frag.glsl"}, {}});
  const GLuint original = program.id();

  files["pass.frag.glsl"] = "out vec4 frag_color;\nvoid main() { frag_color = vec4(0.5); }\n";
  EXPECT_TRUE(cache.Reload().empty());
  const GLuint reloaded = program.id();
  EXPECT_NE(reloaded, original);
  EXPECT_FALSE(glIsProgram(original));

  files["pass.frag.glsl"] = "out vec4 frag_color;\nvoid main() { frag_color = broken; }\n";
  const std::vector<std::string> errors = cache.Reload();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0], HasSubstr("pass.frag.glsl"));
  EXPECT_EQ(program.id(), reloaded);
  EXPECT_TRUE(glIsProgram(reloaded));
}

}  // namespace
}  // namespace sky::gl
