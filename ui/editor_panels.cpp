// Menu, file dialog, unsaved-changes dialog, overlay and status line (ui/editor_panels.h).
#include "ui/editor_panels.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <string_view>

#include "renderer/core/scene_fields.h"
#include "ui/file_names.h"
#include "ui/undo_label.h"

namespace sky::ui {
namespace {

constexpr const char* kFileDialogId = "File##dialog";
constexpr const char* kUnsavedDialogId = "Unsaved changes";

std::string_view Extension(const std::string& name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos ? std::string_view() : std::string_view(name).substr(dot);
}

bool Shown(FileDialogMode mode, const DirectoryEntry& entry) {
  if (entry.is_directory) return true;
  const std::string_view ext = Extension(entry.name);
  if (mode == FileDialogMode::kExportEnvironment) return ext == ".hdr" || ext == ".exr";
  if (mode == FileDialogMode::kExportCubeMap) return ext == ".hdr" || ext == ".exr" || ext == ".png";
  if (mode == FileDialogMode::kExportUnreal) return ext == ".t3d" || ext == ".txt" || ext == ".py";
  if (mode == FileDialogMode::kOpen) return IsPresetFileName(entry.name);  // not screenshot sidecars
  return ext == ".json";
}

std::string Parent(const std::string& directory) {
  if (directory.size() <= 1) return "/";
  std::string trimmed = directory.back() == '/' ? directory.substr(0, directory.size() - 1) : directory;
  const std::size_t slash = trimmed.rfind('/');
  return slash == 0 || slash == std::string::npos ? "/" : trimmed.substr(0, slash);
}

std::string Join(const std::string& directory, const std::string& name) {
  return directory.empty() || directory.back() == '/' ? directory + name : directory + "/" + name;
}

const char* Title(FileDialogMode mode) {
  switch (mode) {
    case FileDialogMode::kOpen:
      return "Open preset";
    case FileDialogMode::kSaveAs:
      return "Save preset as";
    case FileDialogMode::kExportEnvironment:
      return "Export environment map (equirect, linear radiance)";
    case FileDialogMode::kExportCubeMap:
      return "Export cube map (horizontal cross: .png display image, .hdr or .exr linear radiance)";
    case FileDialogMode::kExportSh:
      return "Export SH irradiance (order 2, JSON)";
    case FileDialogMode::kExportUnreal:
      return "Export Unreal SkyAtmosphere (.t3d properties, or .py editor script)";
    case FileDialogMode::kClosed:
      break;
  }
  return "";
}

}  // namespace

void FileDialogState::Open(FileDialogMode new_mode, std::string start_directory, std::string start_path) {
  mode = new_mode;
  directory = std::move(start_directory);
  path = std::move(start_path);
  needs_listing = true;
}

std::vector<Intent> DrawMainMenu(const MenuState& state, FileDialogState& dialog) {
  std::vector<Intent> intents;
  if (!ImGui::BeginMainMenuBar()) return intents;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) intents.push_back({IntentType::kNew, {}});
    if (ImGui::MenuItem("Open...", "Ctrl+O")) intents.push_back({IntentType::kOpen, {}});
    if (state.show_browser && ImGui::MenuItem("Preset browser...", nullptr, *state.show_browser)) {
      intents.push_back({IntentType::kShowBrowser, {}});
    }
    if (ImGui::BeginMenu("Built-in presets")) {
      for (const std::string& name : state.builtins) {
        if (ImGui::MenuItem(name.c_str())) intents.push_back({IntentType::kOpenBuiltin, name});
      }
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Recent", !state.recent.empty())) {
      for (const std::string& path : state.recent) {
        if (ImGui::MenuItem(path.c_str())) intents.push_back({IntentType::kOpen, path});
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) intents.push_back({IntentType::kSave, {}});
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) intents.push_back({IntentType::kSaveAs, {}});
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot", "F12")) intents.push_back({IntentType::kScreenshot, {}});
    if (state.show_sequence) ImGui::MenuItem("Render sequence...", nullptr, state.show_sequence);
    if (ImGui::BeginMenu("Export")) {
      const auto entry = [&](const char* label, FileDialogMode mode) {
        // The folder and a name from the preset's, as Save As (it opened on an empty path before).
        if (ImGui::MenuItem(label))
          dialog.Open(mode, state.directory, SuggestedPath(mode, state.directory, state.name));
      };
      entry("Environment map (equirect)...", FileDialogMode::kExportEnvironment);
      entry("Cube map...", FileDialogMode::kExportCubeMap);
      entry("SH irradiance (JSON)...", FileDialogMode::kExportSh);
      entry("Unreal SkyAtmosphere...", FileDialogMode::kExportUnreal);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) intents.push_back({IntentType::kQuit, {}});
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string undo = state.can_undo ? "Undo " + ForDisplay(state.undo_label) : std::string("Undo");
    const std::string redo = state.can_redo ? "Redo " + ForDisplay(state.redo_label) : std::string("Redo");
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, state.can_undo))
      intents.push_back({IntentType::kUndo, {}});
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, state.can_redo))
      intents.push_back({IntentType::kRedo, {}});
    if (state.show_history) {
      ImGui::Separator();
      ImGui::MenuItem("History", nullptr, state.show_history);
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (state.show_inspector) ImGui::MenuItem("Inspector", "Tab", state.show_inspector);
    if (state.show_overlay) ImGui::MenuItem("Overlay", "F1", state.show_overlay);
    if (state.show_accuracy) ImGui::MenuItem("Accuracy", nullptr, state.show_accuracy);
    if (state.show_exposure) ImGui::MenuItem("Exposure", "F2", state.show_exposure);
    if (state.false_colour) ImGui::MenuItem("False colour", "F3", state.false_colour);
    if (state.show_snapshots) ImGui::MenuItem("Snapshots (A/B)", nullptr, state.show_snapshots);
    if (ImGui::MenuItem("Preset camera", "Home")) intents.push_back({IntentType::kResetCamera, {}});
    if (state.render_scale) {
      ImGui::SetNextItemWidth(120.0f);
      ImGui::SliderFloat("render scale", state.render_scale, 0.25f, 1.0f, "%.2f");
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Viewport resolution while the scene changes; a still scene is redrawn at full size");
      }
    }
    ImGui::EndMenu();
  }
  if (state.show_help && ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Controls and shortcuts", nullptr, state.show_help);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
  return intents;
}

std::vector<Intent> DrawFileDialog(FileDialogState& dialog) {
  std::vector<Intent> intents;
  if (dialog.mode == FileDialogMode::kClosed) return intents;
  if (!ImGui::IsPopupOpen(kFileDialogId)) ImGui::OpenPopup(kFileDialogId);
  ImGui::SetNextWindowSize(ImVec2(640.0f, 420.0f), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(kFileDialogId, nullptr)) return intents;
  ImGui::TextUnformatted(Title(dialog.mode));
  if (ImGui::Button("Up")) {
    dialog.directory = Parent(dialog.directory);
    dialog.needs_listing = true;
  }
  ImGui::SameLine();
  ImGui::TextUnformatted(dialog.directory.c_str());
  const bool sized = dialog.mode == FileDialogMode::kExportEnvironment || dialog.mode == FileDialogMode::kExportCubeMap;
  const float footer = ImGui::GetFrameHeightWithSpacing() * (sized ? 3.2f : 2.2f);
  ImGui::BeginChild("entries", ImVec2(0.0f, -footer), true);
  if (!dialog.listing_error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", dialog.listing_error.c_str());
  std::string enter_directory;
  for (const DirectoryEntry& entry : dialog.entries) {
    if (!Shown(dialog.mode, entry)) continue;
    const std::string label = entry.is_directory ? entry.name + "/" : entry.name;
    const std::string full = Join(dialog.directory, entry.name);
    if (ImGui::Selectable(label.c_str(), dialog.path == full, ImGuiSelectableFlags_AllowDoubleClick)) {
      if (entry.is_directory) {
        if (ImGui::IsMouseDoubleClicked(0)) enter_directory = full;
      } else {
        dialog.path = full;
      }
    }
  }
  ImGui::EndChild();
  if (!enter_directory.empty()) {
    dialog.directory = enter_directory;
    dialog.needs_listing = true;
  }
  if (dialog.mode == FileDialogMode::kExportEnvironment) {
    ImGui::SetNextItemWidth(200.0f);
    ImGui::InputInt("width", &dialog.export_width, 256, 1024);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(200.0f);
    ImGui::InputInt("height", &dialog.export_height, 128, 512);
    dialog.export_width = std::clamp(dialog.export_width, 8, 16384);
    dialog.export_height = std::clamp(dialog.export_height, 4, 8192);
  }
  if (dialog.mode == FileDialogMode::kExportCubeMap) {
    ImGui::SetNextItemWidth(200.0f);
    ImGui::InputInt("face size", &dialog.cube_face_size, 64, 256);
    dialog.cube_face_size = std::clamp(dialog.cube_face_size, 4, 8192);
  }
  ImGui::SetNextItemWidth(-120.0f);
  const bool entered = ImGui::InputText("path", &dialog.path, ImGuiInputTextFlags_EnterReturnsTrue);
  const bool ok = ImGui::Button("OK") || entered;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  if (ok && !dialog.path.empty()) {
    switch (dialog.mode) {
      case FileDialogMode::kOpen:
        intents.push_back({IntentType::kOpen, dialog.path});
        break;
      case FileDialogMode::kSaveAs:
        intents.push_back({IntentType::kSaveAs, dialog.path});
        break;
      case FileDialogMode::kExportEnvironment:
        intents.push_back({IntentType::kExportEnvironment, dialog.path, dialog.export_width, dialog.export_height});
        break;
      case FileDialogMode::kExportCubeMap:
        intents.push_back({IntentType::kExportCubeMap, dialog.path, dialog.cube_face_size, dialog.cube_face_size});
        break;
      case FileDialogMode::kExportSh:
        intents.push_back({IntentType::kExportSh, dialog.path});
        break;
      case FileDialogMode::kExportUnreal:
        intents.push_back({IntentType::kExportUnreal, dialog.path});
        break;
      case FileDialogMode::kClosed:
        break;
    }
  }
  if ((ok && !dialog.path.empty()) || cancel) {
    dialog.mode = FileDialogMode::kClosed;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return intents;
}

std::vector<Intent> DrawOverwriteDialog(const std::string& path) {
  std::vector<Intent> intents;
  constexpr const char* kId = "Replace the file?###overwrite";
  if (!path.empty() && !ImGui::IsPopupOpen(kId)) ImGui::OpenPopup(kId);
  if (!ImGui::BeginPopupModal(kId, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return intents;
  ImGui::Text("%s already exists.", path.c_str());
  ImGui::TextUnformatted("Replace it with this preset?");
  if (ImGui::Button("Replace")) intents.push_back({IntentType::kOverwriteReplace, path});
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    intents.push_back({IntentType::kOverwriteCancel, path});
  }
  if (!intents.empty() || path.empty()) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return intents;
}

std::vector<Intent> DrawHistoryWindow(bool* open, const std::vector<std::string>& steps,
                                      std::size_t current) {
  std::vector<Intent> intents;
  if (!*open) return intents;
  ImGui::SetNextWindowSize(ImVec2(420.0f, 320.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("History", open)) {
    ImGui::TextDisabled("Click a step to go back (or forward) to it;");
    ImGui::TextDisabled("the next edit drops the steps after it.");
    if (ImGui::BeginChild("steps")) {
      for (std::size_t i = 0; i < steps.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        const std::string text = std::to_string(i) + "  " + ForDisplay(steps[i]);
        if (i > current)
          ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        if (ImGui::Selectable(text.c_str(), i == current) && i != current) {
          Intent intent{IntentType::kGoToHistory, {}};
          intent.width = static_cast<int>(i);
          intents.push_back(intent);
        }
        if (i > current) ImGui::PopStyleColor();
        ImGui::PopID();
      }
    }
    ImGui::EndChild();
  }
  ImGui::End();
  return intents;
}

std::span<const ControlHelp> ViewportControls() {
  static const ControlHelp kControls[] = {
      {"Right-drag", "Look around"},
      {"W / S, A / D, E / Q", "Fly forward / back, left / right, up / down"},
      {"Scroll wheel", "Flying speed x1.25 per notch"},
      {"Ctrl + left-drag", "Put the sun where the pointer is (the time-of-day arc turns with it)"},
      {"Home", "Back to the preset's camera"},
      {"F12", "Screenshot (PNG and its preset, .shot.json)"},
      {"F1 / Tab", "Overlay / inspector on and off"},
      {"Ctrl+N, Ctrl+O", "New, Open"},
      {"Ctrl+S, Ctrl+Shift+S", "Save, Save As"},
      {"Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y", "Undo, Redo"},
      {"Ctrl+Q", "Quit"},
      {"R beside a control", "Back to the value the preset was opened with; right-click it for the default"},
      {"Ctrl+click a slider", "Type a value"},
  };
  return kControls;
}

void DrawHelpWindow(bool* open) {
  if (!*open) return;
  ImGui::SetNextWindowSize(ImVec2(560.0f, 380.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Controls and shortcuts", open)) {
    if (ImGui::BeginTable("controls", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      for (const ControlHelp& control : ViewportControls()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(control.input);
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", control.effect);
      }
      ImGui::EndTable();
    }
    ImGui::TextDisabled("Keys act on the viewport only while no text field has the keyboard.");
  }
  ImGui::End();
}

bool DrawFirstStartHint() {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x * 0.5f,
                                 viewport->WorkPos.y + viewport->WorkSize.y - 48.0f),
                          ImGuiCond_Always, ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.75f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoMove;
  bool dismissed = false;
  if (ImGui::Begin("first start hint", nullptr, flags)) {
    ImGui::TextUnformatted("Right-drag to look, W A S D E Q to fly, Ctrl + drag to move the sun.");
    ImGui::TextUnformatted("Help > Controls and shortcuts lists them all.");
    dismissed = ImGui::Button("Got it");
  }
  ImGui::End();
  return dismissed;
}

std::vector<Intent> DrawUnsavedDialog(bool open, const std::string& document_name) {
  std::vector<Intent> intents;
  if (open && !ImGui::IsPopupOpen(kUnsavedDialogId)) ImGui::OpenPopup(kUnsavedDialogId);
  if (!ImGui::BeginPopupModal(kUnsavedDialogId, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return intents;
  ImGui::Text("\"%s\" has unsaved changes.", document_name.c_str());
  if (ImGui::Button("Save")) intents.push_back({IntentType::kUnsavedSave, {}});
  ImGui::SameLine();
  if (ImGui::Button("Discard")) intents.push_back({IntentType::kUnsavedDiscard, {}});
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) intents.push_back({IntentType::kUnsavedCancel, {}});
  if (!intents.empty() || !open) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return intents;
}

void DrawOverlay(const OverlayInfo& info) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x - 10.0f, viewport->WorkPos.y + 10.0f),
                          ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.55f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("overlay", nullptr, flags)) {
    if (info.frame_ms > 0.0) {
      ImGui::Text("scene frame %.2f ms GPU (%.1f fps)", info.frame_ms, 1000.0 / info.frame_ms);
    } else {
      ImGui::TextUnformatted("scene frame: measuring");
    }
    ImGui::Text("presented %.0f fps (wall clock), editor frame %.2f ms", info.presented_fps, info.cpu_frame_ms);
    if (info.rendering_idle) ImGui::TextUnformatted("(scene unchanged: not redrawn)");
    for (const auto& [name, ms] : info.passes) ImGui::Text("  %s %.3f ms", name.c_str(), ms);
    ImGui::Text("%d x %d, %s", info.width, info.height, std::string(core::MethodText(info.method)).c_str());
    ImGui::TextUnformatted(info.renderer.c_str());
  }
  ImGui::End();
}

void DrawStatusLine(const std::string& message, bool error, float height) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x, viewport->Pos.y + viewport->Size.y - height));
  ImGui::SetNextWindowSize(ImVec2(viewport->Size.x, height));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("status", nullptr, flags)) {
    const std::string text = ForDisplay(message);  // undo labels' arrows
    if (error) {
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", text.c_str());
    } else {
      ImGui::TextUnformatted(text.c_str());
    }
  }
  ImGui::End();
}

}  // namespace sky::ui
