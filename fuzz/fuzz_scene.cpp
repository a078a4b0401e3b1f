// Scene files (scene/scene_file.cpp, JSON): any input parses or raises InputError. The meshes
// and textures it names are not loaded (fuzz_obj, fuzz_tex and fuzz_png cover those).
#include "errors.h"
#include "fuzz_input.h"
#include "scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ro::load_scene_file(ro::fuzz::input_file(data, size, "input.json"));
  } catch (const ro::InputError&) {
  }
  return 0;
}
