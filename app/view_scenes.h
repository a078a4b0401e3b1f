// Which scene `raster view` draws for a mode and model (M), loaded once and kept: switching mode
// or model again costs nothing. docs/view.md gives the rules.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "scene_choice.h"
#include "viewer_state.h"

namespace ro {

struct ViewSources {
  std::string scene, mesh, texture;  // --scene, --mesh, --texture ("" when not given)
  std::string projection;            // --projection
  std::optional<float> fovy_deg;     // --fovy
};

// The primary model: --mesh; else, without --scene and outside multi-object mode, the shared
// ogre (with its texture) when `shared_dir` has it; else the scene's own first object. The cube:
// `asset_dir`/meshes/cube.obj in place of the first object (with --texture, else the checker).
SceneChoice view_scene_choice(const ViewSources& sources, Mode mode, ViewModel model, const std::string& shared_dir,
                              const std::string& asset_dir);

class ViewScenes {
 public:
  explicit ViewScenes(ViewSources sources) : sources_(std::move(sources)) {}
  // Throws InputError for a bad file (at start-up, the first call checks the options).
  const LoadedScene& get(Mode mode, ViewModel model);

 private:
  ViewSources sources_;
  std::map<std::pair<bool, ViewModel>, LoadedScene> cache_;  // (multi-object?, model)
};

}  // namespace ro
