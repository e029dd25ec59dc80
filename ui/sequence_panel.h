// The Render sequence window (File > Render sequence): a sweep of one numeric field or the time of
// day (`skyeditor render --sweep`, docs/cli.md), the frame-name pattern and size, progress and Cancel.
// It returns what was pressed; the app validates and renders (app/io/sweep_render.h).
#pragma once

#include <string>
#include <vector>

#include "renderer/core/sun_arc.h"

namespace sky::ui {

struct SequencePanelState {
  std::string pointer = std::string(core::kTimeOfDayPointer);
  double from = 5.0;
  double to = 19.0;
  int count = 57;
  std::string pattern = "frames/sky_%04d.png";
  int width = 640;
  int height = 360;
};

struct SequenceView {
  bool running = false;
  int done = 0;
  int count = 0;
  std::string last;  // the last progress line
};

enum class SequenceAction { kNone, kRender, kCancel };

// The pointers a sweep can take: the time of day, then every number and integer field in file order.
std::vector<std::string> SweepablePointers();
// "POINTER=FROM:TO:COUNT" as `--sweep` takes it.
std::string SweepText(const SequencePanelState& state);

SequenceAction DrawSequencePanel(SequencePanelState& state, const SequenceView& view);

}  // namespace sky::ui
