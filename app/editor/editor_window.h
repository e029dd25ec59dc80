// The editor's window and ImGui's lifetime: the GLFW window with its OpenGL 3.3 core context, ImGui's
// context and backends, its layout (imgui.ini in the settings folder, read and written through the
// guarded reader and the atomic writer), and the frame loop's steps (wait or poll, a new UI frame, the UI
// drawn, the swap). The only GLFW and ImGui backend code of the editor, besides the keys it reads.
#pragma once

#include <filesystem>
#include <string>
#include <utility>

#include "renderer/core/result.h"

struct GLFWwindow;

namespace sky::app {

class EditorWindow {
 public:
  // Opens a width x height window and ImGui with its layout from `config` (the settings folder, created
  // if missing; empty: no layout kept). Throws std::runtime_error with context when there is no display or
  // no OpenGL 3.3 core context.
  EditorWindow(int width, int height, const std::filesystem::path& config);
  ~EditorWindow();  // saves the layout, shuts ImGui and GLFW down (GL objects must be gone by then)
  EditorWindow(const EditorWindow&) = delete;
  EditorWindow& operator=(const EditorWindow&) = delete;

  bool first_start() const { return first_start_; }  // no imgui.ini existed in the settings folder
  // Sleeps until input arrives or `timeout_s` passes (> 0), or polls the events at once (0).
  void WaitEvents(double timeout_s);
  // The close box was clicked since the last call (the request is cleared: the editor may ask first).
  bool TakeCloseRequest();
  std::pair<int, int> FramebufferSize() const;  // pixels
  bool KeyDown(int glfw_key) const;
  void SetTitle(const std::string& title);
  void NewFrame();           // ImGui's new frame (its input from GLFW)
  void DrawUi();             // ImGui's draw data over what is in the default framebuffer
  void Present();            // swaps the buffers
  void SaveLayoutIfAsked();  // when ImGui's layout changed
  // The back buffer (the frame just drawn, UI included) as PNG, written atomically; the error names the path.
  core::Result SaveScreenshot(const std::string& path, int width, int height) const;
  void SaveLayout();  // ImGui's window layout to imgui.ini (best effort, as ImGui's own)

 private:
  GLFWwindow* window_ = nullptr;
  bool imgui_ = false;
  std::string ini_path_;
  bool first_start_ = false;
  std::string title_;
};

}  // namespace sky::app
