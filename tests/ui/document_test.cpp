// The open document (dirty state, title, undo through edits) and the unsaved-changes guard.
#include "ui/document.h"

#include <gtest/gtest.h>

namespace sky::ui {
namespace {

core::Scene WithG(double g) {
  core::Scene scene;
  scene.atmosphere.mie.g = g;
  return scene;
}

TEST(Document, EditsMakeItDirtyAndUndoingBackMakesItClean) {
  Document document(WithG(0.8), "Earth");
  EXPECT_FALSE(document.Dirty());
  EXPECT_TRUE(document.Edit(WithG(0.7)));
  EXPECT_TRUE(document.Dirty());
  document.Undo();
  EXPECT_FALSE(document.Dirty());
  document.Redo();
  EXPECT_EQ(document.scene().atmosphere.mie.g, 0.7);
}

TEST(Document, RenameAndDescribeAreUndoStepsThatMakeItDirty) {
  Document document(WithG(0.8), "Earth");
  document.Opened(WithG(0.8), "Earth", "/p.json", "clear");
  EXPECT_TRUE(document.Rename("Mars"));
  EXPECT_EQ(document.name(), "Mars");
  EXPECT_TRUE(document.Dirty());
  EXPECT_TRUE(document.Describe("dusty"));
  EXPECT_EQ(document.description(), "dusty");
  document.Undo();
  EXPECT_EQ(document.description(), "clear");
  EXPECT_EQ(document.name(), "Mars");
  document.Undo();
  EXPECT_EQ(document.name(), "Earth");
  EXPECT_FALSE(document.Dirty());
  EXPECT_FALSE(document.CanUndo());
  document.Redo();
  EXPECT_EQ(document.name(), "Mars");
  document.Saved("/p.json");
  EXPECT_FALSE(document.Dirty());
  EXPECT_FALSE(document.Rename("Mars")) << "renaming to the same name records nothing";
}

TEST(Document, ADragIsOneUndoStep) {
  Document document(WithG(0.8));
  for (double g : {0.75, 0.7, 0.65}) document.Edit(WithG(g), "/mie/g");
  document.EndEdit();
  document.Edit(WithG(0.6), "/mie/g");
  document.Undo();
  EXPECT_EQ(document.scene().atmosphere.mie.g, 0.65);
  document.Undo();
  EXPECT_EQ(document.scene().atmosphere.mie.g, 0.8);
  EXPECT_FALSE(document.CanUndo());
}

TEST(Document, SavedAndOpenedReset) {
  Document document(WithG(0.8), "Earth");
  document.Edit(WithG(0.5));
  document.Saved("/tmp/a.json");
  EXPECT_FALSE(document.Dirty());
  EXPECT_EQ(document.path(), "/tmp/a.json");
  EXPECT_TRUE(document.CanUndo());  // saving keeps the history
  document.Undo();
  EXPECT_TRUE(document.Dirty());  // back before the save differs from the file
  document.Opened(WithG(0.3), "Mars", "");
  EXPECT_FALSE(document.Dirty());
  EXPECT_FALSE(document.CanUndo());
  EXPECT_EQ(document.name(), "Mars");
  EXPECT_TRUE(document.path().empty());
}

TEST(Document, TitleShowsNameStarAndPath) {
  Document document(WithG(0.8), "Earth, sunset");
  EXPECT_EQ(document.Title().find("Earth, sunset"), 0u);
  EXPECT_EQ(document.Title().find('*'), std::string::npos);
  document.Edit(WithG(0.1));
  EXPECT_EQ(document.Title().find("Earth, sunset*"), 0u);
  document.Saved("/home/me/sunset.json");
  EXPECT_NE(document.Title().find("/home/me/sunset.json"), std::string::npos);
  EXPECT_EQ(document.Title().find('*'), std::string::npos);
}

TEST(UnsavedChangesGuard, CleanPassesDirtyWaitsForTheAnswer) {
  UnsavedChangesGuard guard;
  EXPECT_EQ(guard.Request(GuardedAction::kOpen, "a.json", false), GuardedAction::kOpen);
  EXPECT_FALSE(guard.Waiting());
  EXPECT_EQ(guard.Request(GuardedAction::kOpen, "b.json", true), GuardedAction::kNone);
  EXPECT_TRUE(guard.Waiting());
  EXPECT_EQ(guard.argument(), "b.json");
  EXPECT_EQ(guard.Discard(), GuardedAction::kOpen);
  EXPECT_FALSE(guard.Waiting());
  EXPECT_EQ(guard.Request(GuardedAction::kQuit, {}, true), GuardedAction::kNone);
  guard.Cancel();
  EXPECT_FALSE(guard.Waiting());
  EXPECT_EQ(guard.Discard(), GuardedAction::kNone);
}

}  // namespace
}  // namespace sky::ui
