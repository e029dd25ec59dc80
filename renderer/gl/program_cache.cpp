// ProgramCache: assembly of chunk lists into sources, build on demand, rebuild on reload.
#include "renderer/gl/program_cache.h"

#include "renderer/gl/embedded_shaders.h"

#include <exception>

namespace sky::gl {
namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : " + ") + name;
  return joined;
}

std::vector<ShaderChunk> AssembleStage(const std::vector<std::string>& paths, const ShaderChunk& defines,
                                       const ShaderLookup& lookup) {
  std::vector<ShaderChunk> chunks{{"<version>", std::string(kGlslVersion)}, defines};
  for (const std::string& path : paths) chunks.push_back({path, lookup(path)});
  return chunks;
}

}  // namespace

std::string Describe(const ProgramKey& key) {
  std::string text = Join(key.vertex) + " | " + Join(key.fragment);
  if (!key.defines.empty()) {
    text += " [";
    bool first = true;
    for (const auto& [name, value] : key.defines) {
      text += (first ? "" : " ") + name + (value.empty() ? "" : "=" + value);
      first = false;
    }
    text += "]";
  }
  return text;
}

ProgramSource AssembleProgram(const ProgramKey& key, const ShaderLookup& lookup) {
  ShaderChunk defines{"<defines>", ""};
  for (const auto& [name, value] : key.defines) {
    defines.text += "#define " + name + (value.empty() ? "" : " " + value) + "\n";
  }
  return {Describe(key), AssembleStage(key.vertex, defines, lookup),
          AssembleStage(key.fragment, defines, lookup)};
}

ProgramCache::ProgramCache()
    : ProgramCache([](std::string_view path) { return std::string(EmbeddedShader(path)); }) {}

ProgramCache::ProgramCache(ShaderLookup lookup) : lookup_(std::move(lookup)) {}

const Program& ProgramCache::Get(const ProgramKey& key) {
  if (const auto it = programs_.find(key); it != programs_.end()) return it->second;
  Program program = BuildProgram(AssembleProgram(key, lookup_));
  return programs_.emplace(key, std::move(program)).first->second;
}

std::vector<std::string> ProgramCache::Reload() {
  std::vector<std::string> errors;
  for (auto& [key, program] : programs_) {
    try {
      ProgramBuild build = TryBuildProgram(AssembleProgram(key, lookup_));
      if (build.ok()) {
        program = std::move(build.program);
      } else {
        errors.push_back(std::move(build.log));
      }
    } catch (const std::exception& error) {
      errors.push_back(Describe(key) + ": " + error.what());
    }
  }
  return errors;
}

}  // namespace sky::gl
