// Which scene a command draws for a mode, with the command-line overrides applied; shared by
// render and compare so both pick scenes by the same rules (docs/decisions.md, Modes).
#pragma once
#include <string>

#include "mode.h"
#include "scene.h"

namespace ro {

struct SceneChoice {
  std::string scene;    // scene file, "" for the default
  std::string mesh;     // replaces the first object's mesh
  std::string texture;  // replaces the first object's texture
  std::string size;     // WIDTHxHEIGHT
};

// --scene, else the bundled two-object scene for multi-object and the default scene for the
// other modes; then the overrides.
Scene choose_scene(Mode mode, const SceneChoice& choice);

// Loads meshes and textures, printing notes about what a mesh lacks to stderr. A mesh given by
// --mesh with UVs but no texture anywhere gets the default checker.
LoadedScene load_chosen_scene(const Scene& scene, const SceneChoice& choice);

}  // namespace ro
