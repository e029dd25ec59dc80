// Typed values are clamped to the preset format's ranges with a message; non-finite values are refused.
#include "ui/field_edit.h"

#include <gtest/gtest.h>

#include <limits>

namespace sky::ui {
namespace {

const core::FieldDescriptor& Field(const char* pointer) {
  const core::FieldDescriptor* field = core::FindField(pointer);
  EXPECT_NE(field, nullptr) << pointer;
  return *field;
}

TEST(ClampToField, InsideIsUnchanged) {
  const ClampedValue v = ClampToField(Field("/mie/g"), 0.5, 0.8);
  EXPECT_EQ(v.value, 0.5);
  EXPECT_FALSE(v.changed);
  EXPECT_TRUE(v.message.empty());
}

TEST(ClampToField, OutsideIsClampedAndSaidSo) {
  const ClampedValue v = ClampToField(Field("/mie/g"), 1.2, 0.8);
  EXPECT_EQ(v.value, 0.999);
  EXPECT_TRUE(v.changed);
  EXPECT_EQ(v.message, "/mie/g: 1.2 is outside [-0.999, 0.999], set to 0.999");
  EXPECT_EQ(ClampToField(Field("/planet/radius_km"), -5, 6360).value, 1.0);
}

TEST(ClampToField, NonFiniteKeepsThePreviousValue) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const ClampedValue v = ClampToField(Field("/sun/elevation_deg"), bad, 12.0);
    EXPECT_EQ(v.value, 12.0);
    EXPECT_TRUE(v.changed);
    EXPECT_NE(v.message.find("/sun/elevation_deg"), std::string::npos);
  }
}

TEST(ClampToField, IntegersAreRounded) {
  const ClampedValue v = ClampToField(Field("/render/view_samples"), 31.6, 32);
  EXPECT_EQ(v.value, 32.0);
  EXPECT_TRUE(v.changed);
  EXPECT_EQ(ClampToField(Field("/render/view_samples"), 5000, 32).value, 1024.0);
}

}  // namespace
}  // namespace sky::ui

namespace sky::ui {
namespace {

// ui::SetField, the inspector's and a script's one way into the scene: clamps, rounds, refuses.
TEST(SetField, NumbersAreClampedIntoTheSceneWithTheClampsMessage) {
  core::Scene scene;
  FieldValue value;
  value.number = 1.5;
  const FieldEdit edit = SetField(*core::FindField("/mie/g"), scene, value);
  EXPECT_TRUE(edit.changed);
  EXPECT_EQ(scene.atmosphere.mie.g, 0.999);
  ASSERT_EQ(edit.messages.size(), 1u);
  EXPECT_EQ(edit.messages[0], "/mie/g: 1.5 is outside [-0.999, 0.999], set to 0.999");

  value.number = std::numeric_limits<double>::quiet_NaN();
  const FieldEdit nan = SetField(*core::FindField("/mie/g"), scene, value);
  EXPECT_FALSE(nan.changed);
  EXPECT_EQ(scene.atmosphere.mie.g, 0.999);
  EXPECT_EQ(nan.messages.size(), 1u);
}

TEST(SetField, IntegersRoundVectorsClampPerChannelChoicesOutsideAreRefused) {
  core::Scene scene;
  FieldValue samples;
  samples.number = 12.6;
  EXPECT_TRUE(SetField(*core::FindField("/render/view_samples"), scene, samples).changed);
  EXPECT_EQ(scene.render.view_samples, 13);

  FieldValue albedo;
  albedo.vector = {0.5, 2.0, -1.0};
  const FieldEdit edit = SetField(*core::FindField("/planet/ground_albedo"), scene, albedo);
  EXPECT_EQ(scene.atmosphere.planet.ground_albedo, glm::dvec3(0.5, 1.0, 0.0));
  EXPECT_EQ(edit.messages.size(), 2u);  // two channels clamped

  const core::Scene before = scene;
  FieldValue method;
  method.choice = 7;
  const FieldEdit refused = SetField(*core::FindField("/render/method"), scene, method);
  EXPECT_FALSE(refused.changed);
  EXPECT_EQ(refused.messages.size(), 1u);
  EXPECT_EQ(scene, before);
  method.choice = 0;  // "raymarch"
  EXPECT_TRUE(SetField(*core::FindField("/render/method"), scene, method).changed);
  EXPECT_EQ(scene.render.method, core::Method::kRaymarch);
}

}  // namespace
}  // namespace sky::ui
