// A/B comparison (View > Snapshots): a few named snapshots of the scene, and what the viewport shows
// of them: the current scene (A), one snapshot (B) in its place, or a split view with A on the left
// half and B on the right, a divider between. Pure state and layout; the app renders and draws it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "renderer/core/result.h"
#include "renderer/core/scene.h"
#include "ui/viewport_layout.h"

namespace sky::ui {

inline constexpr std::size_t kMaxSnapshots = 4;
// The divider of the split view, in framebuffer pixels.
inline constexpr int kSplitDividerPixels = 2;

enum class CompareMode {
  kCurrent,   // A: the document's scene, as without snapshots
  kSnapshot,  // B: the selected snapshot in its place (edits still go to A)
  kSplit,     // A on the left half, B on the right
};

struct Snapshot {
  std::string name;
  core::Scene scene;
};

class Snapshots {
 public:
  // Keeps `scene` as `name` (a snapshot of that name is replaced) and selects it. An error, and no
  // change, for an empty name or a fifth name (kMaxSnapshots: delete one first).
  core::Result Take(const std::string& name, const core::Scene& scene);
  // Forgets `name`; back to the current scene when it was the one compared. False when there is none.
  bool Remove(const std::string& name);
  // Selects `name` as B. False when there is none.
  bool Select(const std::string& name);
  const Snapshot* Find(const std::string& name) const;
  const Snapshot* selected() const;  // B, or null when there are none
  const std::vector<Snapshot>& all() const { return snapshots_; }

  // What the viewport shows; kSnapshot and kSplit need a selected snapshot (else kCurrent).
  CompareMode mode() const { return selected() ? mode_ : CompareMode::kCurrent; }
  void set_mode(CompareMode mode) { mode_ = mode; }
  // The scene the viewport shows whole (kCurrent: `current`; kSnapshot: B as WithView gives it). In
  // kSplit, A.
  core::Scene Viewed(const core::Scene& current) const;
  // B as the viewport draws it (WithView of the selected snapshot); `current` when there is none.
  core::Scene B(const core::Scene& current) const;

 private:
  std::vector<Snapshot> snapshots_;
  std::size_t selected_ = 0;
  CompareMode mode_ = CompareMode::kCurrent;
};

// `snapshot` seen from `current`'s view: its camera's position, yaw, pitch and field of view are
// `current`'s, so A and B frame the same view while the camera flies (the split's halves join); the
// rest, the exposure settings included, is the snapshot's.
core::Scene WithView(const core::Scene& snapshot, const core::Scene& current);

// The split view's parts of `viewport` (top-left origin): A's left half, B's right half and the divider
// centred between them (they do not overlap; together they are the viewport). A viewport narrower than
// the divider plus two pixels gives A all of it.
struct SplitRects {
  PixelRect left;
  PixelRect divider;
  PixelRect right;
};
SplitRects SplitViewport(const PixelRect& viewport);

// What the Snapshots window asked for.
struct SnapshotAction {
  enum class Type { kNone, kTake, kRemove, kSelect, kRestore, kMode } type = Type::kNone;
  std::string name;
  CompareMode mode = CompareMode::kCurrent;
};
struct SnapshotPanelState {
  std::string new_name = "A";
};
// The window while `*open`: a name and Take, the list (select as B, Restore, Delete) and the mode.
SnapshotAction DrawSnapshotPanel(bool* open, const Snapshots& snapshots, SnapshotPanelState& state);

}  // namespace sky::ui
