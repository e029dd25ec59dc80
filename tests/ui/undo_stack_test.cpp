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

namespace sky::ui {
namespace {

std::string Difference(const core::Scene& before, const core::Scene& after) {
  return std::to_string(before.sun.elevation_deg) + ">" + std::to_string(after.sun.elevation_deg);
}

TEST(UndoStack, EachStepCarriesTheLabelOfItsChange) {
  UndoStack stack(WithSun(10), 512, Difference);
  EXPECT_EQ(stack.UndoLabel(), "");
  stack.Commit(WithSun(20));
  stack.Commit(WithSun(30), {}, "explicit");
  EXPECT_EQ(stack.UndoLabel(), "explicit");
  stack.Undo();
  EXPECT_EQ(stack.UndoLabel(), Difference(WithSun(10), WithSun(20)));
  EXPECT_EQ(stack.RedoLabel(), "explicit");
  stack.Undo();
  EXPECT_EQ(stack.UndoLabel(), "");
  EXPECT_EQ(stack.RedoLabel(), Difference(WithSun(10), WithSun(20)));
}

TEST(UndoStack, AMergedDragIsLabelledFromBeforeTheDrag) {
  UndoStack stack(WithSun(10), 512, Difference);
  stack.Commit(WithSun(11), "/sun/elevation_deg");
  EXPECT_EQ(stack.Base("/sun/elevation_deg").sun.elevation_deg, 10);  // the drag continues from 10
  EXPECT_EQ(stack.Base("/mie/g").sun.elevation_deg, 11);              // another edit starts from 11
  stack.Commit(WithSun(25), "/sun/elevation_deg");
  EXPECT_EQ(stack.UndoLabel(), Difference(WithSun(10), WithSun(25)));
  EXPECT_EQ(stack.size(), 2u);
}

TEST(UndoStack, GoToJumpsAndKeepsTheLaterStepsForRedo) {
  UndoStack stack(WithSun(0), 512, Difference);
  for (int i = 1; i <= 4; ++i) stack.Commit(WithSun(i));
  EXPECT_EQ(stack.GoTo(1).sun.elevation_deg, 1);
  EXPECT_EQ(stack.index(), 1u);
  EXPECT_EQ(stack.size(), 5u);
  EXPECT_EQ(stack.Redo().sun.elevation_deg, 2);
  EXPECT_EQ(stack.GoTo(99).sun.elevation_deg, 4);  // past the end: the last step
  stack.GoTo(2);
  stack.Commit(WithSun(7));  // an edit drops the steps after the one gone to
  EXPECT_EQ(stack.size(), 4u);
  EXPECT_FALSE(stack.CanRedo());
  EXPECT_EQ(stack.label(3), Difference(WithSun(2), WithSun(7)));
}

TEST(UndoStack, TheOldestStepDroppedLeavesAnUnlabelledStart) {
  UndoStack stack(WithSun(0), 3, Difference);
  for (int i = 1; i <= 5; ++i) stack.Commit(WithSun(i));
  EXPECT_EQ(stack.size(), 3u);
  EXPECT_EQ(stack.label(0), "");
  EXPECT_EQ(stack.label(1), Difference(WithSun(3), WithSun(4)));
}

}  // namespace
}  // namespace sky::ui
