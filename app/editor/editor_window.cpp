// The editor's window and ImGui's lifetime (app/editor/editor_window.h).
#include "app/editor/editor_window.h"

#include <epoxy/gl.h>
// GLFW after epoxy, without its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdint>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "app/io/image_io.h"
#include "presets/atomic_file.h"
#include "presets/file_reader.h"
#include "renderer/gl/readback.h"

namespace sky::app {
namespace {

constexpr std::size_t kMaxLayoutBytes = 1u << 20;  // imgui.ini larger than this is ignored unread

std::string GlfwError(const char* fallback) {
  const char* description = nullptr;
  glfwGetError(&description);
  return description != nullptr ? description : fallback;
}

}  // namespace

EditorWindow::EditorWindow(int width, int height, const std::filesystem::path& config) {
  glfwSetErrorCallback(nullptr);
  if (glfwInit() != GLFW_TRUE) {
    throw std::runtime_error(
        "cannot open a window: " + GlfwError("glfwInit failed") +
        " (no display? run under xvfb-run, or use the headless commands: skyeditor --help)");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, "skyeditor", nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string error = GlfwError("unknown GLFW error");
    glfwTerminate();
    throw std::runtime_error("cannot create an OpenGL 3.3 core window: " + error);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  if (!config.empty()) {
    std::error_code error;
    std::filesystem::create_directories(config, error);
    ini_path_ = (config / "imgui.ini").string();
  }
  // ImGui's own ini reader would fopen a FIFO and block: the layout goes through the guarded reader
  // and the atomic writer instead (SaveLayout), and ImGui never touches the file itself.
  ImGui::GetIO().IniFilename = nullptr;
  if (!ini_path_.empty()) {
    const presets::ReadResult layout =
        presets::ReadRegularFile(ini_path_, kMaxLayoutBytes, "an ImGui layout file");
    if (layout.Ok()) ImGui::LoadIniSettingsFromMemory(layout.text.data(), layout.text.size());
    std::error_code error;
    first_start_ = !std::filesystem::exists(ini_path_, error);  // the first start with this settings folder
  }
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ = true;
}

EditorWindow::~EditorWindow() {
  if (imgui_) {
    SaveLayout();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void EditorWindow::SaveLayout() {
  ImGuiIO& io = ImGui::GetIO();
  io.WantSaveIniSettings = false;
  if (ini_path_.empty()) return;
  std::size_t size = 0;
  const char* text = ImGui::SaveIniSettingsToMemory(&size);
  presets::WriteFileAtomically(ini_path_, std::string_view(text, size));  // best effort, as ImGui's own
}

void EditorWindow::WaitEvents(double timeout_s) {
  if (timeout_s > 0.0) {
    glfwWaitEventsTimeout(timeout_s);
  } else {
    glfwPollEvents();
  }
}

bool EditorWindow::TakeCloseRequest() {
  if (!glfwWindowShouldClose(window_)) return false;
  glfwSetWindowShouldClose(window_, GLFW_FALSE);
  return true;
}

std::pair<int, int> EditorWindow::FramebufferSize() const {
  int width = 0;
  int height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return {width, height};
}

bool EditorWindow::KeyDown(int glfw_key) const { return glfwGetKey(window_, glfw_key) == GLFW_PRESS; }

void EditorWindow::SetTitle(const std::string& title) {
  if (title == title_) return;
  title_ = title;
  glfwSetWindowTitle(window_, title_.c_str());
}

void EditorWindow::NewFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void EditorWindow::DrawUi() { ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData()); }

void EditorWindow::Present() { glfwSwapBuffers(window_); }

void EditorWindow::SaveLayoutIfAsked() {
  if (ImGui::GetIO().WantSaveIniSettings) SaveLayout();
}

core::Result EditorWindow::SaveScreenshot(const std::string& path, int width, int height) const {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  gl::FlipRows(pixels, static_cast<std::size_t>(width) * 4, height);
  for (std::size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 255;
  const EncodedImage image = EncodePng(pixels, width, height);
  const presets::WriteResult written = image.Ok() ? presets::WriteFileAtomically(path, image.bytes)
                                                  : presets::WriteResult{path + ": " + image.error};
  if (!written.Ok()) return core::Result::Error(written.error);
  return {};
}

}  // namespace sky::app
