// PNG reading, both ways the project does it: as a texture (stb_image, scene/texture.cpp) and
// as a render to compare (scene/image_io.cpp). Any input loads or raises InputError.
#include "errors.h"
#include "fuzz_input.h"
#include "image_io.h"
#include "texture.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ro::fuzz::input_file(data, size, "input.png");
  try {
    ro::load_texture(path);
  } catch (const ro::InputError&) {
  }
  try {
    ro::read_png(path);
  } catch (const ro::InputError&) {
  }
  return 0;
}
