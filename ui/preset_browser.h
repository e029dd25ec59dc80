// File > Preset browser: the built-in presets and the recent files as a grid of cards, each with its
// thumbnail (rendered and cached by the app), name, description and source; a click opens it
// (through the same unsaved-changes question as File > Open).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sky::ui {

struct BrowserCard {
  std::string source;       // "builtin:mars" or a file path
  std::string title;        // the preset's name
  std::string description;  // its description, or why it cannot be loaded
  bool builtin = false;
  bool loadable = true;        // false: the file is missing or invalid (the card says why, no click)
  std::uintptr_t texture = 0;  // the thumbnail (a GL texture id), 0 while it is being rendered
  int texture_width = 0;
  int texture_height = 0;
};

// The window while `*open`; returns the index of the card clicked.
std::optional<std::size_t> DrawPresetBrowser(bool* open, const std::vector<BrowserCard>& cards);

}  // namespace sky::ui
