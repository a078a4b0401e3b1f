// The project's raw .tex textures (scene/texture.cpp): any input loads or raises InputError.
#include "errors.h"
#include "fuzz_input.h"
#include "texture.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ro::load_texture(ro::fuzz::input_file(data, size, "input.tex"));
  } catch (const ro::InputError&) {
  }
  return 0;
}
