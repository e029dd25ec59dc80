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
