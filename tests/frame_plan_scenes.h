// The scenes the leave-out sweeps render with and without the frame plan: every bundled scene,
// the cube, every stiff case and the shared meshes (docs/numerics.md, "Leaving out").
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "scene.h"
#include "test_support.h"

namespace ro::test {

struct PlanCase {
  std::string name;
  Scene scene;
};

inline std::vector<PlanCase> plan_cases(bool with_shared = true) {
  std::vector<PlanCase> cases;
  cases.push_back({"default", default_scene()});
  cases.back().scene.width = 320, cases.back().scene.height = 180;
  cases.push_back({"multi_object", load_scene_file(multi_object_scene_path())});
  cases.back().scene.width = 320, cases.back().scene.height = 180;
  cases.push_back({"cube", one_object_scene(asset("meshes/cube.obj"), asset("textures/checker.tex"))});
  // Two overlapping cubes, one textured: two single-cover objects (split tiles, gpu_renderer.cpp),
  // each alone in some tiles and both in others.
  cases.push_back({"two cubes", one_object_scene(asset("meshes/cube.obj"), asset("textures/checker.tex"))});
  {
    Scene& s = cases.back().scene;
    ObjectDesc& first = s.objects[0];
    first.scale = glm::vec3(1.1f), first.translation = {-0.5f, 0.0f, 0.0f};
    first.rotation_axis = {1.0f, 1.0f, 0.0f}, first.angle_deg = 25.0f;
    ObjectDesc second = first;
    second.texture = "", second.diffuse = {0.9f, 0.6f, 0.3f};
    second.translation = {0.6f, 0.2f, -0.5f}, second.angle_deg = -40.0f, second.draw_order = 1;
    s.objects.push_back(second);
  }
  // Two small cubes overlapping, their triangles' boxes (17 to 32 pixels, walked whole) straddling
  // tiles of one cube and of both: split tiles' raster chooses pixel by pixel.
  cases.push_back({"two small cubes", cases[cases.size() - 1].scene});
  {
    Scene& s = cases.back().scene;
    for (ObjectDesc& o : s.objects) o.scale = glm::vec3(0.3f);
    s.objects[0].translation = {-0.25f, 0.05f, 0.0f};
    s.objects[1].translation = {0.2f, -0.1f, -0.3f};
  }
  // Widths that are not a multiple of 16 (partial tiles) and not of 4 (the gpu's resolve then
  // takes one pixel an invocation).
  cases.push_back({"default 324x183", default_scene()});
  cases.back().scene.width = 324, cases.back().scene.height = 183;
  cases.push_back({"default 322x181", default_scene()});
  cases.back().scene.width = 322, cases.back().scene.height = 181;
  for (const auto& entry : std::filesystem::directory_iterator(asset("scenes/stiff")))
    if (entry.path().extension() == ".json") cases.push_back({"stiff/" + entry.path().stem().string(), load_scene_file(entry.path().string())});
  if (with_shared)
    for (const char* mesh : {"spot.obj", "ogre.obj", "blub.obj", "nefertiti.obj", "table_long_decorated_C.obj"})
      cases.push_back({mesh, one_object_scene(shared_asset("meshes/" + std::string(mesh)))});
  return cases;
}

// The cases of the bit-for-bit sweeps: all of plan_cases(); under the sanitizers (SANITIZED,
// test_support.h) the bundled scenes and every third stiff case but the million triangles,
// without the shared meshes (the release build sweeps them all; the agreement tests draw the
// shared meshes under ASan too, StiffMillion and the stiff compare the million triangles).
inline std::vector<PlanCase> sweep_cases() {
  std::vector<PlanCase> all = plan_cases(!SANITIZED);
  if (!SANITIZED) return all;
  std::vector<PlanCase> part;
  int stiff = 0;
  for (PlanCase& c : all) {
    if (c.name == "stiff/million") continue;
    if (c.name.rfind("stiff/", 0) != 0 || stiff++ % 3 == 0) part.push_back(std::move(c));
  }
  return part;
}

}  // namespace ro::test
