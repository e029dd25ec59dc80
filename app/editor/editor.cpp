// The editor's main loop and wiring (app/editor/editor.h): window, input, panels, document, captures.
#include "app/editor/editor.h"

#include <epoxy/gl.h>
// GLFW after epoxy, without its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/analysis/accuracy.h"
#include "app/editor/config_store.h"
#include "app/editor/editor_script.h"
#include "app/editor/pipeline_export.h"
#include "app/editor/section_clipboard.h"
#include "app/editor/thumbnail_cache.h"
#include "app/io/capture.h"
#include "app/io/image_io.h"
#include "app/io/sweep_render.h"
#include "presets/atomic_file.h"
#include "presets/builtin_presets.h"
#include "presets/file_reader.h"
#include "presets/overrides.h"
#include "presets/preset.h"
#include "renderer/core/scene_fields.h"
#include "renderer/core/sun_arc.h"
#include "renderer/gl/framebuffer.h"
#include "renderer/gl/query.h"
#include "renderer/gl/readback.h"
#include "renderer/gl/texture.h"
#include "renderer/render_size.h"
#include "renderer/sky_renderer.h"
#include "ui/accuracy_panel.h"
#include "ui/camera_control.h"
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
constexpr std::size_t kMaxLayoutBytes = 1u << 20;  // imgui.ini larger than this is ignored unread

// GPU time of each rendered scene frame from a GL_TIMESTAMP pair (the same bracket as `bench`, which
// also counts llvmpipe's deferred rasterization), read a few frames later without stalling.
class FrameTimestamps {
 public:
  void Begin() {
    Slot& slot = slots_[next_];
    if (slot.pending) Read(slot, true);
    if (!slot.begin) {
      slot.begin = gl::Query::Create("editor frame begin", GL_TIMESTAMP);
      slot.end = gl::Query::Create("editor frame end", GL_TIMESTAMP);
    }
    glQueryCounter(slot.begin.id(), GL_TIMESTAMP);
    glFlush();  // llvmpipe stamps it now, not when its threads reach the frame (docs/performance.md)
  }
  void End() {
    Slot& slot = slots_[next_];
    glQueryCounter(slot.end.id(), GL_TIMESTAMP);
    glFlush();
    slot.pending = true;
    next_ = (next_ + 1) % slots_.size();
  }
  void Poll() {
    for (Slot& slot : slots_) {
      if (slot.pending) Read(slot, false);
    }
  }
  double latest_ms() const { return latest_ms_; }

 private:
  struct Slot {
    gl::Query begin;
    gl::Query end;
    bool pending = false;
  };
  void Read(Slot& slot, bool wait) {
    if (!wait && !slot.end.ResultAvailable()) return;
    const std::uint64_t begin = slot.begin.Result();
    const std::uint64_t end = slot.end.Result();
    latest_ms_ = end > begin ? static_cast<double>(end - begin) * 1e-6 : 0.0;
    slot.pending = false;
  }
  std::array<Slot, 4> slots_;
  std::size_t next_ = 0;
  double latest_ms_ = 0.0;
};

std::string Timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &local);
  return text;
}

std::string JoinDiagnostics(const std::vector<presets::Diagnostic>& diagnostics, presets::Severity severity) {
  std::string text;
  for (const presets::Diagnostic& diagnostic : diagnostics) {
    if (diagnostic.severity != severity) continue;
    if (!text.empty()) text += "; ";
    text += diagnostic.ToString();
  }
  return text;
}

class Editor final : public EditorActions {
 public:
  Editor(const EditorOptions& options, const CommandContext& context) : options_(options), context_(context) {}
  ~Editor() override { Shutdown(); }
  Editor(const Editor&) = delete;
  Editor& operator=(const Editor&) = delete;

  int Run();

  // EditorActions: what the menu, the shortcuts and scripts do.
  std::string Open(const std::string& preset) override;
  std::string Save(const std::string& path) override;
  std::string Set(const std::string& pointer, const std::string& value, const std::string& merge_key) override;
  void EndEdit() override { document_.EndEdit(); }
  void Undo() override;
  void Redo() override;
  void New() override;
  std::string Screenshot(const std::string& path) override;
  std::string ExportEnvironment(const std::string& path, int width, int height) override;
  std::string ExportPipeline(const std::string& kind, const std::string& path, int size) override;
  const ui::Document& document() const override { return document_; }
  void RenderFrames(int count) override { pending_frames_ += std::max(count, 0); }
  std::string WindowScreenshot(const std::string& path) override;
  std::string MeasureAccuracy() override;
  bool MeasuringAccuracy() const override { return accuracy_ != nullptr; }
  std::string ApplyCheapest(double budget) override;
  std::string SetTimeOfDay(double hours) override;
  void PlayTimeOfDay(double hours_per_second) override;
  void PauseTimeOfDay() override;
  std::string RenderSequence(const std::string& sweep, const std::string& pattern, int width,
                             int height) override;
  bool RenderingSequence() const override { return sequence_ != nullptr; }
  std::string SaveAs(const std::string& path) override;
  std::string AnswerOverwrite(bool replace) override;
  std::string ResetField(const std::string& pointer, bool to_default) override;
  std::string OpenDialog(const std::string& kind) override;
  const ui::FileDialogState& dialog() const override { return dialog_; }
  void ShowHelp(bool show) override { show_help_ = show; }
  void SetFalseColour(bool on) override { false_colour_ = on; }
  void ShowOverlay(bool show) override { show_overlay_ = show; }
  void ShowExposure(bool show) override { show_exposure_ = show; }
  std::optional<double> ViewportExposureEv() const override;
  bool HintShown() const override { return show_hint_; }
  std::string GoToHistory(int step) override;
  void ShowHistory(bool show) override { show_history_ = show; }
  std::string CopySection(const std::string& section) override;
  std::string PasteSection(const std::string& section) override;
  std::string TakeSnapshot(const std::string& name) override;
  std::string RemoveSnapshot(const std::string& name) override;
  std::string RestoreSnapshot(const std::string& name) override;
  std::string Compare(const std::string& mode, const std::string& name) override;
  void ShowSnapshots(bool show) override { show_snapshots_ = show; }
  void ShowBrowser(bool show) override;
  void WaitForBrowser() override { browser_wait_ = show_browser_; }
  std::string OpenBrowserCard(int index) override;
  std::size_t BrowserCardCount() const override { return browser_.size(); }
  std::string AnswerUnsaved(const std::string& answer) override;
  std::string SetSectionOpen(const std::string& section, bool open) override;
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
    const char* text = imgui_ready_ ? ImGui::GetClipboardText() : nullptr;
    return text != nullptr ? text : "";
  }

 private:
  std::string SaveAndContinue(const std::string& path);
  void PlayFrame();
  void SequenceFrame();
  void Start();
  void Shutdown();
  void SaveLayout();  // ImGui's window layout to imgui.ini in the settings folder
  void Frame();
  void HandleViewportInput();
  void HandleShortcuts();
  void Handle(const std::vector<ui::Intent>& intents);
  void HandleOne(const ui::Intent& intent);
  void RunGuarded(ui::GuardedAction action, const std::string& argument);
  void Status(const std::string& message, bool error = false);
  void RenderScene(int fb_width, int fb_height);
  void BlitViewport(const ui::PixelRect& rect, int fb_height, bool split) const;
  void DrawCompareLabels() const;
  void HandleSnapshotAction(const ui::SnapshotAction& action);
  void BrowserFrame();
  render::DisplayOptions ViewportDisplay() const;
  void WriteWindowShot(const std::string& path, int width, int height);
  render::SkyRenderer& CaptureRenderer();
  void AccuracyFrame();
  void FinishAccuracy();
  void Commit(const core::Scene& scene, const std::string& merge_key, const std::string& label = {});
  presets::Preset CurrentPreset() const;
  std::string DefaultSaveDirectory() const;

  EditorOptions options_;
  const CommandContext& context_;
  GLFWwindow* window_ = nullptr;
  bool imgui_ready_ = false;
  std::string ini_path_;
  std::unique_ptr<RecentFiles> recent_;
  std::unique_ptr<render::SkyRenderer> renderer_;
  std::unique_ptr<render::SkyRenderer> capture_renderer_;  // screenshots and exports: CaptureRenderer()
  std::string gl_renderer_;                 // GL_RENDERER, read once
  std::vector<std::string> builtin_names_;  // the menu's built-in presets, listed once (each is parsed)
  FrameTimestamps frame_time_;

  ui::Document document_;
  presets::Preset meta_;  // name, description and unknown keys of the open preset; its scene is unused
  core::Camera preset_camera_;
  core::Scene opened_scene_;    // the document as opened: the inspector's R goes back to it
  std::string overwrite_path_;  // Save As to an existing file waits for "Replace?" (DrawOverwriteDialog)
  bool show_help_ = false;      // Help > Controls and shortcuts
  bool show_history_ = false;   // Edit > History
  // View > Snapshots: A/B comparison; B renders on its own renderer (its LUTs and exposure its own).
  ui::Snapshots snapshots_;
  ui::SnapshotPanelState snapshot_panel_;
  bool show_snapshots_ = false;
  std::unique_ptr<render::SkyRenderer> renderer_b_;
  std::optional<core::Scene> rendered_b_scene_;  // B as last rendered in the split view, none otherwise
  bool rendered_b_full_size_ = false;            // ... and not as a preview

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
  ui::FileDialogState dialog_;
  ui::UnsavedChangesGuard guard_;
  std::string status_ = "ready";
  bool status_error_ = false;
  std::vector<std::string> load_errors_;
  std::string load_errors_title_;
  bool quit_ = false;
  bool save_then_continue_ = false;

  bool show_overlay_ = true;
  bool show_exposure_ = false;  // View > Exposure: the histogram (the viewport runs the exposure pass)
  bool false_colour_ = false;   // View > False colour: the clipping view, in the viewport and screenshots
  ui::PixelRect viewport_;      // where the scene shows (ui/viewport_layout.h), from the last frame's layout
  std::optional<double> last_render_s_;  // Now() of the last scene render (auto exposure's adaptation step)
  bool show_inspector_ = true;
  float render_scale_ = 0.5f;
  double fly_speed_scale_ = 1.0;
  bool looking_ = false;
  bool dragging_sun_ = false;
  bool flying_ = false;
  bool was_playing_ = false;
  double frame_dt_s_ = 0.0;  // the last frame's duration (at most 0.1 s): flying and playing

  std::optional<core::Scene> rendered_scene_;
  std::optional<render::DisplayOptions> rendered_display_;
  ui::PixelRect rendered_viewport_;
  int rendered_width_ = 0;
  int rendered_height_ = 0;
  ui::ProgressiveRender pacing_;  // preview while changing, full size once still for 0.2 s
  ui::PresentedRate presented_;   // frames per second on screen, from the wall clock
  bool idle_ = false;
  int settle_frames_ = 0;  // frames to run without waiting after a wait (ImGui settles hover and popups)
  std::chrono::steady_clock::time_point start_time_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_frame_ = std::chrono::steady_clock::now();
  double cpu_frame_ms_ = 0.0;
  // Seconds since the editor started (steady clock).
  double Now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
  }
  std::string title_;

  // The Accuracy panel: a measurement in progress (one slice per frame) on its own renderer, its plot.
  std::unique_ptr<AccuracyMeasurement> accuracy_;
  std::unique_ptr<render::SkyRenderer> accuracy_renderer_;
  core::Scene accuracy_scene_;
  gl::Texture accuracy_plot_;
  ui::AccuracyView accuracy_view_;
  ui::AccuracyPanelState accuracy_state_;
  bool show_accuracy_ = false;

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

void Editor::Start() {
  glfwSetErrorCallback(nullptr);
  if (glfwInit() != GLFW_TRUE) {
    const char* description = nullptr;
    glfwGetError(&description);
    throw std::runtime_error(std::string("cannot open a window: ") + (description ? description : "glfwInit failed") +
                             " (no display? run under xvfb-run, or use the headless commands: skyeditor --help)");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(options_.width, options_.height, "skyeditor", nullptr, nullptr);
  if (window_ == nullptr) {
    const char* description = nullptr;
    glfwGetError(&description);
    throw std::runtime_error(std::string("cannot create an OpenGL 3.3 core window: ") +
                             (description ? description : "unknown GLFW error"));
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  const std::filesystem::path config = ConfigDirectory();
  if (!config.empty()) {
    std::error_code error;
    std::filesystem::create_directories(config, error);
    ini_path_ = (config / "imgui.ini").string();
  }
  // ImGui's own ini reader would fopen a FIFO and block: the layout goes through the guarded reader
  // and the atomic writer instead (SaveLayout), and ImGui never touches the file itself.
  ImGui::GetIO().IniFilename = nullptr;
  if (!ini_path_.empty()) {
    const presets::ReadResult layout = presets::ReadRegularFile(ini_path_, kMaxLayoutBytes, "an ImGui layout file");
    if (layout.Ok()) ImGui::LoadIniSettingsFromMemory(layout.text.data(), layout.text.size());
    std::error_code error;
    show_hint_ = !std::filesystem::exists(ini_path_, error);  // the first start with this settings folder
  }
  recent_ = std::make_unique<RecentFiles>(config.empty() ? std::filesystem::path() : config / "recent.json");
  sections_path_ = config.empty() ? std::filesystem::path() : config / "inspector.json";
  if (const std::optional<std::set<std::string>> open = ReadOpenSections(sections_path_)) {
    inspector_state_.open_sections = *open;
    inspector_state_.apply_sections = true;
  }
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ready_ = true;
  renderer_ = std::make_unique<render::SkyRenderer>();
  gl_renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  for (const presets::BuiltinPresetInfo& info : presets::ListBuiltinPresets()) builtin_names_.push_back(info.name);
}

void Editor::SaveLayout() {
  ImGuiIO& io = ImGui::GetIO();
  io.WantSaveIniSettings = false;
  if (ini_path_.empty()) return;
  std::size_t size = 0;
  const char* text = ImGui::SaveIniSettingsToMemory(&size);
  presets::WriteFileAtomically(ini_path_, std::string_view(text, size));  // best effort, as ImGui's own
}

void Editor::Shutdown() {
  if (imgui_ready_) {
    SaveLayout();
    renderer_.reset();
    renderer_b_.reset();
    browser_.clear();
    capture_renderer_.reset();
    accuracy_renderer_.reset();
    accuracy_plot_ = gl::Texture();
    frame_time_ = FrameTimestamps();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    imgui_ready_ = false;
  }
  if (window_ != nullptr) {
    glfwDestroyWindow(window_);
    window_ = nullptr;
    glfwTerminate();
  }
}

void Editor::Status(const std::string& message, bool error) {
  status_ = message;
  status_error_ = error;
  if (window_ != nullptr && (options_.frames > 0 || script_)) (error ? context_.err : context_.out) << message << "\n";
}

presets::Preset Editor::CurrentPreset() const {
  presets::Preset preset = meta_;
  preset.scene = document_.scene();
  preset.name = document_.name();
  preset.description = document_.description();
  return preset;
}

std::string Editor::DefaultSaveDirectory() const {
  std::error_code error;
  if (!document_.path().empty()) {
    return std::filesystem::absolute(document_.path(), error).parent_path().string();
  }
  return std::filesystem::current_path(error).string();
}

// Every edit keeps the sun on its time-of-day arc (renderer/core/sun_arc.h): a moved sun turns the
// arc, a changed arc moves the sun to the same time on it.
// The step is labelled `label`, or by what changed (ui/undo_label.h).
void Editor::Commit(const core::Scene& scene, const std::string& merge_key, const std::string& label) {
  core::Scene kept = scene;
  core::KeepSunOnArc(document_.scene().sun, kept.sun);
  document_.Edit(kept, merge_key, label);
}

std::string Editor::SetTimeOfDay(double hours) {
  if (!(hours >= 0.0 && hours <= 24.0)) return "time of day: expected hours in [0, 24]";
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

std::string Editor::RenderSequence(const std::string& sweep_text, const std::string& pattern, int width,
                                   int height) {
  const auto fail = [this](const std::string& message) {
    Status("sequence not started: " + message, true);
    return message;
  };
  const SweepParse sweep = ParseSweep(sweep_text);
  if (!sweep.sweep) return fail(sweep.error);
  if (std::string error = CheckFramePattern(pattern); !error.empty()) return fail(error);
  if (!ImageFormatFromPath(pattern))
    return fail("\"" + pattern + "\": unknown image extension (use .png, .hdr or .exr)");
  if (std::string error = render::CheckRenderSize(width, height); !error.empty()) return fail(error);
  presets::Preset preset = CurrentPreset();
  sequence_ = std::make_unique<SweepRender>(preset, *sweep.sweep, pattern, width, height,
                                            render::Projection::kPerspective);
  sequence_view_ = {true, 0, sequence_->count(), {}};
  show_sequence_ = true;  // its window shows the progress and Cancel, and what is rendered
  sequence_state_ = {
      sweep.sweep->pointer, sweep.sweep->from, sweep.sweep->to, sweep.sweep->count, pattern, width, height};
  Status("rendering a sequence: " + std::to_string(sequence_->count()) + " frames " + pattern);
  return {};
}

// Save As: a file that exists is replaced only after "Replace?" (AnswerOverwrite), the menu's and a
// script's alike.
std::string Editor::SaveAs(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error)) {
    overwrite_path_ = path;
    Status(path + " exists: replace it?");
    return {};
  }
  return SaveAndContinue(path);
}

// Saves to `path`, then runs the action an unsaved-changes question was holding, if it was waiting on
// this save.
std::string Editor::SaveAndContinue(const std::string& path) {
  if (const std::string failed = Save(path); !failed.empty()) return failed;
  if (save_then_continue_) {
    save_then_continue_ = false;
    RunGuarded(guard_.Discard(), guard_.argument());
  }
  return {};
}

std::string Editor::AnswerOverwrite(bool replace) {
  if (overwrite_path_.empty()) return "no file is waiting to be replaced";
  const std::string path = std::exchange(overwrite_path_, std::string());
  if (!replace) {
    save_then_continue_ = false;  // an unsaved-changes question asks again
    Status("not saved: " + path + " kept");
    return {};
  }
  return SaveAndContinue(path);
}

std::string Editor::ResetField(const std::string& pointer, bool to_default) {
  const core::FieldDescriptor* field = core::FindField(pointer);
  if (field == nullptr) return pointer + ": no such preset field";
  core::Scene scene = document_.scene();
  ui::ResetField(*field, scene, to_default ? core::Scene{} : opened_scene_);
  const std::string change = ui::DescribeSceneEdit(document_.scene(), scene);
  if (!change.empty()) Commit(scene, {}, (to_default ? "Reset to the default: " : "Reset: ") + change);
  Status(pointer + " = " + core::FormatValue(*field, document_.scene()) +
         (to_default ? " (the default)" : " (as opened)"));
  return {};
}

// The file dialogs start in the preset's folder with a file named after the preset (ui/file_names.h).
std::string Editor::OpenDialog(const std::string& kind) {
  const std::map<std::string, ui::FileDialogMode> kinds = {
      {"open", ui::FileDialogMode::kOpen},
      {"save-as", ui::FileDialogMode::kSaveAs},
      {"export-environment", ui::FileDialogMode::kExportEnvironment},
      {"export-cube", ui::FileDialogMode::kExportCubeMap},
      {"export-sh", ui::FileDialogMode::kExportSh},
      {"export-unreal", ui::FileDialogMode::kExportUnreal}};
  const auto found = kinds.find(kind);
  if (found == kinds.end()) return "unknown dialog " + kind;
  const std::string directory = DefaultSaveDirectory();
  std::string path = ui::SuggestedPath(found->second, directory, document_.name());
  if (found->second == ui::FileDialogMode::kSaveAs && !document_.path().empty()) path = document_.path();
  dialog_.Open(found->second, directory, path);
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
    frame.error = error.what();
  }
  sequence_view_.done = sequence_->done();
  sequence_view_.last = sequence_->Progress(frame);
  if (!frame.error.empty()) {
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

std::string Editor::Open(const std::string& preset) {
  const presets::LoadResult loaded = presets::LoadPreset(preset);
  if (!loaded.Ok()) {
    load_errors_.clear();
    for (const presets::Diagnostic& diagnostic : loaded.diagnostics) {
      load_errors_.push_back(std::string(presets::SeverityName(diagnostic.severity)) + ": " + diagnostic.ToString());
    }
    load_errors_title_ = preset;
    const std::string message =
        preset + ": not loaded, the current scene is kept: " + JoinDiagnostics(loaded.diagnostics, presets::Severity::kError);
    Status(message, true);
    return message;
  }
  const bool builtin = preset.starts_with(presets::kBuiltinPrefix);
  meta_ = *loaded.preset;
  document_.Opened(meta_.scene, meta_.name, builtin ? std::string() : preset, meta_.description);
  preset_camera_ = meta_.scene.camera;
  opened_scene_ = meta_.scene;
  std::string message = "opened " + preset;
  const std::string warnings = JoinDiagnostics(loaded.diagnostics, presets::Severity::kWarning);
  if (!warnings.empty()) message += " (warnings: " + warnings + ")";
  if (!builtin && recent_) {
    const std::string error = recent_->Add(preset);
    if (!error.empty()) message += " (recent files not saved: " + error + ")";
  }
  Status(message);
  return {};
}

std::string Editor::Save(const std::string& path) {
  const std::string target = path.empty() ? document_.path() : path;
  if (target.empty()) {
    OpenDialog("save-as");
    return "no file to save to yet";
  }
  const presets::WriteResult written = presets::SavePresetFile(target, CurrentPreset());
  if (!written.Ok()) {
    const std::string message = "not saved, the changes are kept: " + written.error;
    Status(message, true);
    return message;
  }
  document_.Saved(target);
  if (recent_) recent_->Add(target);
  Status("saved " + target);
  return {};
}

std::string Editor::Set(const std::string& pointer, const std::string& value, const std::string& merge_key) {
  const presets::Override override_value{pointer, value};
  const presets::LoadResult result = presets::ApplyOverrides(CurrentPreset(), std::span(&override_value, 1));
  if (!result.Ok()) {
    const std::string message = "not set: " + JoinDiagnostics(result.diagnostics, presets::Severity::kError);
    Status(message, true);
    return message;
  }
  // One override changes one of them; each is an undo step that makes the document dirty.
  if (result.preset->name != document_.name()) document_.Rename(result.preset->name, merge_key);
  if (result.preset->description != document_.description()) document_.Describe(result.preset->description, merge_key);
  Commit(result.preset->scene, merge_key);
  return {};
}

void Editor::Undo() {
  if (!document_.CanUndo()) return Status("nothing to undo");
  const std::string label = document_.UndoLabel();
  document_.Undo();
  Status("undone: " + label);
}

void Editor::Redo() {
  if (!document_.CanRedo()) return Status("nothing to redo");
  document_.Redo();
  Status("redone: " + document_.UndoLabel());
}

// A section's Copy: its fields as preset JSON on the clipboard (app/editor/section_clipboard.h).
std::string Editor::CopySection(const std::string& section) {
  const std::string text = SectionJson(CurrentPreset(), section);
  if (text.empty()) return section + ": not a preset section";
  SetClipboard(text);
  Status("copied the " + ui::SectionTitle(section) + " section as JSON (" + std::to_string(text.size()) +
         " bytes)");
  return {};
}

// A section's Paste: validated as a preset file is; one undo step, or an error and no change.
std::string Editor::PasteSection(const std::string& section) {
  const SectionPaste paste = app::PasteSection(CurrentPreset(), section, Clipboard());
  if (!paste.scene) {
    const std::string message = "not pasted into " + section + ": " + paste.error;
    Status(message, true);
    return message;
  }
  if (*paste.scene == document_.scene()) {
    Status("pasted into " + ui::SectionTitle(section) + ": nothing changed");
    return {};
  }
  const std::string change = ui::DescribeSceneEdit(document_.scene(), *paste.scene);
  Commit(*paste.scene, {}, "Paste " + ui::SectionTitle(section) + ": " + change);
  Status("pasted into " + ui::SectionTitle(section) + ": " + change);
  return {};
}

// Edit > History: a click on a step goes there; the steps after it stay for redo until the next edit.
std::string Editor::GoToHistory(int step) {
  const std::vector<std::string> history = document_.History();
  if (step < 0 || static_cast<std::size_t>(step) >= history.size()) {
    return "history: no step " + std::to_string(step) + " (the history has steps 0 to " +
           std::to_string(history.size() - 1) + ")";
  }
  document_.GoTo(static_cast<std::size_t>(step));
  Status("history: step " + std::to_string(step) + ", " + history[static_cast<std::size_t>(step)]);
  return {};
}

void Editor::New() {
  meta_ = presets::Preset{};
  meta_.name = "Untitled";
  document_.Opened(core::Scene{}, "Untitled", {});
  preset_camera_ = core::Scene{}.camera;
  opened_scene_ = core::Scene{};
  Status("new preset (the defaults: Earth, clear sky)");
}

std::optional<double> Editor::ViewportExposureEv() const {
  if (!renderer_ || !rendered_scene_) return std::nullopt;
  return renderer_->exposure().ev;
}

// The viewport as framed on screen: its rectangle's size, the viewport's exposure (auto exposure as
// adapted there, fixed for the capture) and view mode; a named capture's sidecar states the EV used.
std::string Editor::Screenshot(const std::string& path) {
  const int width = viewport_.width;
  const int height = viewport_.height;
  if (width <= 0 || height <= 0) return "the window has no size";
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
    const std::string stem = DefaultSaveDirectory() + "/skyeditor-" + Timestamp();
    target = stem + ".png";
    preset_copy = stem + std::string(ui::kScreenshotSidecarSuffix);  // not offered by Open (ui/file_names.h)
  }
  render::SkyRenderer& capture = CaptureRenderer();
  render::DisplayOptions display;
  display.view = false_colour_ ? render::ViewMode::kFalseColour : render::ViewMode::kImage;
  capture.set_display(display);
  const std::string error =
      RenderImageFile(capture, scene, width, height, render::Projection::kPerspective, target);
  if (!error.empty()) {
    Status("screenshot failed: " + error, true);
    return error;
  }
  const double used_ev = capture.exposure().ev;
  std::string message = "screenshot " + target + " (" + std::to_string(width) + "x" + std::to_string(height) +
                        " at " + std::to_string(viewport_.x) + "," + std::to_string(viewport_.y) + ", " +
                        core::FormatNumber(std::round(used_ev * 100.0) / 100.0) + " EV" +
                        (auto_exposure ? " auto" : "") + (false_colour_ ? ", false colour" : "") + ")";
  if (!preset_copy.empty()) {
    // The document as it is, and under "capture" what this image used (an unknown key to the preset
    // format, kept by load and save).
    presets::Preset sidecar = CurrentPreset();
    nlohmann::json extra = sidecar.unknown_json.empty()
                               ? nlohmann::json::object()
                               : nlohmann::json::parse(sidecar.unknown_json, nullptr, false);
    if (!extra.is_object()) extra = nlohmann::json::object();
    extra["capture"] = {{"exposure_ev", used_ev},
                        {"exposure_mode", auto_exposure ? "auto" : "manual"},
                        {"view", false_colour_ ? "false-colour" : "image"},
                        {"width", width},
                        {"height", height}};
    sidecar.unknown_json = extra.dump();
    const presets::WriteResult written = presets::SavePresetFile(preset_copy, sidecar);
    message += written.Ok() ? ", preset " + preset_copy : ", preset copy failed: " + written.error;
  }
  Status(message);
  return {};
}

// Captures render on their own renderer, so the viewport's targets and LUTs stay as they are; each use
// starts from the headless display options (a false-colour screenshot must not leave an export after it in
// false colour), and sets its own.
render::SkyRenderer& Editor::CaptureRenderer() {
  if (!capture_renderer_) capture_renderer_ = std::make_unique<render::SkyRenderer>();
  capture_renderer_->set_display(render::DisplayOptions{});
  return *capture_renderer_;
}

std::string Editor::ExportEnvironment(const std::string& path, int width, int height) {
  const std::string error =
      RenderImageFile(CaptureRenderer(), document_.scene(), width, height, render::Projection::kEquirect, path);
  if (!error.empty()) {
    Status("export failed: " + error, true);
    return error;
  }
  Status("environment map " + path + " (" + std::to_string(width) + "x" + std::to_string(height) +
         " equirect, sky and planet ground, no terrain)");
  return {};
}

std::string Editor::ExportPipeline(const std::string& kind, const std::string& path, int size) {
  const std::map<std::string, PipelineExport> kinds = {
      {"cube", PipelineExport::kCubeMap}, {"sh", PipelineExport::kSh}, {"unreal", PipelineExport::kUnreal}};
  const auto found = kinds.find(kind);
  if (found == kinds.end()) return "export-pipeline: unknown kind " + kind + " (cube, sh, unreal)";
  if (size < 1 || size > 8192) return "export-pipeline: the face size must be 1 to 8192";
  const PipelineExportResult result =
      ExportForPipeline(CaptureRenderer(), document_.scene(), document_.name(), found->second, path, size);
  Status(result.error.empty() ? result.status : "export failed: " + result.error, !result.error.empty());
  return result.error;
}

void Editor::RunGuarded(ui::GuardedAction action, const std::string& argument) {
  switch (action) {
    case ui::GuardedAction::kNew:
      New();
      break;
    case ui::GuardedAction::kOpen:
    case ui::GuardedAction::kOpenBuiltin:
      Open(argument);
      break;
    case ui::GuardedAction::kQuit:
      quit_ = true;
      break;
    case ui::GuardedAction::kNone:
      break;
  }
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

void Editor::HandleOne(const ui::Intent& intent) {
  switch (intent.type) {
    case ui::IntentType::kNew:
      RunGuarded(guard_.Request(ui::GuardedAction::kNew, {}, document_.Dirty()), guard_.argument());
      break;
    case ui::IntentType::kOpen:
      if (intent.path.empty()) {
        dialog_.Open(ui::FileDialogMode::kOpen, DefaultSaveDirectory(), {});
      } else {
        RunGuarded(guard_.Request(ui::GuardedAction::kOpen, intent.path, document_.Dirty()), guard_.argument());
      }
      break;
    case ui::IntentType::kOpenBuiltin:
      RunGuarded(guard_.Request(ui::GuardedAction::kOpenBuiltin, std::string(presets::kBuiltinPrefix) + intent.path,
                                document_.Dirty()),
                 guard_.argument());
      break;
    case ui::IntentType::kSave:
      Save({});
      break;
    case ui::IntentType::kSaveAs:
      if (intent.path.empty()) {
        OpenDialog("save-as");
      } else {
        SaveAs(intent.path);
      }
      break;
    case ui::IntentType::kOverwriteReplace:
      AnswerOverwrite(true);
      break;
    case ui::IntentType::kOverwriteCancel:
      AnswerOverwrite(false);
      break;
    case ui::IntentType::kUndo:
      Undo();
      break;
    case ui::IntentType::kRedo:
      Redo();
      break;
    case ui::IntentType::kScreenshot:
      Screenshot({});
      break;
    case ui::IntentType::kExportEnvironment:
      ExportEnvironment(intent.path, intent.width, intent.height);
      break;
    case ui::IntentType::kExportCubeMap:
      ExportPipeline("cube", intent.path, intent.width);
      break;
    case ui::IntentType::kExportSh:
      ExportPipeline("sh", intent.path, 1);
      break;
    case ui::IntentType::kExportUnreal:
      ExportPipeline("unreal", intent.path, 1);
      break;
    case ui::IntentType::kResetCamera: {
      core::Scene scene = document_.scene();
      scene.camera = preset_camera_;
      Commit(scene, {}, "Preset camera");
      Status("camera of the preset restored");
      break;
    }
    case ui::IntentType::kShowBrowser:
      ShowBrowser(!show_browser_);
      break;
    case ui::IntentType::kGoToHistory:
      GoToHistory(intent.width);
      break;
    case ui::IntentType::kQuit:
      RunGuarded(guard_.Request(ui::GuardedAction::kQuit, {}, document_.Dirty()), guard_.argument());
      break;
    case ui::IntentType::kUnsavedSave:
      if (document_.path().empty()) {
        save_then_continue_ = true;  // Save As first; the pending action runs after it succeeds
        OpenDialog("save-as");
      } else if (Save({}).empty()) {
        RunGuarded(guard_.Discard(), guard_.argument());
      }
      break;
    case ui::IntentType::kUnsavedDiscard:
      RunGuarded(guard_.Discard(), guard_.argument());
      break;
    case ui::IntentType::kUnsavedCancel:
      guard_.Cancel();
      save_then_continue_ = false;
      Status("cancelled");
      break;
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

void Editor::HandleViewportInput() {
  const ImGuiIO& io = ImGui::GetIO();
  const auto now = std::chrono::steady_clock::now();
  // At most 0.1 s: the first frame after a wait for input does not fly the time it waited.
  const double dt = std::min(std::chrono::duration<double>(now - last_frame_).count(), 0.1);
  last_frame_ = now;
  frame_dt_s_ = dt;

  // Mouse: right-drag looks, Ctrl + left-drag moves the sun, the wheel scales the flying speed.
  const bool mouse_free = !io.WantCaptureMouse;
  if (mouse_free && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) looking_ = true;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Right)) looking_ = false;
  if (mouse_free && io.KeyCtrl && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) dragging_sun_ = true;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    if (dragging_sun_) document_.EndEdit();
    dragging_sun_ = false;
  }
  if (mouse_free && io.MouseWheel != 0.0f) {
    fly_speed_scale_ = std::clamp(fly_speed_scale_ * std::pow(1.25, io.MouseWheel), 1e-3, 1e3);
    Status("flying speed x" + std::to_string(fly_speed_scale_).substr(0, 6));
  }

  core::Scene scene = document_.scene();
  if (dragging_sun_) {
    // The viewport's rectangle in window coordinates (the mouse's).
    const float scale = io.DisplayFramebufferScale.x > 0.0f ? io.DisplayFramebufferScale.x : 1.0f;
    scene.sun = ui::SunThroughPixel(scene.sun, scene.camera, io.MousePos.x - viewport_.x / scale,
                                    io.MousePos.y - viewport_.y / scale,
                                    std::max(1, static_cast<int>(viewport_.width / scale)),
                                    std::max(1, static_cast<int>(viewport_.height / scale)));
    Commit(scene, "/sun/drag");
  }

  ui::FlyInput fly;
  if (!io.WantCaptureKeyboard && !io.KeyCtrl) {
    const auto down = [&](int key) { return glfwGetKey(window_, key) == GLFW_PRESS ? 1.0 : 0.0; };
    fly.forward = down(GLFW_KEY_W) - down(GLFW_KEY_S);
    fly.right = down(GLFW_KEY_D) - down(GLFW_KEY_A);
    fly.up = down(GLFW_KEY_E) - down(GLFW_KEY_Q);
  }
  if (looking_) {
    fly.look_dx_px = io.MouseDelta.x;
    fly.look_dy_px = io.MouseDelta.y;
  }
  fly.dt_s = dt;
  fly.speed_scale = fly_speed_scale_;
  const bool moving = fly.forward != 0.0 || fly.right != 0.0 || fly.up != 0.0 ||
                      (looking_ && (fly.look_dx_px != 0.0 || fly.look_dy_px != 0.0));
  if (moving) {
    scene.camera = ui::FlyCamera(scene.camera, fly, scene.atmosphere.planet.radius_km);
    Commit(scene, "/camera/fly", "Camera moved");
    flying_ = true;
  } else if (flying_ && !looking_) {
    document_.EndEdit();
    flying_ = false;
  }
}

// The viewport's view mode, histogram and, interactively, auto exposure's adaptation since the last
// render (scripts and --frames converge at once, as headless renders do).
render::DisplayOptions Editor::ViewportDisplay() const {
  render::DisplayOptions display;
  display.view = false_colour_ ? render::ViewMode::kFalseColour : render::ViewMode::kImage;
  display.measure = show_exposure_;
  const bool interactive = options_.frames == 0 && !script_;
  if (interactive) display.adapt_dt_s = last_render_s_ ? std::min(Now() - *last_render_s_, 0.25) : 0.0;
  return display;
}

// The scene into the visible viewport (viewport_, top-left origin), the rest of the window cleared. With
// View > Snapshots it is the snapshot instead (B), or both: A on the left half, B on the right, each
// rendered at the viewport's full size with the same camera (so the halves join) and each exposed on
// its own, as it would be alone.
void Editor::RenderScene(int fb_width, int fb_height) {
  const core::Scene scene = snapshots_.Viewed(document_.scene());
  const bool split = snapshots_.mode() == ui::CompareMode::kSplit;
  const core::Scene b = snapshots_.B(document_.scene());
  const core::Scene* scene_b = split ? &b : nullptr;
  if (split && !renderer_b_) renderer_b_ = std::make_unique<render::SkyRenderer>();
  render::DisplayOptions display = ViewportDisplay();
  const bool display_changed = !rendered_display_ || rendered_display_->view != display.view ||
                               rendered_display_->measure != display.measure;
  const bool b_changed =
      split ? !rendered_b_scene_ || *rendered_b_scene_ != *scene_b || !renderer_b_->exposure().Settled()
            : rendered_b_scene_.has_value();
  // Auto exposure still adapting draws again, as a change does.
  const bool changed = !rendered_scene_ || *rendered_scene_ != scene || fb_width != rendered_width_ ||
                       fb_height != rendered_height_ || viewport_ != rendered_viewport_ || display_changed ||
                       !renderer_->exposure().Settled() || b_changed;
  // B renders again only when it, its size or the display changed, or it was a preview: an edit of A
  // redraws A alone.
  const bool b_due =
      split && (b_changed || display_changed || fb_width != rendered_width_ ||
                fb_height != rendered_height_ || viewport_ != rendered_viewport_ || !rendered_b_full_size_);
  const bool interactive = options_.frames == 0 && !script_;
  const ui::PixelRect rect = viewport_;
  rendered_viewport_ = rect;
  if (rect.width != fb_width || rect.height != fb_height) {
    glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  const ui::ViewportAction action = pacing_.Next(changed, Now(), interactive && render_scale_ < 1.0f);
  if (action == ui::ViewportAction::kShowLast) {
    idle_ = true;
    BlitViewport(rect, fb_height, split);
    return;
  }
  idle_ = false;
  const float scale = action == ui::ViewportAction::kRenderPreview ? render_scale_ : 1.0f;
  int width = std::max(1, static_cast<int>(static_cast<float>(rect.width) * scale));
  int height = std::max(1, static_cast<int>(static_cast<float>(rect.height) * scale));
  // A framebuffer beyond the image limits (a huge or HiDPI window) renders smaller and is scaled up.
  while (!render::CheckRenderSize(width, height).empty() && (width > 1 || height > 1)) {
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
  }
  frame_time_.Begin();
  try {
    renderer_->set_display(display);
    last_render_s_ = Now();
    rendered_display_ = display;
    renderer_->Render(scene, width, height, render::Projection::kPerspective);
    if (b_due) {
      renderer_b_->set_display(display);
      renderer_b_->Render(*scene_b, width, height, render::Projection::kPerspective);
      rendered_b_full_size_ = scale == 1.0f;
    }
  } catch (const std::exception& error) {  // keep the editor and the document; say why nothing shows
    while (glGetError() != GL_NO_ERROR) {
    }
    gl::Framebuffer::BindDefault();
    frame_time_.End();
    rendered_scene_ = scene;
    rendered_b_scene_ = split ? std::optional<core::Scene>(*scene_b) : std::nullopt;
    rendered_width_ = fb_width;
    rendered_height_ = fb_height;
    Status(std::string("rendering failed: ") + error.what(), true);
    return;
  }
  frame_time_.End();
  rendered_scene_ = scene;
  rendered_b_scene_ = split ? std::optional<core::Scene>(*scene_b) : std::nullopt;
  rendered_width_ = fb_width;
  rendered_height_ = fb_height;
  BlitViewport(rect, fb_height, split);
}

// The viewport's image into `rect`; split: A's left half and B's right half (the blits scissored to
// each part, ui::SplitViewport) and the divider between them.
void Editor::BlitViewport(const ui::PixelRect& rect, int fb_height, bool split) const {
  const int y = rect.bottom_up_y(fb_height);
  if (!split || !renderer_b_) {
    renderer_->BlitDisplayToDefault(rect.x, y, rect.width, rect.height);
    return;
  }
  const ui::SplitRects parts = ui::SplitViewport(rect);
  const auto scissor = [fb_height](const ui::PixelRect& part) {
    glScissor(part.x, part.bottom_up_y(fb_height), part.width, part.height);
  };
  glEnable(GL_SCISSOR_TEST);
  scissor(parts.left);
  renderer_->BlitDisplayToDefault(rect.x, y, rect.width, rect.height);
  scissor(parts.right);
  renderer_b_->BlitDisplayToDefault(rect.x, y, rect.width, rect.height);
  scissor(parts.divider);
  glClearColor(0.9f, 0.9f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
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
    label(viewport_, b + " (the inspector edits A)");
  } else {
    const ui::SplitRects parts = ui::SplitViewport(viewport_);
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
  if (recent_) {
    for (const std::string& path : recent_->paths()) sources.emplace_back(path, false);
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
      entry.card.description = JoinDiagnostics(loaded.diagnostics, presets::Severity::kError);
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
std::string Editor::OpenBrowserCard(int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= browser_.size()) {
    return "the browser has no preset " + std::to_string(index) + " (" + std::to_string(browser_.size()) +
           " listed)";
  }
  const BrowserEntry& entry = browser_[static_cast<std::size_t>(index)];
  if (!entry.card.loadable) return entry.card.source + ": " + entry.card.description;
  const std::string source = entry.card.source;
  if (entry.card.builtin) {
    HandleOne({ui::IntentType::kOpenBuiltin, source.substr(presets::kBuiltinPrefix.size())});
  } else {
    HandleOne({ui::IntentType::kOpen, source});
  }
  if (guard_.Waiting()) Status(source + ": the document has unsaved changes: save, discard or cancel?");
  return {};
}

std::string Editor::AnswerUnsaved(const std::string& answer) {
  if (!guard_.Waiting()) return "no unsaved-changes question waits";
  if (answer == "save") {
    HandleOne({ui::IntentType::kUnsavedSave, {}});
  } else if (answer == "discard") {
    HandleOne({ui::IntentType::kUnsavedDiscard, {}});
  } else {
    HandleOne({ui::IntentType::kUnsavedCancel, {}});
  }
  return {};
}

std::string Editor::SetSectionOpen(const std::string& section, bool open) {
  const auto sections = core::SceneSections();
  if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
    return section + ": no such section (planet, rayleigh, mie, ozone, sun, camera, terrain, render)";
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

std::string Editor::TakeSnapshot(const std::string& name) {
  if (std::string error = snapshots_.Take(name, document_.scene()); !error.empty()) {
    Status("no snapshot: " + error, true);
    return error;
  }
  Status("snapshot " + name + " taken (" + std::to_string(snapshots_.all().size()) + " of " +
         std::to_string(ui::kMaxSnapshots) + ")");
  return {};
}

std::string Editor::RemoveSnapshot(const std::string& name) {
  if (!snapshots_.Remove(name)) return "no snapshot " + name;
  Status("snapshot " + name + " deleted");
  return {};
}

std::string Editor::RestoreSnapshot(const std::string& name) {
  const ui::Snapshot* snapshot = snapshots_.Find(name);
  if (snapshot == nullptr) return "no snapshot " + name;
  Commit(snapshot->scene, {}, "Restore snapshot " + name);
  Status("snapshot " + name + " restored (one undo step)");
  return {};
}

std::string Editor::Compare(const std::string& mode, const std::string& name) {
  if (!name.empty() && !snapshots_.Select(name)) return "no snapshot " + name;
  if (mode == "a") {
    snapshots_.set_mode(ui::CompareMode::kCurrent);
  } else if (mode == "b" || mode == "split") {
    if (snapshots_.selected() == nullptr) return "no snapshot to compare with: take one first";
    snapshots_.set_mode(mode == "b" ? ui::CompareMode::kSnapshot : ui::CompareMode::kSplit);
  } else {
    return "compare: expected a, b or split, got " + mode;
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

// The sweep the panel measures: the raymarch at counts whose frames stay short at the panel's size (a
// slice is one configuration), and the scene's own settings, so the plot can mark them.
std::vector<AccuracyConfiguration> PanelSweep(const core::Scene& scene) {
  std::vector<AccuracyConfiguration> sweep = RaymarchSweep({8, 16, 32, 64}, {0, 4, 8, 16});
  const std::vector<AccuracyConfiguration> lut = LutSweep({4, 8, 16, 32, 64}, {0.5, 2.0});
  sweep.insert(sweep.end(), lut.begin(), lut.end());
  const std::string method = scene.render.method == core::Method::kLut ? "lut" : "raymarch";
  const std::string label = method + " " + std::to_string(scene.render.view_samples) + "x" +
                            std::to_string(scene.render.light_samples) + " (current)";
  sweep.push_back({method, scene.render.view_samples, scene.render.light_samples, label,
                   scene.render.method == core::Method::kLut ? scene.render.lut_scale : 1.0});
  return sweep;
}

std::string Editor::MeasureAccuracy() {
  AccuracyOptions options;
  options.width = 160;
  options.height = 90;
  options.frames = 2;
  options.warmup = 1;
  options.probes_per_step = 6;
  accuracy_scene_ = document_.scene();
  accuracy_ = std::make_unique<AccuracyMeasurement>(accuracy_scene_, PanelSweep(accuracy_scene_), options);
  if (!accuracy_renderer_) accuracy_renderer_ = std::make_unique<render::SkyRenderer>();
  accuracy_view_.running = true;
  accuracy_view_.rows.clear();
  accuracy_view_.current_row = -1;
  show_accuracy_ = true;
  Status("measuring accuracy: " + std::to_string(accuracy_->configurations().size()) + " settings at 160x90");
  return {};
}

void Editor::AccuracyFrame() {
  if (!accuracy_) return;
  // Slices until ~30 ms have passed, at least one: a slice is a few reference probes or one setting.
  const auto start = std::chrono::steady_clock::now();
  try {
    do {
      if (accuracy_->Step(*accuracy_renderer_)) break;
    } while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(30));
  } catch (const std::exception& error) {
    accuracy_.reset();
    accuracy_view_.running = false;
    Status(std::string("accuracy measurement failed: ") + error.what(), true);
    return;
  }
  accuracy_view_.progress = accuracy_->Progress();
  accuracy_view_.stage = accuracy_->Stage();
  if (accuracy_->Done()) FinishAccuracy();
}

void Editor::FinishAccuracy() {
  const std::vector<ReportRow>& rows = accuracy_->rows();
  accuracy_view_.rows.clear();
  std::optional<std::pair<double, double>> current;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ReportRow& row = rows[i];
    accuracy_view_.rows.push_back({row.label, row.method, row.view_samples, row.light_samples, row.frame_ms,
                                   RankError(row), row.lut_scale});
    if (i + 1 == rows.size()) {  // PanelSweep puts the current settings last
      accuracy_view_.current_row = static_cast<int>(i);
      current = std::make_pair(row.frame_ms, RankError(row));
    }
  }
  const PlotImage plot = ErrorTimePlot(rows, document_.name() + ", 160x90", current, 720, 480);
  std::vector<float> texels(plot.rgba.size());
  // The image's top row first: texture coordinate v = 0, which ImGui::Image draws at the top.
  for (std::size_t i = 0; i < plot.rgba.size(); ++i) texels[i] = static_cast<float>(plot.rgba[i]) / 255.0f;
  accuracy_plot_ = gl::Texture::Create2D("accuracy plot", plot.width, plot.height, gl::TextureFormat::kRGBA8);
  accuracy_plot_.Upload(texels);
  accuracy_plot_.SetFilter(GL_LINEAR);
  accuracy_view_.plot_texture = accuracy_plot_.id();
  accuracy_view_.plot_width = plot.width;
  accuracy_view_.plot_height = plot.height;
  accuracy_view_.note = std::to_string(accuracy_->probe_count()) + " probes at 160x90; reference: " +
                        (accuracy_->options().multiple_scattering ? "path tracer" : "deterministic single scattering") +
                        "; timings on this machine (GL_TIMESTAMP)";
  accuracy_view_.running = false;
  Status("accuracy measured: " + std::to_string(rows.size()) + " settings");
  accuracy_.reset();
}

std::string Editor::ApplyCheapest(double budget) {
  const std::optional<int> best = ui::CheapestRowUnder(accuracy_view_.rows, budget);
  if (!best) return "no measured setting reaches " + std::to_string(100.0 * budget) + " %";
  const ui::AccuracyRow& row = accuracy_view_.rows[static_cast<std::size_t>(*best)];
  core::Scene scene = document_.scene();
  ui::ApplyRow(row, scene);
  Commit(scene, {}, "Accuracy: apply " + row.label);
  Status("applied " + row.label);
  return {};
}

std::string Editor::WindowScreenshot(const std::string& path) {
  const std::optional<ImageFormat> format = ImageFormatFromPath(path);
  if (format != ImageFormat::kPng) return path + ": a window screenshot is a PNG; use a .png path";
  window_shot_ = path;
  window_shot_error_.clear();
  return {};
}

void Editor::WriteWindowShot(const std::string& path, int width, int height) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  gl::FlipRows(pixels, static_cast<std::size_t>(width) * 4, height);
  for (std::size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 255;
  const EncodedImage image = EncodePng(pixels, width, height);
  const presets::WriteResult written =
      image.Ok() ? presets::WriteFileAtomically(path, image.bytes) : presets::WriteResult{path + ": " + image.error};
  if (written.Ok()) {
    Status("window screenshot " + path);
  } else {
    window_shot_error_ = "window screenshot failed: " + written.error;
    Status(window_shot_error_, true);
  }
}

void Editor::Frame() {
  // An idle editor sleeps until input arrives (or the full-size image is due), instead of spinning.
  const bool interactive = options_.frames == 0 && !script_;
  const bool held =
      ImGui::IsAnyMouseDown() || flying_ || looking_ || dragging_sun_ || inspector_state_.playing;
  const double wait_s = ui::WaitTimeoutS(
      {.busy = !interactive || !idle_ || held || accuracy_ || sequence_ || settle_frames_ > 0,
       .full_size_pending = pacing_.full_size_pending(),
       .seconds_until_full = pacing_.SecondsUntilFull(Now())});
  if (wait_s > 0.0) {
    glfwWaitEventsTimeout(wait_s);
    settle_frames_ = 2;
  } else {
    glfwPollEvents();
    if (settle_frames_ > 0) --settle_frames_;
  }
  const auto frame_begin = std::chrono::steady_clock::now();
  if (glfwWindowShouldClose(window_)) {
    glfwSetWindowShouldClose(window_, GLFW_FALSE);
    if (options_.frames > 0 || script_) {
      quit_ = true;
    } else {
      Handle({{ui::IntentType::kQuit, {}}});
    }
  }
  int fb_width = 0;
  int fb_height = 0;
  glfwGetFramebufferSize(window_, &fb_width, &fb_height);

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();

  HandleShortcuts();
  HandleViewportInput();
  PlayFrame();

  std::vector<ui::Intent> intents;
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
  if (recent_) menu.recent = recent_->paths();
  menu.show_overlay = &show_overlay_;
  menu.show_inspector = &show_inspector_;
  menu.render_scale = &render_scale_;
  menu.show_accuracy = &show_accuracy_;
  menu.show_sequence = &show_sequence_;
  menu.show_help = &show_help_;
  menu.show_exposure = &show_exposure_;
  menu.false_colour = &false_colour_;
  menu.directory = DefaultSaveDirectory();
  menu.name = document_.name();
  const std::vector<ui::Intent> menu_intents = ui::DrawMainMenu(menu, dialog_);
  intents.insert(intents.end(), menu_intents.begin(), menu_intents.end());
  if (show_inspector_) {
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
          ui::DrawInspector(edited, opened_scene_, core::Scene{}, inspector_state_);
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
  {
    const ImGuiIO& io = ImGui::GetIO();
    const ImGuiViewport* main = ImGui::GetMainViewport();
    ui::ViewportLayout layout;
    layout.framebuffer_width = fb_width;
    layout.framebuffer_height = fb_height;
    layout.pixels_per_point = io.DisplayFramebufferScale.x;
    layout.top_points = main->WorkPos.y - main->Pos.y;
    layout.left_points = show_inspector_ && inspector_docked_ ? static_cast<float>(inspector_rect_[2]) : 0.0f;
    layout.bottom_points = kStatusHeight;
    viewport_ = ui::VisibleViewport(layout);
  }

  if (show_exposure_) {
    ImGui::SetNextWindowSize(ImVec2(360.0f, 190.0f), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Exposure", &show_exposure_)) {
      const render::ExposureInfo& exposure = renderer_->exposure();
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

  AccuracyFrame();
  if (show_accuracy_) {
    ImGui::SetNextWindowSize(ImVec2(560.0f, 560.0f), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Accuracy", &show_accuracy_)) {
      const ui::AccuracyAction action = ui::DrawAccuracyPanel(accuracy_view_, accuracy_state_);
      if (action.type == ui::AccuracyActionType::kMeasure) MeasureAccuracy();
      if (action.type == ui::AccuracyActionType::kCancel) {
        accuracy_.reset();
        accuracy_view_.running = false;
        Status("accuracy measurement cancelled");
      }
      if (action.type == ui::AccuracyActionType::kApply) ApplyCheapest(accuracy_state_.budget_percent / 100.0);
    }
    ImGui::End();
  }

  SequenceFrame();
  if (show_sequence_) {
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

  if (dialog_.needs_listing) {
    dialog_.needs_listing = false;
    dialog_.entries.clear();
    dialog_.listing_error.clear();
    std::error_code error;
    for (std::filesystem::directory_iterator it(dialog_.directory, error), end; !error && it != end; it.increment(error)) {
      std::error_code type_error;
      dialog_.entries.push_back({it->path().filename().string(), it->is_directory(type_error)});
    }
    if (error) dialog_.listing_error = dialog_.directory + ": " + error.message();
    std::sort(dialog_.entries.begin(), dialog_.entries.end(), [](const auto& a, const auto& b) {
      return a.is_directory != b.is_directory ? a.is_directory : a.name < b.name;
    });
  }
  const std::vector<ui::Intent> dialog_intents = ui::DrawFileDialog(dialog_);
  intents.insert(intents.end(), dialog_intents.begin(), dialog_intents.end());
  // The question waits while its Save goes through Save As (the file dialog); Cancel there asks again.
  const bool ask = guard_.Waiting() && dialog_.mode == ui::FileDialogMode::kClosed;
  const std::vector<ui::Intent> unsaved_intents = ui::DrawUnsavedDialog(ask, document_.name());
  const std::vector<ui::Intent> overwrite_intents = ui::DrawOverwriteDialog(overwrite_path_);
  intents.insert(intents.end(), overwrite_intents.begin(), overwrite_intents.end());
  ui::DrawHelpWindow(&show_help_);
  HandleSnapshotAction(ui::DrawSnapshotPanel(&show_snapshots_, snapshots_, snapshot_panel_));
  BrowserFrame();
  if (show_browser_) {
    std::vector<ui::BrowserCard> cards;
    for (const BrowserEntry& entry : browser_) cards.push_back(entry.card);
    if (const std::optional<std::size_t> clicked = ui::DrawPresetBrowser(&show_browser_, cards)) {
      OpenBrowserCard(static_cast<int>(*clicked));
    }
  }
  DrawCompareLabels();
  if (show_history_) {
    const std::vector<ui::Intent> history_intents =
        ui::DrawHistoryWindow(&show_history_, document_.History(), document_.HistoryIndex());
    intents.insert(intents.end(), history_intents.begin(), history_intents.end());
  }
  if (show_hint_ && (ui::DrawFirstStartHint() || looking_ || flying_ || dragging_sun_)) show_hint_ = false;
  intents.insert(intents.end(), unsaved_intents.begin(), unsaved_intents.end());

  if (!load_errors_.empty()) {
    bool open = true;
    ImGui::SetNextWindowSize(ImVec2(560.0f, 220.0f), ImGuiCond_Appearing);
    if (ImGui::Begin(("Not loaded: " + load_errors_title_ + "###load errors").c_str(), &open)) {
      ImGui::TextUnformatted("The preset has errors; the current scene is unchanged.");
      for (const std::string& line : load_errors_) ImGui::BulletText("%s", line.c_str());
    }
    ImGui::End();
    if (!open) load_errors_.clear();
  }

  frame_time_.Poll();
  if (show_overlay_) {
    ui::OverlayInfo overlay;
    overlay.frame_ms = frame_time_.latest_ms();
    overlay.cpu_frame_ms = cpu_frame_ms_;
    overlay.presented_fps = presented_.PerSecond(Now());
    for (const auto& [pass, ms] : renderer_->timer().LatestMsByPass()) overlay.passes.emplace_back(pass, ms);
    overlay.width = renderer_->info().width;
    overlay.height = renderer_->info().height;
    overlay.method = document_.scene().render.method == core::Method::kLut ? "lut" : "raymarch";
    overlay.renderer = gl_renderer_;
    overlay.rendering_idle = idle_;
    ui::DrawOverlay(overlay);
  }
  ui::DrawStatusLine(status_, status_error_, kStatusHeight);

  Handle(intents);

  if (const std::string title = document_.Title(); title != title_) {
    title_ = title;
    glfwSetWindowTitle(window_, title_.c_str());
  }

  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb_width, fb_height);
  if (fb_width > 0 && fb_height > 0) {
    try {
      RenderScene(fb_width, fb_height);
    } catch (const std::exception& error) {  // e.g. a GL error in the blit: report it, keep the document
      while (glGetError() != GL_NO_ERROR) {
      }
      gl::Framebuffer::BindDefault();
      Status(std::string("drawing the viewport failed: ") + error.what(), true);
    }
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (!window_shot_.empty()) {
    WriteWindowShot(window_shot_, fb_width, fb_height);
    window_shot_.clear();
  }
  glfwSwapBuffers(window_);
  presented_.Presented(Now());
  cpu_frame_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_begin).count();
  if (ImGui::GetIO().WantSaveIniSettings) SaveLayout();
  ++frames_done_;
  renderer_->timer().Poll();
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
  if (const std::string error = Open(preset); !error.empty()) {
    context_.err << "skyeditor: " << error << "\n";
    return kExitFailure;
  }
  try {
    Start();
  } catch (const std::exception& error) {
    context_.err << "skyeditor: " << error.what() << "\n";
    return kExitFailure;
  }
  if (!options_.preset.empty() && !preset.starts_with(presets::kBuiltinPrefix)) recent_->Add(preset);
  while (!quit_) {
    Frame();
    if (script_ && !window_shot_error_.empty()) {  // the window screenshot the last command asked for
      context_.err << "skyeditor: " << script_->Where() << ": " << window_shot_error_ << "\n";
      exit_code_ = kExitFailure;
      break;
    }
    if (script_ && pending_frames_ == 0 && !accuracy_ && !sequence_ && !browser_wait_) {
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
    const std::string error = Screenshot(options_.screenshot);
    if (!error.empty()) {
      context_.err << "skyeditor: screenshot: " << error << "\n";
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
