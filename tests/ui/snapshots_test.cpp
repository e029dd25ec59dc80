// A/B snapshots: taking, replacing, the limit, removing, what the viewport shows, the split's parts.
#include "ui/snapshots.h"

#include <gtest/gtest.h>

namespace sky::ui {
namespace {

core::Scene WithSun(double elevation) {
  core::Scene scene;
  scene.sun.elevation_deg = elevation;
  return scene;
}

TEST(Snapshots, TakeKeepsTheSceneUnderItsNameAndSelectsIt) {
  Snapshots snapshots;
  EXPECT_EQ(snapshots.selected(), nullptr);
  EXPECT_FALSE(snapshots.Take("", WithSun(1)).ok());
  EXPECT_TRUE(snapshots.Take("a", WithSun(10)).ok());
  EXPECT_TRUE(snapshots.Take("b", WithSun(20)).ok());
  EXPECT_EQ(snapshots.selected()->name, "b");
  EXPECT_TRUE(snapshots.Take("a", WithSun(15)).ok());  // the same name replaces
  EXPECT_EQ(snapshots.all().size(), 2u);
  EXPECT_EQ(snapshots.selected()->name, "a");
  EXPECT_EQ(snapshots.Find("a")->scene.sun.elevation_deg, 15);
}

TEST(Snapshots, AtMostFourAndAFifthChangesNothing) {
  Snapshots snapshots;
  for (const char* name : {"1", "2", "3", "4"}) EXPECT_TRUE(snapshots.Take(name, WithSun(1)).ok());
  EXPECT_FALSE(snapshots.Take("5", WithSun(5)).ok());
  EXPECT_EQ(snapshots.all().size(), kMaxSnapshots);
  EXPECT_EQ(snapshots.Find("5"), nullptr);
  EXPECT_EQ(snapshots.selected()->name, "4");
}

TEST(Snapshots, TheViewportShowsASnapshotOnlyWhileOneIsSelected) {
  Snapshots snapshots;
  const core::Scene current = WithSun(40);
  snapshots.set_mode(CompareMode::kSnapshot);
  EXPECT_EQ(snapshots.mode(), CompareMode::kCurrent);  // nothing to show
  EXPECT_EQ(snapshots.Viewed(current).sun.elevation_deg, 40);
  snapshots.Take("low", WithSun(2));
  snapshots.set_mode(CompareMode::kSnapshot);
  EXPECT_EQ(snapshots.Viewed(current).sun.elevation_deg, 2);
  snapshots.set_mode(CompareMode::kSplit);
  EXPECT_EQ(snapshots.Viewed(current).sun.elevation_deg, 40);  // the split's A
  EXPECT_TRUE(snapshots.Remove("low"));
  EXPECT_FALSE(snapshots.Remove("low"));
  EXPECT_EQ(snapshots.mode(), CompareMode::kCurrent);
}

TEST(Snapshots, BIsSeenFromTheCurrentView) {
  core::Scene snapshot = WithSun(5);
  snapshot.camera.exposure_ev = 7.0;
  snapshot.camera.yaw_deg = 10.0;
  core::Scene current = WithSun(40);
  current.camera.position_km = {0.0, 3.0, 0.0};
  current.camera.yaw_deg = 120.0;
  current.camera.pitch_deg = -4.0;
  current.camera.fov_y_deg = 45.0;
  const core::Scene b = WithView(snapshot, current);
  EXPECT_EQ(b.camera.position_km, current.camera.position_km);
  EXPECT_EQ(b.camera.yaw_deg, 120.0);
  EXPECT_EQ(b.camera.pitch_deg, -4.0);
  EXPECT_EQ(b.camera.fov_y_deg, 45.0);
  EXPECT_EQ(b.camera.exposure_ev, 7.0);  // the snapshot's exposure
  EXPECT_EQ(b.sun, snapshot.sun);
  Snapshots snapshots;
  snapshots.Take("s", snapshot);
  snapshots.set_mode(CompareMode::kSnapshot);
  EXPECT_EQ(snapshots.Viewed(current), b);
  EXPECT_EQ(snapshots.B(current), b);
}

TEST(Snapshots, RemovingAnotherKeepsTheSelection) {
  Snapshots snapshots;
  snapshots.Take("a", WithSun(1));
  snapshots.Take("b", WithSun(2));
  snapshots.Take("c", WithSun(3));
  EXPECT_TRUE(snapshots.Select("c"));
  snapshots.set_mode(CompareMode::kSplit);
  EXPECT_TRUE(snapshots.Remove("a"));
  EXPECT_EQ(snapshots.selected()->name, "c");
  EXPECT_EQ(snapshots.mode(), CompareMode::kSplit);
  EXPECT_FALSE(snapshots.Select("a"));
}

TEST(Snapshots, TheSplitsPartsTileTheViewport) {
  const PixelRect viewport{430, 19, 531, 300};
  const SplitRects parts = SplitViewport(viewport);
  EXPECT_EQ(parts.left.x, viewport.x);
  EXPECT_EQ(parts.divider.x, parts.left.x + parts.left.width);
  EXPECT_EQ(parts.divider.width, kSplitDividerPixels);
  EXPECT_EQ(parts.right.x, parts.divider.x + kSplitDividerPixels);
  EXPECT_EQ(parts.right.x + parts.right.width, viewport.x + viewport.width);
  EXPECT_LE(std::abs(parts.left.width - parts.right.width), 1);
  for (const PixelRect& part : {parts.left, parts.divider, parts.right}) {
    EXPECT_EQ(part.y, viewport.y);
    EXPECT_EQ(part.height, viewport.height);
  }
  const SplitRects narrow = SplitViewport({0, 0, 3, 10});
  EXPECT_EQ(narrow.left.width, 3);
  EXPECT_EQ(narrow.right.width, 0);
}

}  // namespace
}  // namespace sky::ui
