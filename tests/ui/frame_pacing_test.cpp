// The editor's frame pacing: preview while changing, full size after 0.2 s of stillness (not after a
// one-frame pause), waits only when nothing moves, presented frames per second from the wall clock.
#include "ui/frame_pacing.h"

#include <gtest/gtest.h>

namespace sky::ui {
namespace {

TEST(ProgressiveRender, PreviewsWhileChangingAndRendersFullSizeOnceStill) {
  ProgressiveRender pacing;
  EXPECT_EQ(pacing.Next(true, 0.0, true), ViewportAction::kRenderPreview);
  EXPECT_TRUE(pacing.full_size_pending());
  // A drag that pauses for a frame (16 ms) keeps its preview.
  EXPECT_EQ(pacing.Next(false, 0.016, true), ViewportAction::kShowLast);
  EXPECT_EQ(pacing.Next(true, 0.033, true), ViewportAction::kRenderPreview);
  EXPECT_EQ(pacing.Next(false, 0.1, true), ViewportAction::kShowLast);
  EXPECT_NEAR(pacing.SecondsUntilFull(0.1), 0.133, 1e-9);
  EXPECT_EQ(pacing.Next(false, 0.232, true), ViewportAction::kShowLast);  // 0.199 s still
  EXPECT_EQ(pacing.Next(false, 0.234, true), ViewportAction::kRenderFull);
  EXPECT_FALSE(pacing.full_size_pending());
  EXPECT_EQ(pacing.SecondsUntilFull(0.3), 0.0);
  EXPECT_EQ(pacing.Next(false, 5.0, true), ViewportAction::kShowLast);  // once only
}

TEST(ProgressiveRender, WithoutAPreviewEveryChangeRendersFullSize) {
  ProgressiveRender pacing;
  EXPECT_EQ(pacing.Next(true, 0.0, false), ViewportAction::kRenderFull);
  EXPECT_FALSE(pacing.full_size_pending());
  EXPECT_EQ(pacing.Next(false, 1.0, false), ViewportAction::kShowLast);
}

TEST(WaitTimeout, WaitsOnlyWhenNothingMoves) {
  EXPECT_EQ(WaitTimeoutS({.busy = true, .full_size_pending = true, .seconds_until_full = 0.1}), 0.0);
  EXPECT_EQ(WaitTimeoutS({.busy = false, .full_size_pending = true, .seconds_until_full = 0.1}), 0.1);
  EXPECT_EQ(WaitTimeoutS({.busy = false, .full_size_pending = true, .seconds_until_full = 5.0}), kIdleWaitS);
  EXPECT_EQ(WaitTimeoutS({.busy = false, .full_size_pending = false, .seconds_until_full = 0.0}), kIdleWaitS);
}

TEST(PresentedRate, CountsTheFramesOfTheLastSecond) {
  PresentedRate rate;
  EXPECT_EQ(rate.PerSecond(0.0), 0.0);
  for (int i = 0; i < 30; ++i) rate.Presented(i / 30.0);  // 30 frames over 0 .. 0.967 s
  EXPECT_EQ(rate.PerSecond(0.99), 30.0);
  EXPECT_EQ(rate.PerSecond(1.5), 14.0);  // frames after 0.5 s: 16/30 .. 29/30
  rate.Presented(3.0);                   // an idle gap, then one frame
  EXPECT_EQ(rate.PerSecond(3.0), 1.0);
}

ViewportImage Image() {
  ViewportImage image;
  image.framebuffer_width = 800;
  image.framebuffer_height = 600;
  image.rect = {430, 20, 370, 552};
  return image;
}

// The first image, and then only what changed: an edit of A redraws A alone in the split view.
TEST(NeedsRedraw, TheFirstImageAndEachChangeRedrawStillnessDoesNot) {
  const ViewportImage now = Image();
  EXPECT_TRUE(NeedsRedraw(std::nullopt, now, true, true, true).changed);
  EXPECT_FALSE(NeedsRedraw(now, now, true, true, true).changed);
  EXPECT_TRUE(NeedsRedraw(now, now, false, true, true).changed);  // auto exposure still adapting

  ViewportImage edited = now;
  edited.a.atmosphere.mie.g = 0.5;
  EXPECT_TRUE(NeedsRedraw(now, edited, true, true, true).changed);
  ViewportImage moved = now;
  moved.rect.x = 0;  // the inspector floats: the viewport is the whole width
  EXPECT_TRUE(NeedsRedraw(now, moved, true, true, true).changed);
  ViewportImage false_colour = now;
  false_colour.false_colour = true;
  EXPECT_TRUE(NeedsRedraw(now, false_colour, true, true, true).changed);
}

TEST(NeedsRedraw, TheSplitViewRedrawsBOnlyWhenBOrTheFrameChangesOrWasAPreview) {
  ViewportImage split = Image();
  split.b = core::Scene{};
  split.b->sun.elevation_deg = 5.0;
  const ViewportRedraw first = NeedsRedraw(Image(), split, true, true, true);
  EXPECT_TRUE(first.changed);
  EXPECT_TRUE(first.b_due);

  ViewportImage a_edited = split;
  a_edited.a.atmosphere.mie.g = 0.5;
  const ViewportRedraw a_only = NeedsRedraw(split, a_edited, true, true, true);
  EXPECT_TRUE(a_only.changed);
  EXPECT_FALSE(a_only.b_due);
  EXPECT_TRUE(NeedsRedraw(split, a_edited, true, true, false).b_due);  // B's last image was a preview
  EXPECT_TRUE(NeedsRedraw(split, split, true, false, true).b_due);     // B's exposure adapting

  ViewportImage resized = split;
  resized.framebuffer_width = 1024;
  EXPECT_TRUE(NeedsRedraw(split, resized, true, true, true).b_due);

  const ViewportRedraw back = NeedsRedraw(split, Image(), true, true, true);  // the split view closed
  EXPECT_TRUE(back.changed);
  EXPECT_FALSE(back.b_due);
}

}  // namespace
}  // namespace sky::ui
