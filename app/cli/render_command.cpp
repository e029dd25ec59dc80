// `skyeditor render PRESET -o OUT`: renders a preset headless (EGL, no X) with the sky renderer and
// writes a PNG (display image) or HDR/EXR (linear radiance), atomically, so no partial file is left;
// --projection cube writes six faces (app/io/cube_capture.h).
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/scene_options.h"
#include "app/cli/sweep_command.h"
#include "app/io/capture.h"
#include "app/io/cube_capture.h"
#include "app/io/image_io.h"
#include "renderer/gl/headless_context.h"
#include "renderer/sky_renderer.h"

namespace sky::app {
namespace {

struct RenderOptions : SceneOptions {
  std::string preset;
  std::string output;
  std::string cube_layout = "cross";
  std::string sweep;  // --sweep POINTER=FROM:TO:COUNT: a sequence (app/cli/sweep_command.h)
  bool height_given = false;
};

std::string FormatMs(const gl::GpuTimer& timer, const char* pass) {
  const std::optional<double> ms = timer.LatestMs(pass);
  if (!ms) return std::string(pass) + " n/a";
  std::ostringstream text;
  text << pass << " " << std::fixed << std::setprecision(3) << *ms << " ms";
  return text.str();
}

int Run(const RenderOptions& options, const CommandContext& context) {
  const auto fail = [&](const std::string& message) {
    context.err << "skyeditor render: " << message << "\n";
    return kExitFailure;
  };

  if (!options.sweep.empty())
    return RunSweepRender(options.preset, options, options.sweep, options.output, context);
  if (!CheckSceneSize("render", options, context)) return kExitUsage;
  const std::optional<ImageFormat> format = ImageFormatFromPath(options.output);
  if (!format) return fail(options.output + ": unknown image extension (use .png, .hdr or .exr)");

  if (IsCube(options) && options.height_given && options.height != options.width) {
    context.err << "skyeditor render: --projection cube: faces are square, --width sets their size; drop --height\n";
    return kExitUsage;
  }
  int exit_code = kExitOk;
  const std::optional<core::Scene> loaded = LoadScene("render", options.preset, options, context, &exit_code);
  if (!loaded) return exit_code;
  const core::Scene& scene = *loaded;
  const render::Projection projection = ProjectionOf(options);
  std::optional<gl::HeadlessContext> gl_context;
  if (!MakeContext("render", context, &gl_context)) return kExitFailure;

  std::string sky_ms;
  std::string tonemap_ms;
  std::string terrain_ms;
  std::string lut_ms;
  render::RenderInfo renderer_info;
  render::FrameReport report;
  std::string error;
  std::vector<std::string> cube_files;
  try {
    render::SkyRenderer renderer;
    if (IsCube(options)) {
      error = RenderCubeMapFiles(renderer, scene, options.width,
                                 options.cube_layout == "faces" ? CubeLayout::kFaces : CubeLayout::kCross,
                                 options.output, &cube_files)
                  .error();
    } else {
      renderer.Render(scene, options.width, options.height, projection);
    }
    renderer.timer().Wait();
    sky_ms = FormatMs(renderer.timer(), "sky");
    tonemap_ms = FormatMs(renderer.timer(), "tonemap");
    terrain_ms = FormatMs(renderer.timer(), "terrain");
    renderer_info = renderer.info();
    report = renderer.report();
    for (const std::string& pass : report.ran) {
      if (pass != render::kTerrainPass && pass != render::kSkyPass && pass != render::kTonemapPass) {
        lut_ms += ", " + FormatMs(renderer.timer(), pass.c_str());
      }
    }
    if (!IsCube(options)) error = WriteRenderedImage(renderer, *format, options.output).error();
  } catch (const std::exception& exception) {
    return fail(std::string("rendering failed: ") + exception.what());
  }
  if (!error.empty()) return fail(error);

  const int light_samples = scene.render.light_samples;
  context.out << "rendered " << options.preset << ": " << options.width << "x"
              << (IsCube(options) ? options.width : options.height) << " "
              << (IsCube(options) ? "cube (6 faces, +X -X +Y -Y +Z -Z)" : render::ProjectionName(projection));
  if (scene.render.method == core::Method::kLut) {
    context.out << ", method lut (Hillaire 2020, multiple scattering "
                << (scene.render.multiple_scattering ? "on" : "off") << "), " << scene.render.view_samples
                << " view samples\n";
  } else {
    context.out << ", method raymarch (single scattering), " << scene.render.view_samples << " view samples, "
                << light_samples << " light samples"
                << (light_samples == 0 ? " (light march off: sun path treated as unattenuated)" : "") << "\n";
  }
  if (scene.terrain.enabled && !renderer_info.terrain) {
    context.out << "note: " << (IsCube(options) ? "cube maps" : "equirect images")
                << " draw no terrain (only the planet's ground); terrain.enabled is ignored\n";
  }
  context.out << "GPU: " << (renderer_info.terrain ? terrain_ms + ", " : std::string()) << sky_ms << ", "
              << tonemap_ms << lut_ms << "\n";
  const auto joined = [](const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "" : " ") + name;
    return text.empty() ? std::string("none") : text;
  };
  context.out << "passes: ran " << joined(report.ran) << "; skipped " << joined(report.skipped)
              << "; variant " << report.variant_key << "\n";
  context.out << "GL_RENDERER: " << gl_context->renderer() << "\n";
  if (!IsCube(options)) cube_files = {options.output};
  for (const std::string& file : cube_files) {
    context.out << "wrote " << file << " (" << ImageFormatName(*format)
                << (IsLinear(*format) ? ", linear radiance" : ", tone-mapped sRGB")
                << (IsCube(options) && options.cube_layout == "cross" ? ", horizontal cross" : "") << ")\n";
  }
  return kExitOk;
}

}  // namespace

Command RegisterRenderCommand(CLI::App& root) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = root.add_subcommand("render", "Render a preset headless to an image file");
  command->add_option("preset", options->preset, "Preset file, or builtin:NAME")
      ->type_name("PRESET")
      ->required();
  command
      ->add_option("-o,--output", options->output,
                   "Output image: .png (tone-mapped display image), .hdr or .exr (linear radiance)")
      ->type_name("OUT")
      ->required();
  AddSceneOptions(command, options.get(), /*with_cube=*/true);
  command
      ->add_option("--cube-layout", options->cube_layout,
                   "With --projection cube: cross (one 4x3 horizontal-cross image) or faces (OUT_px, OUT_nx, "
                   "OUT_py, OUT_ny, OUT_pz, OUT_nz)")
      ->check(CLI::IsMember({"cross", "faces"}))
      ->capture_default_str();
  command
      ->add_option(
          "--sweep", options->sweep,
          "Render a sequence: COUNT evenly spaced values of a numeric field (or /sun/time_of_day_h), "
          "ends included, one image each; OUT needs one printf-style index, e.g. 'frames/sky_%04d.png'")
      ->type_name("POINTER=FROM:TO:COUNT");
  command->footer(
      "Terrain is drawn in perspective images only. Exit codes: 0 written, 1 the render or the "
      "write failed (nothing is written), 2 bad command line.");
  return {command, [options, command](const CommandContext& context) {
            options->height_given = command->count("--height") > 0;
            return Run(*options, context);
          }};
}

}  // namespace sky::app
