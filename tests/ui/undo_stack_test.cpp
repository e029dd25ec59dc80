// Undo and redo of scene edits; a slider drag (one merge key) is one step.
#include "ui/undo_stack.h"

#include <gtest/gtest.h>

namespace sky::ui {
namespace {

core::Scene WithSun(double elevation) {
  core::Scene s;
  s.sun.elevation_deg = elevation;
  return s;
}

TEST(UndoStack, UndoRedoWalkTheHistory) {
  UndoStack stack(WithSun(10));
  EXPECT_FALSE(stack.CanUndo());
  EXPECT_TRUE(stack.Commit(WithSun(20)));
  EXPECT_TRUE(stack.Commit(WithSun(30)));
  EXPECT_EQ(stack.Undo().sun.elevation_deg, 20);
  EXPECT_EQ(stack.Undo().sun.elevation_deg, 10);
  EXPECT_FALSE(stack.CanUndo());
  EXPECT_EQ(stack.Undo().sun.elevation_deg, 10);  // nothing left: stays
  EXPECT_EQ(stack.Redo().sun.elevation_deg, 20);
  EXPECT_EQ(stack.Redo().sun.elevation_deg, 30);
  EXPECT_FALSE(stack.CanRedo());
}

TEST(UndoStack, ADragIsOneStep) {
  UndoStack stack(WithSun(10));
  for (double e = 11; e <= 40; e += 1) stack.Commit(WithSun(e), "/sun/elevation_deg");
  stack.EndMerge();
  EXPECT_EQ(stack.Current().sun.elevation_deg, 40);
  EXPECT_EQ(stack.Undo().sun.elevation_deg, 10);
  EXPECT_FALSE(stack.CanUndo());
}

TEST(UndoStack, SeparateDragsAreSeparateSteps) {
  UndoStack stack(WithSun(10));
  stack.Commit(WithSun(20), "/sun/elevation_deg");
  stack.EndMerge();
  stack.Commit(WithSun(30), "/sun/elevation_deg");
  core::Scene hazy = WithSun(30);
  hazy.atmosphere.mie.g = 0.5;
  stack.Commit(hazy, "/mie/g");
  EXPECT_EQ(stack.Undo().atmosphere.mie.g, 0.8);
  EXPECT_EQ(stack.Undo().sun.elevation_deg, 20);
  EXPECT_EQ(stack.Undo().sun.elevation_deg, 10);
}

TEST(UndoStack, NewEditDropsTheRedoBranch) {
  UndoStack stack(WithSun(10));
  stack.Commit(WithSun(20));
  stack.Undo();
  stack.Commit(WithSun(5));
  EXPECT_FALSE(stack.CanRedo());
  EXPECT_EQ(stack.Undo().sun.elevation_deg, 10);
}

TEST(UndoStack, UnchangedCommitRecordsNothing) {
  UndoStack stack(WithSun(10));
  EXPECT_FALSE(stack.Commit(WithSun(10)));
  EXPECT_FALSE(stack.CanUndo());
}

TEST(UndoStack, CapacityDropsTheOldestSteps) {
  UndoStack stack(WithSun(0), 4);
  for (int i = 1; i <= 10; ++i) stack.Commit(WithSun(i));
  int undos = 0;
  while (stack.CanUndo()) {
    stack.Undo();
    ++undos;
  }
  EXPECT_EQ(undos, 3);
  EXPECT_EQ(stack.Current().sun.elevation_deg, 7);
}

TEST(UndoStack, ResetForgetsTheHistory) {
  UndoStack stack(WithSun(10));
  stack.Commit(WithSun(20));
  stack.Reset(WithSun(50));
  EXPECT_FALSE(stack.CanUndo());
  EXPECT_EQ(stack.Current().sun.elevation_deg, 50);
}

}  // namespace
}  // namespace sky::ui
