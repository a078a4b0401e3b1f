// Scene-set files (compare/scene_set.cpp, JSON): any input parses or raises InputError.
#include "errors.h"
#include "fuzz_input.h"
#include "scene_set.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ro::load_scene_set(ro::fuzz::input_file(data, size, "input.json"));
  } catch (const ro::InputError&) {
  }
  return 0;
}
