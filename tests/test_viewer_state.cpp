// raster view's pure logic: keys -> state, the title and state line, the animation clock, and
// which scene each model means. The window itself is tested by tests/view/test_view.sh.
#include <gtest/gtest.h>

#include <cmath>

#include "view_animation.h"
#include "view_scenes.h"
#include "viewer_state.h"

namespace ro {
namespace {

TEST(ViewerKeys, LettersInEitherCaseAndEscMapToKeys) {
  EXPECT_EQ(key_for_char('w'), ViewKey::next_mode);
  EXPECT_EQ(key_for_char('W'), ViewKey::next_mode);
  EXPECT_EQ(key_for_char(27), ViewKey::quit);
  EXPECT_EQ(key_for_char('s'), ViewKey::save);
  // Unbound keys and values outside ASCII (GLFW's function keys) are ignored, not UB in toupper.
  EXPECT_FALSE(key_for_char('q'));
  EXPECT_FALSE(key_for_char(-1));
  EXPECT_FALSE(key_for_char(300));
}

// W walks DESIGN.md's order and wraps from multi-object back to wireframe.
TEST(ViewerKeys, WCyclesAllEightModesInOrderAndWraps) {
  ViewerState s;
  s.mode = Mode::wireframe;
  for (int i = 1; i <= MODE_COUNT; ++i) {
    EXPECT_TRUE(apply_key(s, ViewKey::next_mode).changed);
    EXPECT_EQ(mode_name(s.mode), MODE_NAMES[i % MODE_COUNT]);
  }
  EXPECT_EQ(s.mode, Mode::wireframe);
}

// The axis keys act only while R has the model rotating; pressing the current axis changes nothing.
TEST(ViewerKeys, AxisKeysOnlyWhileRotating) {
  ViewerState s;
  ASSERT_TRUE(s.rotating);
  EXPECT_TRUE(apply_key(s, ViewKey::axis_x).changed);
  EXPECT_EQ(s.axis, Axis::xy);
  EXPECT_TRUE(apply_key(s, ViewKey::axis_z).changed);
  EXPECT_EQ(s.axis, Axis::xyz);
  EXPECT_FALSE(apply_key(s, ViewKey::axis_z).changed);
  EXPECT_TRUE(apply_key(s, ViewKey::toggle_rotation).changed);
  EXPECT_FALSE(s.rotating);
  EXPECT_FALSE(apply_key(s, ViewKey::axis_y).changed);
  EXPECT_EQ(s.axis, Axis::xyz);
  apply_key(s, ViewKey::toggle_rotation);
  apply_key(s, ViewKey::axis_y);
  EXPECT_EQ(s.axis, Axis::y);
  EXPECT_EQ(axis_vector(Axis::xy), glm::vec3(1, 1, 0));
  EXPECT_EQ(axis_vector(Axis::xyz), glm::vec3(1, 1, 1));
  EXPECT_EQ(axis_vector(Axis::y), glm::vec3(0, 1, 0));
}

TEST(ViewerKeys, TogglesAndActions) {
  ViewerState s;
  apply_key(s, ViewKey::toggle_light);
  EXPECT_TRUE(s.light_rotating);
  apply_key(s, ViewKey::toggle_model);
  EXPECT_EQ(s.model, ViewModel::cube);
  apply_key(s, ViewKey::toggle_model);
  EXPECT_EQ(s.model, ViewModel::primary);
  apply_key(s, ViewKey::toggle_backend);
  EXPECT_EQ(s.backend, "gpu");
  apply_key(s, ViewKey::toggle_backend);
  EXPECT_EQ(s.backend, "vk-raster");
  apply_key(s, ViewKey::toggle_backend);
  EXPECT_EQ(s.backend, "cpu");
  apply_key(s, ViewKey::toggle_diff);
  EXPECT_TRUE(s.diff);
  EXPECT_EQ(key_for_char('p'), ViewKey::toggle_projection);
  EXPECT_TRUE(apply_key(s, ViewKey::toggle_projection).changed);
  EXPECT_TRUE(s.perspective);
  apply_key(s, ViewKey::toggle_projection);
  EXPECT_FALSE(s.perspective);
  // S and Esc are actions: they leave the state as it was.
  const ViewerState before = s;
  const KeyEffect save = apply_key(s, ViewKey::save);
  EXPECT_TRUE(save.save);
  EXPECT_FALSE(save.changed);
  EXPECT_TRUE(apply_key(s, ViewKey::quit).quit);
  EXPECT_EQ(s.mode, before.mode);
  EXPECT_EQ(s.diff, before.diff);
}

// The seed's order: model, vertices, triangles, culled; then mode, backend, ms; diff count last.
TEST(ViewerTitle, SeedOrderThenModeBackendMsAndDiff) {
  ViewerState s;
  s.mode = Mode::faceted;
  FrameFacts f;
  f.model = "ogre", f.vertices = 19985, f.triangles = 39856, f.culled = 11194, f.ms = 12.34;
  EXPECT_EQ(window_title(s, f), "ogre | 19985 vertices | 39856 triangles | 11194 culled | faceted | cpu | orthographic | 12.3 ms");
  s.backend = "gpu";
  f.diff_pixels = 0;
  s.perspective = true;
  EXPECT_EQ(window_title(s, f), "ogre | 19985 vertices | 39856 triangles | 11194 culled | faceted | gpu | perspective | 12.3 ms | diff: 0 px");
}

TEST(ViewerTitle, StateLineNamesEveryField) {
  ViewerState s;
  s.rotating = false, s.light_rotating = true, s.axis = Axis::xyz;
  FrameFacts f;
  f.model = "cube", f.width = 640, f.height = 360, f.ms = 1.5, f.angle_deg = 0.1f;
  // The angle with 9 significant digits: the float 0.1f back exactly, for `raster render --angle`.
  EXPECT_EQ(state_line(s, f), "state mode=texture-smooth backend=cpu model=cube rotating=0 axis=1,1,1 light=1 diff=0 projection=orthographic size=640x360 angle=0.100000001 ms=1.50");
  EXPECT_EQ(std::stof("0.100000001"), 0.1f);
  f.diff_pixels = 7;
  EXPECT_NE(state_line(s, f).find(" diff_px=7"), std::string::npos);
}

LoadedScene one_object(float angle, float speed, glm::vec3 axis) {
  LoadedScene base;
  LoadedObject o;
  o.desc.angle_deg = angle, o.desc.rotation_speed_deg_s = speed, o.desc.rotation_axis = axis;
  base.objects.push_back(o);
  return base;
}

// Angles follow elapsed seconds x speed, not frames: two half-second steps equal one second.
TEST(ViewerAnimation, AngleIsElapsedTimeTimesSpeed) {
  ViewerState s;
  AnimationClock a, b;
  a.advance(0.5, s), a.advance(0.5, s);
  b.advance(1.0, s);
  EXPECT_DOUBLE_EQ(a.spin_s, b.spin_s);
  const LoadedScene scene = animated_scene(one_object(10.0f, 30.0f, {0, 1, 0}), s, a, 320, 180);
  EXPECT_FLOAT_EQ(scene.objects[0].desc.angle_deg, 40.0f);
  EXPECT_EQ(scene.scene.width, 320);
  EXPECT_EQ(scene.scene.height, 180);
  // Paused (R), time does not count; a negative or NaN step is ignored.
  s.rotating = false;
  a.advance(5.0, s);
  a.advance(-1.0, s);
  a.advance(std::nan(""), s);
  EXPECT_DOUBLE_EQ(a.spin_s, 1.0);
  EXPECT_DOUBLE_EQ(a.light_s, 0.0);
}

// At the default speed an object is drawn at its own angle plus exactly the clock's angle, as
// `raster render --angle A` adds A (render_cpu: angle_deg + extra, in float): the frame a paused
// window shows is the one `raster render` draws at the state line's angle.
TEST(ViewerAnimation, DefaultSpeedAddsTheClocksAngleAsRenderDoes) {
  ViewerState s;
  AnimationClock c;
  c.advance(1.2345678, s);
  const float a = c.angle_deg();
  EXPECT_EQ(a, float(1.2345678 * 45.0));
  LoadedScene base = one_object(20.0f, 45.0f, {0, 1, 0});
  LoadedObject other = base.objects[0];
  other.id = 1, other.desc.angle_deg = 35.0f;
  base.objects.push_back(other);
  base.scene.light.position = {0.3f, -0.0f, 10.0f};
  const LoadedScene out = animated_scene(base, s, c, 100, 100);
  EXPECT_EQ(out.objects[0].desc.angle_deg, 20.0f + a);
  EXPECT_EQ(out.objects[1].desc.angle_deg, 35.0f + a);
  // The light, never turned, keeps its position bit for bit (its -0.0 too).
  EXPECT_TRUE(std::signbit(out.scene.light.position.y));
  EXPECT_EQ(out.scene.light.position, base.scene.light.position);
}

// Only the first object (the model) takes the axis keys' axis; the light turns about y.
TEST(ViewerAnimation, AxisOnFirstObjectAndLightAboutY) {
  ViewerState s;
  s.axis = Axis::xy;
  s.light_rotating = true;
  LoadedScene base = one_object(0.0f, 45.0f, {0, 1, 0});
  LoadedObject second = base.objects[0];
  second.id = 1, second.desc.rotation_axis = {0, 0, 1};
  base.objects.push_back(second);
  base.scene.light.position = {0.0f, 2.0f, 10.0f};
  AnimationClock c;
  c.advance(2.0, s);  // light: 90 degrees
  const LoadedScene out = animated_scene(base, s, c, 100, 100);
  EXPECT_EQ(out.objects[0].desc.rotation_axis, glm::vec3(1, 1, 0));
  EXPECT_EQ(out.objects[1].desc.rotation_axis, glm::vec3(0, 0, 1));
  EXPECT_NEAR(out.scene.light.position.x, 10.0f, 1e-5f);
  EXPECT_FLOAT_EQ(out.scene.light.position.y, 2.0f);
  EXPECT_NEAR(out.scene.light.position.z, 0.0f, 1e-5f);
  // A long session: the angle stays within one turn.
  c.advance(1e6, s);
  EXPECT_LT(std::fabs(animated_scene(base, s, c, 100, 100).objects[0].desc.angle_deg), 360.0f);
}

TEST(ViewerScenes, PrimaryIsMeshThenSharedOgreThenSceneOwn) {
  const std::string assets = RASTER_ASSET_DIR;
  // A shared folder without the ogre: the scene's own first object (no mesh override).
  SceneChoice c = view_scene_choice({}, Mode::faceted, ViewModel::primary, "/nonexistent", assets);
  EXPECT_EQ(c.mesh, "");
  // --mesh wins, with --texture.
  c = view_scene_choice({"", "a.obj", "a.png", "", {}}, Mode::faceted, ViewModel::primary, "/nonexistent", assets);
  EXPECT_EQ(c.mesh, "a.obj");
  EXPECT_EQ(c.texture, "a.png");
  // The cube replaces the first object in every mode, multi-object too.
  c = view_scene_choice({}, Mode::multi_object, ViewModel::cube, "/nonexistent", assets);
  EXPECT_EQ(c.mesh, assets + "/meshes/cube.obj");
}

}  // namespace
}  // namespace ro
