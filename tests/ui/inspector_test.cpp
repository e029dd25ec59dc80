// The inspector: labels and units from the field table, which controls another field disables, and a
// headless ImGui frame (no window, no GL) drawing every section for every built-in preset without
// changing the scene when nothing is touched — a widget that rounds a value on display would.
#include "ui/inspector.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <string>

#include "presets/builtin_presets.h"

namespace sky::ui {
namespace {

const core::FieldDescriptor& Field(const char* pointer) {
  const core::FieldDescriptor* field = core::FindField(pointer);
  EXPECT_NE(field, nullptr) << pointer;
  return *field;
}

TEST(Inspector, LabelsDropTheUnitSuffix) {
  EXPECT_EQ(FieldLabel(Field("/rayleigh/scale_height_km")), "scale height");
  EXPECT_EQ(FieldLabel(Field("/mie/scattering_per_km")), "scattering");
  EXPECT_EQ(FieldLabel(Field("/camera/exposure_ev")), "exposure");
  EXPECT_EQ(FieldLabel(Field("/sun/elevation_deg")), "elevation");
  EXPECT_EQ(FieldLabel(Field("/mie/g")), "g");
}

TEST(Inspector, EveryFieldHasAUnitOrIsDimensionless) {
  for (const core::FieldDescriptor& field : core::SceneFields()) {
    const std::string key(field.Key());
    if (key.ends_with("_km") || key.ends_with("_per_km")) {
      EXPECT_FALSE(field.unit.empty()) << field.pointer;
    }
    if (key.ends_with("_deg")) {
      EXPECT_EQ(field.unit, "deg") << field.pointer;
    }
  }
}

TEST(Inspector, CoefficientsAreColourTimesScaleAlbedosPlainColours) {
  EXPECT_TRUE(EditsAsColorScale(Field("/rayleigh/scattering_per_km")));
  EXPECT_TRUE(EditsAsColorScale(Field("/mie/absorption_per_km")));
  EXPECT_TRUE(EditsAsColorScale(Field("/ozone/absorption_per_km")));
  EXPECT_TRUE(EditsAsColorScale(Field("/sun/irradiance")));
  EXPECT_FALSE(EditsAsColorScale(Field("/planet/ground_albedo")));
}

TEST(Inspector, DisabledByAnotherField) {
  core::Scene scene;
  EXPECT_EQ(DisabledReason(Field("/mie/g"), scene), "");
  scene.atmosphere.mie.scattering_per_km = core::Rgb(0.0);
  EXPECT_NE(DisabledReason(Field("/mie/g"), scene), "");
  EXPECT_NE(DisabledReason(Field("/mie/phase"), scene), "");
  EXPECT_EQ(DisabledReason(Field("/mie/scale_height_km"), scene), "");  // absorption still uses it
  scene.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  EXPECT_NE(DisabledReason(Field("/mie/scale_height_km"), scene), "");
  EXPECT_EQ(DisabledReason(Field("/render/antialias"), scene), "");
  scene.terrain.enabled = false;
  EXPECT_NE(DisabledReason(Field("/terrain/seed"), scene), "");
  EXPECT_NE(DisabledReason(Field("/render/antialias"), scene), "");  // no silhouette without terrain
  EXPECT_EQ(DisabledReason(Field("/terrain/enabled"), scene), "");
  scene.sun.show_disk = false;
  EXPECT_NE(DisabledReason(Field("/sun/angular_radius_deg"), scene), "");
  scene.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  EXPECT_NE(DisabledReason(Field("/ozone/peak_altitude_km"), scene), "");
}

// Manual exposure ignores the compensation and the adaptation speed, auto exposure the EV; the raymarch
// the LUT scale: each greyed out where its mode ignores it.
TEST(Inspector, ExposureFieldsFollowTheMode) {
  core::Scene scene;
  EXPECT_EQ(DisabledReason(Field("/camera/exposure_ev"), scene), "");
  EXPECT_NE(DisabledReason(Field("/camera/exposure_compensation_ev"), scene), "");
  EXPECT_NE(DisabledReason(Field("/camera/adaptation_speed_per_s"), scene), "");
  scene.camera.exposure_mode = core::ExposureMode::kAuto;
  EXPECT_NE(DisabledReason(Field("/camera/exposure_ev"), scene).find("auto"), std::string::npos);
  EXPECT_EQ(DisabledReason(Field("/camera/exposure_compensation_ev"), scene), "");
  EXPECT_EQ(DisabledReason(Field("/camera/adaptation_speed_per_s"), scene), "");
  EXPECT_EQ(DisabledReason(Field("/render/lut_scale"), scene), "");
  scene.render.method = core::Method::kRaymarch;
  EXPECT_NE(DisabledReason(Field("/render/lut_scale"), scene), "");
}

// The LUT method ignores the light samples (issue 13): greyed out there, live with the raymarch.
TEST(Inspector, LightSamplesOnlyForTheRaymarch) {
  core::Scene scene;
  scene.render.method = core::Method::kLut;
  EXPECT_NE(DisabledReason(Field("/render/light_samples"), scene).find("LUT"), std::string::npos);
  EXPECT_EQ(DisabledReason(Field("/render/view_samples"), scene), "");
  scene.render.method = core::Method::kRaymarch;
  EXPECT_EQ(DisabledReason(Field("/render/light_samples"), scene), "");
}

// R goes back to the value the document was opened with; the default is a second, separate source.
TEST(Inspector, ResetFieldTakesTheValueOfItsSource) {
  core::Scene opened;
  opened.atmosphere.mie.g = 0.7;
  opened.sun.irradiance = core::Rgb(1.0, 0.5, 0.25);
  opened.render.method = core::Method::kRaymarch;
  core::Scene edited = opened;
  edited.atmosphere.mie.g = 0.2;
  edited.sun.irradiance = core::Rgb(3.0);
  edited.render.method = core::Method::kLut;
  edited.camera.fov_y_deg = 20.0;
  for (const char* pointer : {"/mie/g", "/sun/irradiance", "/render/method"})
    ResetField(Field(pointer), edited, opened);
  EXPECT_EQ(edited.atmosphere.mie.g, 0.7);
  EXPECT_EQ(edited.sun.irradiance, core::Rgb(1.0, 0.5, 0.25));
  EXPECT_EQ(edited.render.method, core::Method::kRaymarch);
  EXPECT_EQ(edited.camera.fov_y_deg, 20.0);  // other fields stay
  ResetField(Field("/mie/g"), edited, core::Scene{});
  EXPECT_EQ(edited.atmosphere.mie.g, core::Scene{}.atmosphere.mie.g);
}

class HeadlessImGui : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280.0f, 2000.0f);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int width = 0;
    int height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  }
  void TearDown() override { ImGui::DestroyContext(); }

  InspectorResult DrawFrame(core::Scene& scene, InspectorState& state) {
    ImGui::NewFrame();
    ImGui::SetNextWindowSize(ImVec2(430.0f, 1900.0f));
    ImGui::Begin("Inspector");
    const InspectorResult result = DrawInspector(scene, core::Scene{}, core::Scene{}, state);
    ImGui::End();
    ImGui::Render();
    return result;
  }
};

TEST_F(HeadlessImGui, DrawingEverySectionChangesNothingUntouched) {
  for (const presets::BuiltinPresetInfo& info : presets::ListBuiltinPresets()) {
    const presets::LoadResult loaded = presets::LoadBuiltinPreset(info.name);
    ASSERT_TRUE(loaded.Ok()) << info.name;
    core::Scene scene = loaded.preset->scene;
    InspectorState state;
    state.expand_all = true;
    for (int frame = 0; frame < 3; ++frame) {
      const InspectorResult result = DrawFrame(scene, state);
      EXPECT_FALSE(result.changed) << info.name << " frame " << frame << " " << result.merge_key;
      EXPECT_TRUE(result.messages.empty()) << info.name;
    }
    EXPECT_EQ(scene, loaded.preset->scene) << info.name;
    EXPECT_FALSE(state.expand_all);  // a one-frame request
  }
}

TEST_F(HeadlessImGui, ExtremeValuesDrawWithoutChangingEither) {
  core::Scene scene;
  scene.atmosphere.mie.scattering_per_km = core::Rgb(0.0);
  scene.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  scene.atmosphere.rayleigh.scattering_per_km = core::Rgb(100.0, 1e-9, 0.0);
  scene.atmosphere.planet.radius_km = 1e6;
  scene.atmosphere.mie.g = -0.999;
  scene.camera.position_km = {1e7, -1e7, 0.0};
  scene.render.view_samples = 1024;
  scene.terrain.seed = 4294967295u;
  const core::Scene before = scene;
  InspectorState state;
  state.expand_all = true;
  for (int frame = 0; frame < 2; ++frame) EXPECT_FALSE(DrawFrame(scene, state).changed);
  EXPECT_EQ(scene, before);
}

}  // namespace
}  // namespace sky::ui

namespace sky::ui {
namespace {

TEST_F(HeadlessImGui, RememberedSectionsOpenAndTheHeadersReportChanges) {
  core::Scene scene;
  InspectorState state;
  DrawFrame(scene, state);  // the defaults: Sun and Camera open
  EXPECT_EQ(state.open_sections, (std::set<std::string>{"sun", "camera"}));
  EXPECT_FALSE(state.sections_changed);
  state.open_sections = {"mie", "render"};  // as read from inspector.json
  state.apply_sections = true;
  DrawFrame(scene, state);
  EXPECT_FALSE(state.apply_sections);  // a one-frame request
  EXPECT_FALSE(state.sections_changed);
  for (int frame = 0; frame < 2; ++frame) DrawFrame(scene, state);
  EXPECT_EQ(state.open_sections, (std::set<std::string>{"mie", "render"}));  // the headers stay as applied
  state.expand_all = true;
  DrawFrame(scene, state);
  EXPECT_TRUE(state.sections_changed);  // the app writes them
  EXPECT_EQ(state.open_sections.size(), core::SceneSections().size());
}

}  // namespace
}  // namespace sky::ui
