// The export-sh document: a preset's environment map rendered without the sun disk, projected onto order-2
// SH and written as JSON; see sh_export.h.
#include "app/io/sh_export.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace sky::app {
namespace {

std::string JsonString(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
      quoted += escaped;
    } else {
      quoted += c;
    }
  }
  return quoted + "\"";
}

std::string Coefficients(const ShRgb& sh) {
  std::string text = "[\n";
  for (int k = 0; k < kShCount; ++k) {
    char row[128];
    std::snprintf(row, sizeof row, "    [%.9g, %.9g, %.9g]%s\n", sh[k].r, sh[k].g, sh[k].b,
                  k + 1 < kShCount ? "," : "");
    text += row;
  }
  return text + "  ]";
}

}  // namespace

// The JSON document of export-sh (docs/cli.md), from the coefficients of a width x height equirect map.
std::string ShIrradianceJson(const std::string& preset, const ShRgb& radiance, int width, int height) {
  std::ostringstream json;
  json << "{\n"
       << "  \"format\": \"skyeditor-sh-irradiance\",\n"
       << "  \"preset\": " << JsonString(preset) << ",\n"
       << "  \"basis\": \"real spherical harmonics l <= 2, normalised over the sphere (Ramamoorthi and "
          "Hanrahan "
          "2001, eq. 3): 0.282095; 0.488603 y, z, x; 1.092548 xy, yz; 0.315392 (3z^2 - 1); 1.092548 xz; "
          "0.546274 (x^2 - y^2)\",\n"
       << "  \"order\": [\"0,0\", \"1,-1\", \"1,0\", \"1,1\", \"2,-2\", \"2,-1\", \"2,0\", \"2,1\", "
          "\"2,2\"],\n"
       << "  \"axes\": \"world: +Y up, azimuth 0 along -Z, 90 along +X (docs/conventions.md)\",\n"
       << "  \"units\": \"radiance per unit of the sun's irradiance, times sun.irradiance\",\n"
       << "  \"content\": \"sky and the planet's ground over the whole sphere; no sun disk (add the sun as a "
          "directional light); no terrain\",\n"
       << "  \"irradiance_is\": \"A_l x radiance, A = (pi, 2 pi/3, pi/4): E(n) = sum E_lm Y_lm(n) is the "
          "irradiance of a surface with normal n, the cosine lobe folded in, no 1/pi\",\n"
       << "  \"map\": {\"projection\": \"equirect\", \"width\": " << width << ", \"height\": " << height
       << ", \"weights\": \"exact texel solid angle (2 pi / W)(sin e_top - sin e_bottom)\"},\n"
       << "  \"irradiance\": " << Coefficients(IrradianceFromRadiance(radiance)) << ",\n"
       << "  \"radiance\": " << Coefficients(radiance) << "\n"
       << "}\n";
  return json.str();
}

// Renders `scene`'s environment map at width x width/2 without the sun disk and projects it.
ShRgb RenderShRadiance(render::SkyRenderer& renderer, core::Scene scene, int width) {
  scene.sun.show_disk = false;
  const int height = std::max(1, width / 2);
  renderer.Render(scene, width, height, render::Projection::kEquirect);
  return ProjectEquirect(renderer.ReadLinearRgba(), width, height);
}

}  // namespace sky::app
