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

}  // namespace
}  // namespace sky::ui
