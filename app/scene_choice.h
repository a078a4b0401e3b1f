// Which scene a command draws for a mode, with the command-line overrides applied; shared by
// render and compare so both pick scenes by the same rules (docs/decisions.md, Modes).
#pragma once
#include <map>
#include <optional>
#include <string>
#include <tuple>

#include "mode.h"
#include "scene.h"

namespace ro {

struct SceneChoice {
  std::string scene;    // scene file, "" for the default
  std::string mesh;     // replaces the first object's mesh
  std::string texture;  // replaces the first object's texture
  std::string size;     // WIDTHxHEIGHT
  std::string projection;       // --projection: "", "orthographic" or "perspective"
  std::optional<float> fovy_deg;  // --fovy (perspective)
};

// --scene, else the bundled two-object scene for multi-object and the default scene for the
// other modes; then the overrides.
Scene choose_scene(Mode mode, const SceneChoice& choice);

// Loads meshes and textures, printing notes about what a mesh lacks to stderr. A mesh given by
// --mesh with UVs but no texture anywhere gets the default checker.
LoadedScene load_chosen_scene(const Scene& scene, const SceneChoice& choice);

// choose_scene + load_chosen_scene, each distinct scene loaded once: a run over several modes
// reads every scene file, mesh and texture once (and prints its notes once).
class SceneCache {
 public:
  const LoadedScene& get(Mode mode, const SceneChoice& choice);

 private:
  // The choice, and whether the mode draws the bundled multi-object scene (choose_scene's rule).
  using Key = std::tuple<std::string, std::string, std::string, std::string, bool, std::string, float>;
  std::map<Key, LoadedScene> cache_;
};

}  // namespace ro
