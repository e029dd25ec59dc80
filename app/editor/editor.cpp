// The editor's main loop and wiring (app/editor/editor.h): it reads the input, draws the panels, sends
// their intents to one handler and carries out what is not the document's (captures, exports, the
// browser). The parts it wires: EditorWindow, Viewport, DocumentFiles, AccuracyRun, ui::StepCameraInput.
#include "app/editor/editor.h"

#include <epoxy/gl.h>
// GLFW after epoxy, without its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/editor/accuracy_run.h"
#include "app/editor/config_store.h"
#include "app/editor/document_files.h"
#include "app/editor/editor_script.h"
#include "app/editor/editor_window.h"
#include "app/editor/pipeline_export.h"
#include "app/editor/section_clipboard.h"
#include "app/editor/thumbnail_cache.h"
#include "app/editor/viewport.h"
#include "app/io/capture.h"
#include "app/io/image_io.h"
#include "app/io/sweep_render.h"
#include "presets/atomic_file.h"
#include "presets/builtin_presets.h"
#include "presets/preset.h"
#include "renderer/core/scene_fields.h"
#include "renderer/core/sun_arc.h"
#include "renderer/gl/framebuffer.h"
#include "renderer/gl/texture.h"
#include "renderer/render_size.h"
#include "renderer/sky_renderer.h"
#include "ui/camera_input.h"
#include "ui/document.h"
#include "ui/editor_panels.h"
#include "ui/exposure_panel.h"
#include "ui/file_names.h"
#include "ui/frame_pacing.h"
#include "ui/inspector.h"
#include "ui/preset_browser.h"
#include "ui/sequence_panel.h"
#include "ui/snapshots.h"
#include "ui/undo_label.h"
#include "ui/viewport_layout.h"

namespace sky::app {
namespace {

constexpr float kInspectorWidth = 430.0f;
constexpr float kStatusHeight = 28.0f;

std::string Timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &local);
  return text;
}

class Editor final : public EditorActions {
 public:
  Editor(const EditorOptions& options, const CommandContext& context) : options_(options), context_(context) {}
  ~Editor() override { Shutdown(); }
  Editor(const Editor&) = delete;
  Editor& operator=(const Editor&) = delete;

  int Run();

  // EditorActions: what scripts reach; the menu's actions through Dispatch, as the menu sends them.
  core::Result Dispatch(const ui::Intent& intent) override { return HandleOne(intent); }
  bool UnsavedQuestion() const override { return files_.guard().Waiting(); }
  core::Result Set(const std::string& pointer, const std::string& value,
                   const std::string& merge_key) override {
    return files_.SetField(pointer, value, merge_key);
  }
  void EndEdit() override { document_.EndEdit(); }
  const ui::Document& document() const override { return document_; }
  void RenderFrames(int count) override { pending_frames_ += std::max(count, 0); }
  core::Result WindowScreenshot(const std::string& path) override;
  core::Result MeasureAccuracy() override;
  bool MeasuringAccuracy() const override { return accuracy_.running(); }
  core::Result ApplyCheapest(double budget) override;
  core::Result SetTimeOfDay(double hours) override;
  void PlayTimeOfDay(double hours_per_second) override;
  void PauseTimeOfDay() override;
  core::Result RenderSequence(const std::string& sweep, const std::string& pattern, int width,
                              int height) override;
  bool RenderingSequence() const override { return sequence_ != nullptr; }
  core::Result ResetField(const std::string& pointer, bool to_default) override {
    return files_.ResetField(pointer, to_default);
  }
  core::Result OpenDialog(const std::string& kind) override { return files_.OpenDialog(kind); }
  const ui::FileDialogState& dialog() const override { return files_.dialog(); }
  void ShowHelp(bool show) override { show_help_ = show; }
  void SetFalseColour(bool on) override { false_colour_ = on; }
  void ShowOverlay(bool show) override { show_overlay_ = show; }
  void ShowExposure(bool show) override { show_exposure_ = show; }
  std::optional<double> ViewportExposureEv() const override;
  bool HintShown() const override { return show_hint_; }
  void ShowHistory(bool show) override { show_history_ = show; }
  core::Result CopySection(const std::string& section) override;
  core::Result PasteSection(const std::string& section) override {
    return files_.PasteSection(section, Clipboard());
  }
  core::Result TakeSnapshot(const std::string& name) override;
  core::Result RemoveSnapshot(const std::string& name) override;
  core::Result RestoreSnapshot(const std::string& name) override;
  core::Result Compare(const std::string& mode, const std::string& name) override;
  void ShowSnapshots(bool show) override { show_snapshots_ = show; }
  void ShowBrowser(bool show) override;
  void WaitForBrowser() override { browser_wait_ = show_browser_; }
  core::Result OpenBrowserCard(int index) override;
  std::size_t BrowserCardCount() const override { return browser_.size(); }
  core::Result SetSectionOpen(const std::string& section, bool open) override;
  bool SectionOpen(const std::string& section) const override {
    return inspector_state_.open_sections.contains(section);
  }
  void MoveInspector(int x, int y, int width, int height) override {
    move_inspector_ = {x, y, width, height};
  }
  std::array<int, 4> InspectorRect() const override { return inspector_rect_; }
  std::size_t SnapshotCount() const override { return snapshots_.all().size(); }
  void SetClipboard(const std::string& text) override { ImGui::SetClipboardText(text.c_str()); }
  std::string Clipboard() const override {
    const char* text = window_ ? ImGui::GetClipboardText() : nullptr;
    return text != nullptr ? text : "";
  }

 private:
  void PlayFrame();
  void SequenceFrame();
  void Start();
  void Shutdown();
  void Frame();
  void WaitForInput();
  std::vector<ui::Intent> DrawMenu();
  void DrawInspectorWindow(std::vector<ui::Intent>& intents);
  void LayOutViewport(int fb_width, int fb_height);
  void DrawExposureWindow();
  void DrawSequenceWindow();
  std::vector<ui::Intent> DrawFileDialogs(std::vector<ui::Intent>& intents);
  void DrawBrowserWindow();
  void DrawHistoryWindow(std::vector<ui::Intent>& intents);
  void DrawLoadErrors();
  void DrawOverlayAndStatus();
  void Present(int fb_width, int fb_height, std::chrono::steady_clock::time_point frame_begin);
  void HandleViewportInput();
  void HandleShortcuts();
  void Handle(const std::vector<ui::Intent>& intents);
  core::Result HandleOne(const ui::Intent& intent);
  // The captures and exports the intents ask for (the document's side is DocumentFiles').
  core::Result Screenshot(const std::string& path);
  core::Result ExportEnvironment(const std::string& path, int width, int height);
  core::Result ExportPipeline(const std::string& kind, const std::string& path, int size);
  void Status(const std::string& message, bool error = false);
  void DrawViewport(int fb_width, int fb_height);
  void DrawCompareLabels() const;
  void HandleSnapshotAction(const ui::SnapshotAction& action);
  void BrowserFrame();
  render::DisplayOptions ViewportDisplay() const;
  void WriteWindowShot(const std::string& path, int width, int height);
  render::SkyRenderer& CaptureRenderer() { return viewport_->CaptureRenderer(); }
  void Commit(const core::Scene& scene, const std::string& merge_key, const std::string& label = {}) {
    files_.Commit(scene, merge_key, label);
  }

  EditorOptions options_;
  const CommandContext& context_;
  std::unique_ptr<EditorWindow> window_;  // the window and ImGui (first: their GL context outlives the rest)
  std::unique_ptr<Viewport> viewport_;    // the scene's image, A/B, captures (app/editor/viewport.h)
  std::string gl_renderer_;                 // GL_RENDERER, read once
  std::vector<std::string> builtin_names_;  // the menu's built-in presets, listed once (each is parsed)

  // The document and its files, the unsaved-changes question, recent files, the file dialog.
  DocumentFiles files_{[this](const std::string& message, bool error) { Status(message, error); }};
  ui::Document& document_ = files_.document();
  bool show_help_ = false;      // Help > Controls and shortcuts
  bool show_history_ = false;   // Edit > History
  // View > Snapshots: A/B comparison; B renders on its own renderer (its LUTs and exposure its own).
  ui::Snapshots snapshots_;
  ui::SnapshotPanelState snapshot_panel_;
  bool show_snapshots_ = false;

  // File > Preset browser: a card per built-in and recent file; one thumbnail rendered (or read from
  // the cache) per editor frame.
  struct BrowserEntry {
    ui::BrowserCard card;
    std::optional<core::Scene> scene;  // none when the preset does not load
    gl::Texture texture;
    bool done = false;  // the thumbnail is shown, or cannot be made
  };
  std::vector<BrowserEntry> browser_;
  bool show_browser_ = false;
  std::filesystem::path sections_path_;               // inspector.json: the open sections across runs
  std::optional<std::array<int, 4>> move_inspector_;  // a script's move-inspector, for the next frame
  std::array<int, 4> inspector_rect_{};               // the inspector's window last frame, in points
  bool inspector_docked_ = true;                      // ... against the window's left edge
  bool browser_wait_ = false;  // a script waits for the thumbnails
  int thumbnails_rendered_ = 0;
  int thumbnails_cached_ = 0;
  bool show_hint_ =
      false;  // the first-start hint (no imgui.ini yet), until dismissed or the viewport is used
  ui::InspectorState inspector_state_;
  std::string status_ = "ready";
  bool status_error_ = false;
  bool quit_ = false;  // an unattended run's window was closed (an interactive close asks first)

  bool show_overlay_ = true;
  bool show_exposure_ = false;  // View > Exposure: the histogram (the viewport runs the exposure pass)
  bool false_colour_ = false;   // View > False colour: the clipping view, in the viewport and screenshots
  ui::PixelRect viewport_rect_;  // where the scene shows (ui/viewport_layout.h), from the last frame's layout
  bool show_inspector_ = true;
  ui::CameraInputState camera_input_;  // look, fly and sun drag in progress (ui/camera_input.h)
  bool was_playing_ = false;
  double frame_dt_s_ = 0.0;  // the last frame's duration (at most 0.1 s): flying and playing

  ui::PresentedRate presented_;  // frames per second on screen, from the wall clock
  int settle_frames_ = 0;  // frames to run without waiting after a wait (ImGui settles hover and popups)
  std::chrono::steady_clock::time_point start_time_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_frame_ = std::chrono::steady_clock::now();
  double cpu_frame_ms_ = 0.0;
  // Seconds since the editor started (steady clock).
  double Now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
  }

  // The Accuracy panel: a measurement in progress (one slice per frame) on its own renderer, its plot.
  AccuracyRun accuracy_{[this](const std::string& message, bool error) { Status(message, error); }};

  // File > Render sequence: the sweep in progress (one frame per editor frame) and its window.
  std::unique_ptr<SweepRender> sequence_;
  ui::SequencePanelState sequence_state_;
  ui::SequenceView sequence_view_;
  bool show_sequence_ = false;

  std::string window_shot_;        // the next frame, UI included, goes to this PNG
  std::string window_shot_error_;  // why the last one failed, until a script reports it
  std::unique_ptr<EditorScript> script_;
  int pending_frames_ = 0;
  int frames_done_ = 0;
  int exit_code_ = kExitOk;
};

// The window and ImGui (app/editor/editor_window.h), then what needs their GL context and settings folder.
void Editor::Start() {
  const std::filesystem::path config = ConfigDirectory();
  window_ = std::make_unique<EditorWindow>(options_.width, options_.height, config);
  show_hint_ = window_->first_start();
  files_.UseRecentFiles(config.empty() ? std::filesystem::path() : config / "recent.json");
  sections_path_ = config.empty() ? std::filesystem::path() : config / "inspector.json";
  if (const std::optional<std::set<std::string>> open = ReadOpenSections(sections_path_)) {
    inspector_state_.open_sections = *open;
    inspector_state_.apply_sections = true;
  }
  viewport_ = std::make_unique<Viewport>();
  gl_renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  for (const presets::BuiltinPresetInfo& info : presets::ListBuiltinPresets()) builtin_names_.push_back(info.name);
}

// The GL objects before the context they live in.
void Editor::Shutdown() {
  viewport_.reset();
  browser_.clear();
  accuracy_.ReleaseGl();
  window_.reset();
}

void Editor::Status(const std::string& message, bool error) {
  status_ = message;
  status_error_ = error;
  if (window_ != nullptr && (options_.frames > 0 || script_)) (error ? context_.err : context_.out) << message << "\n";
}

core::Result Editor::SetTimeOfDay(double hours) {
  if (!(hours >= 0.0 && hours <= 24.0)) return core::Result::Error("time of day: expected hours in [0, 24]");
  core::Scene scene = document_.scene();
  core::SetTimeOfDay(scene.sun, hours);
  Commit(scene, {});
  return {};
}

void Editor::PlayTimeOfDay(double hours_per_second) {
  inspector_state_.hours_per_second =
      std::clamp(hours_per_second, ui::kMinHoursPerSecond, ui::kMaxHoursPerSecond);
  inspector_state_.playing = true;
}

void Editor::PauseTimeOfDay() {
  inspector_state_.playing = false;
  document_.EndEdit();
}

core::Result Editor::RenderSequence(const std::string& sweep_text, const std::string& pattern, int width,
                                    int height) {
  const auto fail = [this](const std::string& message) {
    Status("sequence not started: " + message, true);
    return core::Result::Error(message);
  };
  const SweepParse sweep = ParseSweep(sweep_text);
  if (!sweep.sweep) return fail(sweep.error);
  if (std::string error = CheckFramePattern(pattern); !error.empty()) return fail(error);
  if (!ImageFormatFromPath(pattern))
    return fail("\"" + pattern + "\": unknown image extension (use .png, .hdr or .exr)");
  if (std::string error = render::CheckRenderSize(width, height); !error.empty()) return fail(error);
  presets::Preset preset = files_.CurrentPreset();
  sequence_ = std::make_unique<SweepRender>(preset, *sweep.sweep, pattern, width, height,
                                            render::Projection::kPerspective);
  sequence_view_ = {true, 0, sequence_->count(), {}};
  show_sequence_ = true;  // its window shows the progress and Cancel, and what is rendered
  sequence_state_ = {
      sweep.sweep->pointer, sweep.sweep->from, sweep.sweep->to, sweep.sweep->count, pattern, width, height};
  Status("rendering a sequence: " + std::to_string(sequence_->count()) + " frames " + pattern);
  return {};
}

// One frame of the sequence in progress per editor frame, on the capture renderer (its LUTs carry
// over from frame to frame).
void Editor::SequenceFrame() {
  if (!sequence_) return;
  SweepFrame frame;
  try {
    frame = sequence_->Step(CaptureRenderer());
  } catch (const std::exception& error) {
    frame.result = core::Result::Error(error.what());
  }
  sequence_view_.done = sequence_->done();
  sequence_view_.last = sequence_->Progress(frame);
  if (!frame.result) {
    Status("sequence stopped: " + sequence_view_.last, true);
    sequence_.reset();
    sequence_view_.running = false;
  } else if (sequence_->Done()) {
    Status("sequence: " + std::to_string(sequence_->count()) + " frames, last " + frame.path);
    sequence_.reset();
    sequence_view_.running = false;
  } else {
    Status(sequence_view_.last);
  }
}

// Playing the time of day: the sun advances by the frame's time at the inspector's speed; one run
// of playing is one undo step.
void Editor::PlayFrame() {
  if (!inspector_state_.playing) {
    if (was_playing_) document_.EndEdit();
    was_playing_ = false;
    return;
  }
  was_playing_ = true;
  core::Scene scene = document_.scene();
  core::SetTimeOfDay(scene.sun, core::AdvanceTimeOfDay(core::TimeOfDay(scene.sun), frame_dt_s_,
                                                       inspector_state_.hours_per_second));
  Commit(scene, std::string(ui::kTimeOfDayMergeKey));
}

std::optional<double> Editor::ViewportExposureEv() const {
  if (!viewport_) return std::nullopt;
  return viewport_->ExposureEv();
}

// The viewport as framed on screen: its rectangle's size, the viewport's exposure (auto exposure as
// adapted there, fixed for the capture) and view mode; a named capture's sidecar states the EV used.
core::Result Editor::Screenshot(const std::string& path) {
  const int width = viewport_rect_.width;
  const int height = viewport_rect_.height;
  if (width <= 0 || height <= 0) return core::Result::Error("the window has no size");
  core::Scene scene = snapshots_.Viewed(document_.scene());  // B when the viewport shows a snapshot
  const double exposure_ev = ViewportExposureEv().value_or(scene.camera.exposure_ev);
  const bool auto_exposure = scene.camera.exposure_mode == core::ExposureMode::kAuto;
  if (auto_exposure && ViewportExposureEv()) {
    scene.camera.exposure_mode = core::ExposureMode::kManual;
    scene.camera.exposure_ev = exposure_ev;
  }
  std::string target = path;
  std::string preset_copy;
  if (target.empty()) {
    const std::string stem = files_.DefaultSaveDirectory() + "/skyeditor-" + Timestamp();
    target = stem + ".png";
    preset_copy = stem + std::string(ui::kScreenshotSidecarSuffix);  // not offered by Open (ui/file_names.h)
  }
  render::SkyRenderer& capture = CaptureRenderer();
  render::DisplayOptions display;
  display.view = false_colour_ ? render::ViewMode::kFalseColour : render::ViewMode::kImage;
  capture.set_display(display);
  const core::Result rendered =
      RenderImageFile(capture, scene, width, height, render::Projection::kPerspective, target);
  if (!rendered) {
    Status("screenshot failed: " + rendered.error(), true);
    return rendered;
  }
  const double used_ev = capture.exposure().ev;
  std::string message = "screenshot " + target + " (" + std::to_string(width) + "x" + std::to_string(height) +
                        " at " + std::to_string(viewport_rect_.x) + "," + std::to_string(viewport_rect_.y) +
                        ", " + core::FormatNumber(std::round(used_ev * 100.0) / 100.0) + " EV" +
                        (auto_exposure ? " auto" : "") + (false_colour_ ? ", false colour" : "") + ")";
  if (!preset_copy.empty()) {
    // The document as it is, and under "capture" what this image used.
    const core::Result written =
        files_.WriteCaptureSidecar(preset_copy, {used_ev, auto_exposure, false_colour_, width, height});
    message += written ? ", preset " + preset_copy : ", preset copy failed: " + written.error();
  }
  Status(message);
  return {};
}

core::Result Editor::ExportEnvironment(const std::string& path, int width, int height) {
  const core::Result rendered = RenderImageFile(CaptureRenderer(), document_.scene(), width, height,
                                                render::Projection::kEquirect, path);
  if (!rendered) {
    Status("export failed: " + rendered.error(), true);
    return rendered;
  }
  Status("environment map " + path + " (" + std::to_string(width) + "x" + std::to_string(height) +
         " equirect, sky and planet ground, no terrain)");
  return {};
}

core::Result Editor::ExportPipeline(const std::string& kind, const std::string& path, int size) {
  const std::map<std::string, PipelineExport> kinds = {
      {"cube", PipelineExport::kCubeMap}, {"sh", PipelineExport::kSh}, {"unreal", PipelineExport::kUnreal}};
  const auto found = kinds.find(kind);
  if (found == kinds.end())
    return core::Result::Error("export-pipeline: unknown kind " + kind + " (cube, sh, unreal)");
  if (size < 1 || size > 8192) return core::Result::Error("export-pipeline: the face size must be 1 to 8192");
  const PipelineExportResult result =
      ExportForPipeline(CaptureRenderer(), document_.scene(), document_.name(), found->second, path, size);
  Status(result.result ? result.status : "export failed: " + result.result.error(), !result.result);
  return result.result;
}

void Editor::Handle(const std::vector<ui::Intent>& intents) {
  for (const ui::Intent& intent : intents) {
    try {
      HandleOne(intent);
    } catch (const std::exception& error) {  // an action that throws fails alone: the document stays
      Status(std::string("failed: ") + error.what(), true);
    }
  }
}

// One dispatcher for the menu, the shortcuts, the panels and scripts: the document's intents go to
// DocumentFiles (the unsaved-changes question included), the captures and the browser stay here.
core::Result Editor::HandleOne(const ui::Intent& intent) {
  if (DocumentFiles::Handles(intent.type)) return files_.Handle(intent);
  switch (intent.type) {
    case ui::IntentType::kScreenshot:  // path: empty for F12's name in the preset's folder
      return Screenshot(intent.path);
    case ui::IntentType::kExportEnvironment:
      return ExportEnvironment(intent.path, intent.width, intent.height);
    case ui::IntentType::kExportCubeMap:
      return ExportPipeline("cube", intent.path, intent.width);
    case ui::IntentType::kExportSh:
      return ExportPipeline("sh", intent.path, 1);
    case ui::IntentType::kExportUnreal:
      return ExportPipeline("unreal", intent.path, 1);
    case ui::IntentType::kShowBrowser:
      ShowBrowser(!show_browser_);
      return {};
    default:
      return core::Result::Error("unhandled intent");
  }
}

void Editor::HandleShortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;  // a text field keeps its own Ctrl+Z and friends
  const auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  std::vector<ui::Intent> intents;
  if (io.KeyCtrl) {
    if (pressed(GLFW_KEY_N)) intents.push_back({ui::IntentType::kNew, {}});
    if (pressed(GLFW_KEY_O)) intents.push_back({ui::IntentType::kOpen, {}});
    if (pressed(GLFW_KEY_S)) intents.push_back({io.KeyShift ? ui::IntentType::kSaveAs : ui::IntentType::kSave, {}});
    if (ImGui::IsKeyPressed(GLFW_KEY_Z, true)) intents.push_back({io.KeyShift ? ui::IntentType::kRedo : ui::IntentType::kUndo, {}});
    if (ImGui::IsKeyPressed(GLFW_KEY_Y, true)) intents.push_back({ui::IntentType::kRedo, {}});
    if (pressed(GLFW_KEY_Q)) intents.push_back({ui::IntentType::kQuit, {}});
  } else if (!io.WantCaptureKeyboard) {
    if (pressed(GLFW_KEY_F12)) intents.push_back({ui::IntentType::kScreenshot, {}});
    if (pressed(GLFW_KEY_HOME)) intents.push_back({ui::IntentType::kResetCamera, {}});
    if (pressed(GLFW_KEY_F1)) show_overlay_ = !show_overlay_;
    if (pressed(GLFW_KEY_F2)) show_exposure_ = !show_exposure_;
    if (pressed(GLFW_KEY_F3)) false_colour_ = !false_colour_;
    if (pressed(GLFW_KEY_TAB)) show_inspector_ = !show_inspector_;
  }
  Handle(intents);
}

// The keys and the mouse into ui::StepCameraInput (ui/camera_input.h), and its change into the document.
void Editor::HandleViewportInput() {
  const ImGuiIO& io = ImGui::GetIO();
  const auto now = std::chrono::steady_clock::now();
  const double dt = std::min(std::chrono::duration<double>(now - last_frame_).count(), ui::kMaxInputDtS);
  last_frame_ = now;
  frame_dt_s_ = dt;

  ui::ViewportInput input;
  input.mouse_free = !io.WantCaptureMouse;
  input.keys_free = !io.WantCaptureKeyboard;
  input.ctrl = io.KeyCtrl;
  input.right_clicked = ImGui::IsMouseClicked(ImGuiMouseButton_Right);
  input.right_down = ImGui::IsMouseDown(ImGuiMouseButton_Right);
  input.left_clicked = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  input.left_down = ImGui::IsMouseDown(ImGuiMouseButton_Left);
  input.wheel = io.MouseWheel;
  const auto down = [&](int key) { return window_->KeyDown(key); };
  input.w = down(GLFW_KEY_W);
  input.a = down(GLFW_KEY_A);
  input.s = down(GLFW_KEY_S);
  input.d = down(GLFW_KEY_D);
  input.e = down(GLFW_KEY_E);
  input.q = down(GLFW_KEY_Q);
  input.mouse_dx = io.MouseDelta.x;
  input.mouse_dy = io.MouseDelta.y;
  input.mouse_x = io.MousePos.x;
  input.mouse_y = io.MousePos.y;
  input.viewport = viewport_rect_;
  input.pixels_per_point = io.DisplayFramebufferScale.x;
  input.dt_s = dt;

  const ui::CameraInputChange change = ui::StepCameraInput(camera_input_, input, document_.scene());
  if (change.drag_ended) document_.EndEdit();
  if (change.speed_scale) Status("flying speed x" + std::to_string(*change.speed_scale).substr(0, 6));
  core::Scene scene = document_.scene();
  if (change.sun) {
    scene.sun = *change.sun;
    Commit(scene, ui::kSunDragMergeKey);
  }
  if (change.camera) {
    scene.camera = *change.camera;
    Commit(scene, ui::kCameraFlyMergeKey, "Camera moved");
  }
  if (change.flight_ended) document_.EndEdit();
}

// The viewport's view mode, histogram and, interactively, auto exposure's adaptation since the last
// render (scripts and --frames converge at once, as headless renders do).
render::DisplayOptions Editor::ViewportDisplay() const {
  render::DisplayOptions display;
  display.view = false_colour_ ? render::ViewMode::kFalseColour : render::ViewMode::kImage;
  display.measure = show_exposure_;
  const bool interactive = options_.frames == 0 && !script_;
  const std::optional<double> last = viewport_->last_render_s();
  if (interactive) display.adapt_dt_s = last ? std::min(Now() - *last, 0.25) : 0.0;
  return display;
}

// The scene into the visible viewport (viewport_rect_, top-left origin): with View > Snapshots it is the
// snapshot instead (B), or both, A left and B right (app/editor/viewport.h).
void Editor::DrawViewport(int fb_width, int fb_height) {
  const core::Scene scene = snapshots_.Viewed(document_.scene());
  const bool split = snapshots_.mode() == ui::CompareMode::kSplit;
  const core::Scene b = snapshots_.B(document_.scene());
  const bool interactive = options_.frames == 0 && !script_;
  Viewport::Request request;
  request.a = &scene;
  request.b = split ? &b : nullptr;
  request.display = ViewportDisplay();
  request.preview = interactive && *viewport_->render_scale() < 1.0f;
  request.now_s = Now();
  request.framebuffer_width = fb_width;
  request.framebuffer_height = fb_height;
  request.rect = viewport_rect_;
  if (const core::Result drawn = viewport_->Draw(request); !drawn) Status(drawn.error(), true);
}

// "A: current" and "B: NAME" at the bottom of their halves (with the overlay, F1).
void Editor::DrawCompareLabels() const {
  const ui::CompareMode mode = snapshots_.mode();
  if (mode == ui::CompareMode::kCurrent || !show_overlay_) return;
  const ImGuiIO& io = ImGui::GetIO();
  const float scale = io.DisplayFramebufferScale.x > 0.0f ? io.DisplayFramebufferScale.x : 1.0f;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const auto label = [&](const ui::PixelRect& part, const std::string& text) {
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const ImVec2 at(static_cast<float>(part.x) / scale + 8.0f,
                    static_cast<float>(part.y + part.height) / scale - size.y - 10.0f);
    draw->AddRectFilled(ImVec2(at.x - 4.0f, at.y - 2.0f), ImVec2(at.x + size.x + 4.0f, at.y + size.y + 2.0f),
                        IM_COL32(0, 0, 0, 170), 3.0f);
    draw->AddText(at, IM_COL32(255, 255, 255, 255), text.c_str());
  };
  const std::string b = "B: " + snapshots_.selected()->name;
  if (mode == ui::CompareMode::kSnapshot) {
    label(viewport_rect_, b + " (the inspector edits A)");
  } else {
    const ui::SplitRects parts = ui::SplitViewport(viewport_rect_);
    label(parts.left, "A: current");
    label(parts.right, b);
  }
}

// The browser's cards, listed again each time it opens: the built-ins, then the recent files (loaded to
// show their name and description; one that does not load says why and cannot be clicked).
void Editor::ShowBrowser(bool show) {
  show_browser_ = show;
  if (!show) return;
  browser_.clear();
  thumbnails_rendered_ = 0;
  thumbnails_cached_ = 0;
  std::vector<std::pair<std::string, bool>> sources;
  for (const std::string& name : builtin_names_)
    sources.emplace_back(std::string(presets::kBuiltinPrefix) + name, true);
  if (files_.recent() != nullptr) {
    for (const std::string& path : files_.recent()->paths()) sources.emplace_back(path, false);
  }
  for (const auto& [source, builtin] : sources) {
    BrowserEntry entry;
    entry.card.source = source;
    entry.card.builtin = builtin;
    const presets::LoadResult loaded = presets::LoadPreset(source);
    if (loaded.Ok()) {
      entry.card.title = loaded.preset->name;
      entry.card.description = loaded.preset->description;
      entry.scene = loaded.preset->scene;
    } else {
      entry.card.title = std::filesystem::path(source).filename().string();
      entry.card.description = presets::JoinDiagnostics(loaded.diagnostics);
      entry.card.loadable = false;
      entry.done = true;
    }
    browser_.push_back(std::move(entry));
  }
}

// One thumbnail per frame: from the cache when a file of its hash is there, else rendered small on the
// capture renderer (the image the headless `render` draws) and written to the cache.
void Editor::BrowserFrame() {
  if (!show_browser_) {
    browser_wait_ = false;
    return;
  }
  const auto pending =
      std::find_if(browser_.begin(), browser_.end(), [](const BrowserEntry& e) { return !e.done; });
  if (pending == browser_.end()) {
    if (browser_wait_) {
      Status("preset browser: " + std::to_string(browser_.size()) + " presets, " +
             std::to_string(thumbnails_rendered_) + " thumbnails rendered, " +
             std::to_string(thumbnails_cached_) + " from the cache");
    }
    browser_wait_ = false;
    return;
  }
  BrowserEntry& entry = *pending;
  entry.done = true;
  presets::Preset preset;
  preset.scene = *entry.scene;
  const std::filesystem::path directory = ThumbnailDirectory();
  const std::filesystem::path file =
      directory.empty() ? std::filesystem::path()
                        : directory / ThumbnailFileName(preset, kThumbnailWidth, kThumbnailHeight);
  Thumbnail thumbnail;
  if (!file.empty()) thumbnail = ReadThumbnail(file);
  if (!file.empty() && thumbnail.error.empty() && thumbnail.width == kThumbnailWidth &&
      thumbnail.height == kThumbnailHeight) {
    ++thumbnails_cached_;
  } else {
    try {
      render::SkyRenderer& capture = CaptureRenderer();
      capture.Render(preset.scene, kThumbnailWidth, kThumbnailHeight, render::Projection::kPerspective);
      thumbnail = {kThumbnailWidth, kThumbnailHeight, capture.ReadDisplayRgba8(), {}};
    } catch (const std::exception& error) {
      entry.card.description = std::string("no thumbnail: ") + error.what();
      return;
    }
    ++thumbnails_rendered_;
    if (!file.empty()) {  // best effort: a cache that cannot be written costs a render next time
      std::error_code error;
      std::filesystem::create_directories(directory, error);
      const EncodedImage png = EncodePng(thumbnail.rgba, thumbnail.width, thumbnail.height);
      if (png.Ok()) presets::WriteFileAtomically(file, png.bytes);
    }
  }
  std::vector<float> texels(thumbnail.rgba.size());
  for (std::size_t i = 0; i < thumbnail.rgba.size(); ++i)
    texels[i] = static_cast<float>(thumbnail.rgba[i]) / 255.0f;
  entry.texture =
      gl::Texture::Create2D("thumbnail", thumbnail.width, thumbnail.height, gl::TextureFormat::kRGBA8);
  entry.texture.Upload(texels);
  entry.texture.SetFilter(GL_LINEAR);
  entry.card.texture = entry.texture.id();
  entry.card.texture_width = thumbnail.width;
  entry.card.texture_height = thumbnail.height;
}

// A card's click: as File > Open (or a built-in from the menu), through the unsaved-changes question.
core::Result Editor::OpenBrowserCard(int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= browser_.size()) {
    return core::Result::Error("the browser has no preset " + std::to_string(index) + " (" +
                               std::to_string(browser_.size()) + " listed)");
  }
  const BrowserEntry& entry = browser_[static_cast<std::size_t>(index)];
  if (!entry.card.loadable) return core::Result::Error(entry.card.source + ": " + entry.card.description);
  const std::string source = entry.card.source;
  if (entry.card.builtin) {
    HandleOne({ui::IntentType::kOpenBuiltin, source.substr(presets::kBuiltinPrefix.size())});
  } else {
    HandleOne({ui::IntentType::kOpen, source});
  }
  return {};
}

// A section's Copy: its fields as preset JSON on the clipboard (app/editor/section_clipboard.h).
core::Result Editor::CopySection(const std::string& section) {
  const std::string text = files_.CopySection(section);
  if (text.empty()) return core::Result::Error(section + ": not a preset section");
  SetClipboard(text);
  Status("copied the " + ui::SectionTitle(section) + " section as JSON (" + std::to_string(text.size()) +
         " bytes)");
  return {};
}

core::Result Editor::SetSectionOpen(const std::string& section, bool open) {
  const auto sections = core::SceneSections();
  if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
    return core::Result::Error(
        section + ": no such section (planet, rayleigh, mie, ozone, sun, camera, terrain, render)");
  }
  if (open) {
    inspector_state_.open_sections.insert(section);
  } else {
    inspector_state_.open_sections.erase(section);
  }
  inspector_state_.apply_sections = true;
  inspector_state_.sections_changed = true;
  return {};
}

core::Result Editor::TakeSnapshot(const std::string& name) {
  if (core::Result taken = snapshots_.Take(name, document_.scene()); !taken) {
    Status("no snapshot: " + taken.error(), true);
    return taken;
  }
  Status("snapshot " + name + " taken (" + std::to_string(snapshots_.all().size()) + " of " +
         std::to_string(ui::kMaxSnapshots) + ")");
  return {};
}

core::Result Editor::RemoveSnapshot(const std::string& name) {
  if (!snapshots_.Remove(name)) return core::Result::Error("no snapshot " + name);
  Status("snapshot " + name + " deleted");
  return {};
}

core::Result Editor::RestoreSnapshot(const std::string& name) {
  const ui::Snapshot* snapshot = snapshots_.Find(name);
  if (snapshot == nullptr) return core::Result::Error("no snapshot " + name);
  Commit(snapshot->scene, {}, "Restore snapshot " + name);
  Status("snapshot " + name + " restored (one undo step)");
  return {};
}

core::Result Editor::Compare(const std::string& mode, const std::string& name) {
  if (!name.empty() && !snapshots_.Select(name)) return core::Result::Error("no snapshot " + name);
  if (mode == "a") {
    snapshots_.set_mode(ui::CompareMode::kCurrent);
  } else if (mode == "b" || mode == "split") {
    if (snapshots_.selected() == nullptr)
      return core::Result::Error("no snapshot to compare with: take one first");
    snapshots_.set_mode(mode == "b" ? ui::CompareMode::kSnapshot : ui::CompareMode::kSplit);
  } else {
    return core::Result::Error("compare: expected a, b or split, got " + mode);
  }
  Status(mode == "a" ? std::string("viewport: the current scene (A)")
                     : "viewport: " + std::string(mode == "b" ? "snapshot " : "split, A | ") +
                           snapshots_.selected()->name);
  return {};
}

void Editor::HandleSnapshotAction(const ui::SnapshotAction& action) {
  using Type = ui::SnapshotAction::Type;
  switch (action.type) {
    case Type::kNone:
      break;
    case Type::kTake:
      TakeSnapshot(action.name);
      break;
    case Type::kRemove:
      RemoveSnapshot(action.name);
      break;
    case Type::kSelect:
      snapshots_.Select(action.name);
      break;
    case Type::kRestore:
      RestoreSnapshot(action.name);
      break;
    case Type::kMode:
      Compare(action.mode == ui::CompareMode::kCurrent    ? "a"
              : action.mode == ui::CompareMode::kSnapshot ? "b"
                                                          : "split",
              {});
      break;
  }
}

core::Result Editor::MeasureAccuracy() {
  accuracy_.Measure(document_.scene());
  return {};
}

core::Result Editor::ApplyCheapest(double budget) {
  core::Scene scene = document_.scene();
  std::string label;
  if (core::Result applied = accuracy_.ApplyCheapest(budget, scene, label); !applied) return applied;
  Commit(scene, {}, "Accuracy: apply " + label);
  Status("applied " + label);
  return {};
}

core::Result Editor::WindowScreenshot(const std::string& path) {
  const std::optional<ImageFormat> format = ImageFormatFromPath(path);
  if (format != ImageFormat::kPng)
    return core::Result::Error(path + ": a window screenshot is a PNG; use a .png path");
  window_shot_ = path;
  window_shot_error_.clear();
  return {};
}

void Editor::WriteWindowShot(const std::string& path, int width, int height) {
  if (const core::Result written = window_->SaveScreenshot(path, width, height); !written) {
    window_shot_error_ = "window screenshot failed: " + written.error();
    Status(window_shot_error_, true);
  } else {
    Status("window screenshot " + path);
  }
}

// One editor frame: wait for input (or not), read it, draw the panels, carry out their intents through
// one handler, draw the viewport and the UI, present.
void Editor::Frame() {
  WaitForInput();
  const auto frame_begin = std::chrono::steady_clock::now();
  if (window_->TakeCloseRequest()) {
    if (options_.frames > 0 || script_) {
      quit_ = true;
    } else {
      Handle({{ui::IntentType::kQuit, {}}});
    }
  }
  const auto [fb_width, fb_height] = window_->FramebufferSize();
  window_->NewFrame();

  HandleShortcuts();
  HandleViewportInput();
  PlayFrame();

  std::vector<ui::Intent> intents = DrawMenu();
  DrawInspectorWindow(intents);
  LayOutViewport(fb_width, fb_height);
  DrawExposureWindow();
  accuracy_.Frame(document_.name());
  accuracy_.DrawPanel(document_.scene(), [this](double budget) { ApplyCheapest(budget); });
  SequenceFrame();
  DrawSequenceWindow();
  const std::vector<ui::Intent> unsaved_intents = DrawFileDialogs(intents);
  ui::DrawHelpWindow(&show_help_);
  HandleSnapshotAction(ui::DrawSnapshotPanel(&show_snapshots_, snapshots_, snapshot_panel_));
  BrowserFrame();
  DrawBrowserWindow();
  DrawCompareLabels();
  DrawHistoryWindow(intents);
  if (show_hint_ && (ui::DrawFirstStartHint() || camera_input_.looking || camera_input_.flying ||
                     camera_input_.dragging_sun)) {
    show_hint_ = false;
  }
  intents.insert(intents.end(), unsaved_intents.begin(), unsaved_intents.end());
  DrawLoadErrors();
  DrawOverlayAndStatus();

  Handle(intents);
  window_->SetTitle(document_.Title());
  Present(fb_width, fb_height, frame_begin);
}

// An idle editor sleeps until input arrives (or the full-size image is due), instead of spinning.
void Editor::WaitForInput() {
  const bool interactive = options_.frames == 0 && !script_;
  const bool held = ImGui::IsAnyMouseDown() || camera_input_.flying || camera_input_.looking ||
                    camera_input_.dragging_sun || inspector_state_.playing;
  const double wait_s = ui::WaitTimeoutS({.busy = !interactive || !viewport_->idle() || held ||
                                                  accuracy_.running() || sequence_ || settle_frames_ > 0,
                                          .full_size_pending = viewport_->pacing().full_size_pending(),
                                          .seconds_until_full = viewport_->pacing().SecondsUntilFull(Now())});
  window_->WaitEvents(wait_s);
  if (wait_s > 0.0) {
    settle_frames_ = 2;
  } else if (settle_frames_ > 0) {
    --settle_frames_;
  }
}

// The main menu bar (ui::DrawMainMenu): its intents, and the View toggles it sets in place.
std::vector<ui::Intent> Editor::DrawMenu() {
  ui::MenuState menu;
  menu.can_undo = document_.CanUndo();
  menu.can_redo = document_.CanRedo();
  menu.undo_label = document_.UndoLabel();
  menu.redo_label = document_.RedoLabel();
  menu.show_history = &show_history_;
  menu.show_snapshots = &show_snapshots_;
  menu.show_browser = &show_browser_;
  menu.has_path = !document_.path().empty();
  menu.builtins = builtin_names_;
  if (files_.recent() != nullptr) menu.recent = files_.recent()->paths();
  menu.show_overlay = &show_overlay_;
  menu.show_inspector = &show_inspector_;
  menu.render_scale = viewport_->render_scale();
  menu.show_accuracy = accuracy_.shown();
  menu.show_sequence = &show_sequence_;
  menu.show_help = &show_help_;
  menu.show_exposure = &show_exposure_;
  menu.false_colour = &false_colour_;
  menu.directory = files_.DefaultSaveDirectory();
  menu.name = document_.name();
  return ui::DrawMainMenu(menu, files_.dialog());
}

// The inspector's window: the name, the description and every field (ui::DrawInspector), committed as
// edits; its Preset camera is an intent.
void Editor::DrawInspectorWindow(std::vector<ui::Intent>& intents) {
  if (!show_inspector_) return;
  // Movable and resizable; imgui.ini keeps where it was. At the window's left edge it is a column the
  // viewport starts right of; moved away from it, it floats over the scene.
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  if (move_inspector_) {
    const std::array<int, 4>& r = *move_inspector_;
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(r[0]), static_cast<float>(r[1])));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(r[2]), static_cast<float>(r[3])));
    move_inspector_.reset();
  } else {
    // Below the main menu bar (one frame height): on the first frame the viewport's work area does not
    // know the menu bar yet (it learns it at the frame's end), and a first position at its top would put
    // the inspector over the File, Edit and View menus for good (imgui.ini keeps it).
    const float menu_height = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x, viewport->Pos.y + menu_height), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(kInspectorWidth, viewport->Size.y - menu_height - kStatusHeight),
                             ImGuiCond_FirstUseEver);
  }
  ImGui::SetNextWindowSizeConstraints(ImVec2(260.0f, 120.0f), ImVec2(FLT_MAX, FLT_MAX));
  const bool inspector_open = ImGui::Begin("Inspector", nullptr, ImGuiWindowFlags_NoCollapse);
  const ImVec2 inspector_pos = ImGui::GetWindowPos();
  const ImVec2 inspector_size = ImGui::GetWindowSize();
  inspector_rect_ = {
      static_cast<int>(std::lround(inspector_pos.x)), static_cast<int>(std::lround(inspector_pos.y)),
      static_cast<int>(std::lround(inspector_size.x)), static_cast<int>(std::lround(inspector_size.y))};
  inspector_docked_ = inspector_pos.x <= viewport->WorkPos.x + 1.0f;
  if (inspector_open) {
    ImGui::PushItemWidth(-150.0f);
    // Name and description: validated and undone like a script's `set /name ...` (one step per field).
    const ui::PresetTextEdit text = ui::DrawPresetText(document_.name(), document_.description());
    if (text.name_changed)
      Set("/name", nlohmann::json(text.name).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
          "/name");
    if (text.description_changed)
      Set("/description",
          nlohmann::json(text.description).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
          "/description");
    if (text.finished) document_.EndEdit();
    core::Scene edited = document_.scene();
    const ui::InspectorResult result =
        ui::DrawInspector(edited, files_.opened_scene(), core::Scene{}, inspector_state_);
    ImGui::PopItemWidth();
    if (result.changed) Commit(edited, result.merge_key);
    if (result.edit_finished) document_.EndEdit();
    if (!result.messages.empty()) Status(result.messages.back());
    if (result.reset_camera) intents.push_back({ui::IntentType::kResetCamera, {}});
    if (!result.copy_section.empty()) CopySection(result.copy_section);
    if (!result.paste_section.empty()) PasteSection(result.paste_section);
    if (inspector_state_.sections_changed) {  // remembered across runs (best effort)
      inspector_state_.sections_changed = false;
      WriteOpenSections(sections_path_, inspector_state_.open_sections);
    }
  }
  ImGui::End();
}

// Where the scene shows this frame: the window less the menu bar, the docked inspector and the status line.
void Editor::LayOutViewport(int fb_width, int fb_height) {
  const ImGuiIO& io = ImGui::GetIO();
  const ImGuiViewport* main = ImGui::GetMainViewport();
  ui::ViewportLayout layout;
  layout.framebuffer_width = fb_width;
  layout.framebuffer_height = fb_height;
  layout.pixels_per_point = io.DisplayFramebufferScale.x;
  layout.top_points = main->WorkPos.y - main->Pos.y;
  layout.left_points = show_inspector_ && inspector_docked_ ? static_cast<float>(inspector_rect_[2]) : 0.0f;
  layout.bottom_points = kStatusHeight;
  viewport_rect_ = ui::VisibleViewport(layout);
}

// View > Exposure: the viewport's exposure and histogram.
void Editor::DrawExposureWindow() {
  if (!show_exposure_) return;
  ImGui::SetNextWindowSize(ImVec2(360.0f, 190.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Exposure", &show_exposure_)) {
    const render::ExposureInfo& exposure = viewport_->renderer().exposure();
    ui::ExposureView view;
    view.auto_exposure = exposure.mode == core::ExposureMode::kAuto;
    view.ev = exposure.ev;
    view.target_ev = exposure.target_ev;
    view.measured = exposure.measured;
    view.histogram = exposure.histogram;
    ui::DrawExposurePanel(view, &false_colour_);
  }
  ImGui::End();
}

// File > Render sequence's window: its settings, progress and Cancel.
void Editor::DrawSequenceWindow() {
  if (!show_sequence_) return;
  ImGui::SetNextWindowSize(ImVec2(460.0f, 300.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Render sequence", &show_sequence_)) {
    const ui::SequenceAction action = ui::DrawSequencePanel(sequence_state_, sequence_view_);
    if (action == ui::SequenceAction::kRender) {
      RenderSequence(ui::SweepText(sequence_state_), sequence_state_.pattern, sequence_state_.width,
                     sequence_state_.height);
    }
    if (action == ui::SequenceAction::kCancel && sequence_) {
      Status("sequence cancelled after " + std::to_string(sequence_->done()) + " frames");
      sequence_.reset();
      sequence_view_.running = false;
    }
  }
  ImGui::End();
}

// The file dialog (listed when it asks) and the overwrite question, their intents into `intents`; the
// unsaved-changes question's intents returned (they go last).
std::vector<ui::Intent> Editor::DrawFileDialogs(std::vector<ui::Intent>& intents) {
  files_.ListDialogDirectory();
  const std::vector<ui::Intent> dialog_intents = ui::DrawFileDialog(files_.dialog());
  intents.insert(intents.end(), dialog_intents.begin(), dialog_intents.end());
  // The question waits while its Save goes through Save As (the file dialog); Cancel there asks again.
  const bool ask = files_.guard().Waiting() && files_.dialog().mode == ui::FileDialogMode::kClosed;
  const std::vector<ui::Intent> unsaved_intents = ui::DrawUnsavedDialog(ask, document_.name());
  const std::vector<ui::Intent> overwrite_intents = ui::DrawOverwriteDialog(files_.overwrite_path());
  intents.insert(intents.end(), overwrite_intents.begin(), overwrite_intents.end());
  return unsaved_intents;
}

// File > Preset browser's window: a click on a card opens it (OpenBrowserCard).
void Editor::DrawBrowserWindow() {
  if (!show_browser_) return;
  std::vector<ui::BrowserCard> cards;
  for (const BrowserEntry& entry : browser_) cards.push_back(entry.card);
  if (const std::optional<std::size_t> clicked = ui::DrawPresetBrowser(&show_browser_, cards)) {
    OpenBrowserCard(static_cast<int>(*clicked));
  }
}

// Edit > History's window: a click on a step is an intent.
void Editor::DrawHistoryWindow(std::vector<ui::Intent>& intents) {
  if (!show_history_) return;
  const std::vector<ui::Intent> history_intents =
      ui::DrawHistoryWindow(&show_history_, document_.History(), document_.HistoryIndex());
  intents.insert(intents.end(), history_intents.begin(), history_intents.end());
}

// The last preset that did not load: its diagnostics, until the window is closed.
void Editor::DrawLoadErrors() {
  if (files_.load_errors().empty()) return;
  bool open = true;
  ImGui::SetNextWindowSize(ImVec2(560.0f, 220.0f), ImGuiCond_Appearing);
  if (ImGui::Begin(("Not loaded: " + files_.load_errors_title() + "###load errors").c_str(), &open)) {
    ImGui::TextUnformatted("The preset has errors; the current scene is unchanged.");
    for (const std::string& line : files_.load_errors()) ImGui::BulletText("%s", line.c_str());
  }
  ImGui::End();
  if (!open) files_.ClearLoadErrors();
}

// The overlay (F1: GPU and CPU time, passes, size, method) and the status line.
void Editor::DrawOverlayAndStatus() {
  viewport_->frame_time().Poll();
  if (show_overlay_) {
    ui::OverlayInfo overlay;
    overlay.frame_ms = viewport_->frame_time().latest_ms();
    overlay.cpu_frame_ms = cpu_frame_ms_;
    overlay.presented_fps = presented_.PerSecond(Now());
    const render::SkyRenderer& renderer = viewport_->renderer();
    for (const auto& [pass, ms] : renderer.timer().LatestMsByPass()) overlay.passes.emplace_back(pass, ms);
    overlay.width = renderer.info().width;
    overlay.height = renderer.info().height;
    overlay.method = document_.scene().render.method;
    overlay.renderer = gl_renderer_;
    overlay.rendering_idle = viewport_->idle();
    ui::DrawOverlay(overlay);
  }
  ui::DrawStatusLine(status_, status_error_, kStatusHeight);
}

// The viewport under the UI, the window screenshot a script asked for, the swap; the frame's CPU time.
void Editor::Present(int fb_width, int fb_height, std::chrono::steady_clock::time_point frame_begin) {
  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb_width, fb_height);
  if (fb_width > 0 && fb_height > 0) {
    try {
      DrawViewport(fb_width, fb_height);
    } catch (const std::exception& error) {  // e.g. a GL error in the blit: report it, keep the document
      while (glGetError() != GL_NO_ERROR) {
      }
      gl::Framebuffer::BindDefault();
      Status(std::string("drawing the viewport failed: ") + error.what(), true);
    }
  }
  window_->DrawUi();
  if (!window_shot_.empty()) {
    WriteWindowShot(window_shot_, fb_width, fb_height);
    window_shot_.clear();
  }
  window_->Present();
  presented_.Presented(Now());
  cpu_frame_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_begin).count();
  window_->SaveLayoutIfAsked();
  ++frames_done_;
  viewport_->renderer().timer().Poll();
}

int Editor::Run() {
  // The preset and the script first: a bad one is reported without opening a window.
  if (!options_.script.empty()) {
    std::string error;
    script_ = LoadEditorScript(options_.script, &error);
    if (!script_) {
      context_.err << "skyeditor: " << error << "\n";
      return kExitFailure;
    }
  }
  const std::string preset =
      options_.preset.empty() ? std::string(presets::kBuiltinPrefix) + std::string(presets::kDefaultBuiltinPreset)
                              : options_.preset;
  if (const core::Result opened = files_.Open(preset); !opened) {
    context_.err << "skyeditor: " << opened.error() << "\n";
    return kExitFailure;
  }
  try {
    Start();
  } catch (const std::exception& error) {
    context_.err << "skyeditor: " << error.what() << "\n";
    return kExitFailure;
  }
  if (!options_.preset.empty() && !preset.starts_with(presets::kBuiltinPrefix)) files_.recent()->Add(preset);
  while (!quit_ && !files_.quit_requested()) {
    Frame();
    if (script_ && !window_shot_error_.empty()) {  // the window screenshot the last command asked for
      context_.err << "skyeditor: " << script_->Where() << ": " << window_shot_error_ << "\n";
      exit_code_ = kExitFailure;
      break;
    }
    if (script_ && pending_frames_ == 0 && !accuracy_.running() && !sequence_ && !browser_wait_) {
      if (script_->Done()) break;
      const std::string error = script_->Step(*this);
      if (!error.empty()) {
        context_.err << "skyeditor: " << error << "\n";
        exit_code_ = kExitFailure;
        break;
      }
    } else if (pending_frames_ > 0) {
      --pending_frames_;
    }
    if (options_.frames > 0 && frames_done_ >= options_.frames && (!script_ || script_->Done())) break;
  }
  if (exit_code_ == kExitOk && !options_.screenshot.empty()) {
    if (const core::Result shot = Screenshot(options_.screenshot); !shot) {
      context_.err << "skyeditor: screenshot: " << shot.error() << "\n";
      exit_code_ = kExitFailure;
    }
  }
  return exit_code_;
}

}  // namespace

int RunEditor(const EditorOptions& options, const CommandContext& context) {
  Editor editor(options, context);
  return editor.Run();
}

}  // namespace sky::app
