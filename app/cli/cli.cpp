// Root of the command line: global options, the list of subcommands, CLI11 errors -> exit codes.
#include "app/cli/cli.h"

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/editor/editor.h"
#include "renderer/image_limits.h"

#ifndef SKY_VERSION
#error "SKY_VERSION must be defined by the build (app/CMakeLists.txt)"
#endif

namespace sky::app {

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app("skyeditor: a physically based sky editor.", "skyeditor");
  app.set_version_flag("--version", "skyeditor " SKY_VERSION);
  app.require_subcommand(0, 1);
  app.footer(
      "Without a command, opens the editor on PRESET (default builtin:earth-clear); it needs a display.\n"
      "Run 'skyeditor COMMAND --help' for the options of a command.\n"
      "Exit codes: 0 success, 1 the command failed, 2 bad command line.");

  EditorOptions editor;
  app.add_option("preset", editor.preset, "Preset file or builtin:NAME to open in the editor")->type_name("PRESET");
  std::string size;
  app.add_option("--size", size, "Editor window size, WIDTHxHEIGHT (default 1280x720)")->type_name("WxH");
  app.add_option("--frames", editor.frames, "Render this many frames, then exit (tests)")
      ->type_name("N")
      ->check(DecimalInteger())
      ->check(CLI::Range(1, 1000000));
  app.add_option("--screenshot", editor.screenshot,
                 "After --frames or --script: save the viewport (no UI) as PNG at the window's size")
      ->type_name("PATH");
  app.add_option("--script", editor.script, "Run editor commands from a file, one per frame, then exit (docs/cli.md)")
      ->type_name("FILE");

  const std::vector<Command> commands = {
      RegisterValidateCommand(app),
      RegisterPresetsCommand(app),
      RegisterRenderCommand(app),
      RegisterBenchCommand(app),
      RegisterReportCommand(app),
      RegisterTestCommand(app),
      RegisterExportShCommand(app),
      RegisterExportCommand(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version arrive as "errors" with exit code 0; everything else is a usage error.
    const int code = app.exit(error, out, err);
    return code == 0 ? kExitOk : kExitUsage;
  }

  const CommandContext context{out, err};
  for (const Command& command : commands) {
    if (command.app->parsed()) return command.run(context);
  }
  if (!editor.screenshot.empty() && editor.frames == 0 && editor.script.empty()) {
    err << "skyeditor: --screenshot needs --frames N or --script FILE\n";
    return kExitUsage;
  }
  if (!size.empty()) {
    // WIDTHxHEIGHT in decimal digits; the window's framebuffer is rendered, so the image limits apply.
    const std::size_t x = size.find('x');
    const auto digits = [](const std::string& text) {
      return !text.empty() && text.size() <= 6 && text.find_first_not_of("0123456789") == std::string::npos;
    };
    const std::string width_text = x == std::string::npos ? std::string() : size.substr(0, x);
    const std::string height_text = x == std::string::npos ? std::string() : size.substr(x + 1);
    const int width = digits(width_text) ? std::stoi(width_text) : 0;
    const int height = digits(height_text) ? std::stoi(height_text) : 0;
    std::string problem;
    if (width < 64 || height < 64 || width > render::kMaxImageDimension || height > render::kMaxImageDimension) {
      problem = "expected WIDTHxHEIGHT between 64x64 and " + std::to_string(render::kMaxImageDimension) + "x" +
                std::to_string(render::kMaxImageDimension);
    } else {
      problem = render::CheckImageSize(width, height);
    }
    if (!problem.empty()) {
      err << "skyeditor: --size: " << problem << ", got \"" << size << "\"\n";
      return kExitUsage;
    }
    editor.width = width;
    editor.height = height;
  }
  // A bare word that is no file is more likely a mistyped command than a preset.
  if (!editor.preset.empty() && !editor.preset.starts_with("builtin:") &&
      editor.preset.find_first_of("./") == std::string::npos && !std::filesystem::exists(editor.preset)) {
    err << "skyeditor: \"" << editor.preset
        << "\" is not a command and no preset file (commands: validate, presets, render, bench, report, test, export-sh, export; see --help)\n";
    return kExitUsage;
  }
  return RunEditor(editor, context);
}

}  // namespace sky::app
