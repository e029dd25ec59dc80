// Labels of undo steps: the field table's names with the old and the new value.
#include "ui/undo_label.h"

#include <gtest/gtest.h>

#include "renderer/core/sun_arc.h"
#include "ui/document.h"

namespace sky::ui {
namespace {

const std::string kArrow = kLabelArrow;

TEST(UndoLabel, OneFieldNamesItsSectionFieldAndValues) {
  core::Scene before;
  before.atmosphere.mie.g = 0.76;
  core::Scene after = before;
  after.atmosphere.mie.g = 0.8;
  EXPECT_EQ(DescribeSceneEdit(before, after), "Mie g 0.76" + kArrow + "0.8");
}

TEST(UndoLabel, ValuesAreRoundedToFourDigitsAndUnitSuffixesDropped) {
  core::Scene before;
  core::Scene after = before;
  after.atmosphere.planet.radius_km = 6371.0004;
  EXPECT_EQ(DescribeSceneEdit(before, after),
            "Planet radius " + LabelNumber(before.atmosphere.planet.radius_km) + kArrow + "6371");
  EXPECT_EQ(LabelNumber(0.123456), "0.1235");
  EXPECT_EQ(LabelNumber(1.5e-5), "1.5e-05");
  EXPECT_EQ(LabelNumber(123456.7), "123457");
}

TEST(UndoLabel, TwoFieldsOfOneSectionShareItsTitle) {
  core::Scene before;
  core::Scene after = before;
  after.atmosphere.mie.g = 0.5;
  after.atmosphere.mie.scale_height_km = 2.0;
  const std::string label = DescribeSceneEdit(before, after);
  EXPECT_EQ(label, "Mie scale height 1.2" + kArrow + "2, g 0.8" + kArrow + "0.5");  // in the table's order
  after.atmosphere.mie.scale_height_km = before.atmosphere.mie.scale_height_km;
  after.render.view_samples = before.render.view_samples + 1;
  const std::string two = DescribeSceneEdit(before, after);
  EXPECT_NE(two.find("; Render view samples "), std::string::npos) << two;
}

TEST(UndoLabel, ManyFieldsAreCountedBySection) {
  core::Scene before;
  core::Scene after = before;
  after.atmosphere.mie.g = 0.5;
  after.atmosphere.mie.scale_height_km = 2.0;
  after.render.view_samples = before.render.view_samples + 1;
  EXPECT_EQ(DescribeSceneEdit(before, after), "3 fields in Mie, Render");
  after.render.view_samples = before.render.view_samples;
  after.atmosphere.mie.absorption_per_km = {1e-3, 1e-3, 1e-3};
  EXPECT_EQ(DescribeSceneEdit(before, after).rfind("Mie ", 0), 0u);  // one section: the fields named
}

TEST(UndoLabel, TheSunAlongItsArcIsATimeOfDay) {
  core::Scene before;
  core::SetTimeOfDay(before.sun, 8.0);
  core::Scene after = before;
  core::SetTimeOfDay(after.sun, 9.5);
  EXPECT_EQ(DescribeSceneEdit(before, after), "Time of day 08:00" + kArrow + "09:30");
  core::Scene turned = after;
  core::FitArcToSun(turned.sun, false);
  turned.sun.azimuth_deg += 10.0;  // off the arc: a plain field edit
  EXPECT_EQ(DescribeSceneEdit(before, turned).find("Time of day"), std::string::npos);
}

TEST(UndoLabel, NothingChangedIsEmptyAndEnumsAreUnquoted) {
  core::Scene scene;
  EXPECT_EQ(DescribeSceneEdit(scene, scene), "");
  core::Scene after = scene;
  after.render.method =
      scene.render.method == core::Method::kLut ? core::Method::kRaymarch : core::Method::kLut;
  const std::string label = DescribeSceneEdit(scene, after);
  EXPECT_EQ(label.find('"'), std::string::npos) << label;
  EXPECT_EQ(label.rfind("Render method ", 0), 0u) << label;
}

TEST(UndoLabel, DocumentNamesAndDescriptions) {
  DocumentState before{core::Scene{}, "Earth", "clear"};
  DocumentState after = before;
  after.name = "Mars";
  after.description = "dusty";
  EXPECT_EQ(DescribeDocumentEdit(before, after), "Name \"Earth\"" + kArrow + "\"Mars\"; Description edited");
}

TEST(UndoLabel, ForDisplayDrawsTheArrowInAscii) {
  EXPECT_EQ(ForDisplay("Mie g 0.76" + kArrow + "0.8"), "Mie g 0.76 -> 0.8");
}

TEST(Document, TheHistoryListsLabelledStepsAndGoesToOne) {
  Document document(core::Scene{}, "Earth");
  core::Scene scene;
  scene.atmosphere.mie.g = 0.5;
  document.Edit(scene, "/mie/g");
  scene.atmosphere.mie.g = 0.6;
  document.Edit(scene, "/mie/g");  // the same drag
  document.EndEdit();
  document.Rename("Haze");
  const std::vector<std::string> history = document.History();
  ASSERT_EQ(history.size(), 3u);
  EXPECT_EQ(history[0], "Opened");
  EXPECT_EQ(history[1], "Mie g " + LabelNumber(core::Scene{}.atmosphere.mie.g) + kArrow + "0.6");
  EXPECT_EQ(history[2], "Name \"Earth\"" + kArrow + "\"Haze\"");
  EXPECT_EQ(document.UndoLabel(), history[2]);
  document.GoTo(0);
  EXPECT_FALSE(document.Dirty());
  EXPECT_EQ(document.RedoLabel(), history[1]);
  document.GoTo(2);
  EXPECT_EQ(document.name(), "Haze");
  EXPECT_EQ(document.scene().atmosphere.mie.g, 0.6);
}

}  // namespace
}  // namespace sky::ui
