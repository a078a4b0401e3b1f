// The OBJ loader (scene/obj_loader.cpp, tinyobjloader underneath): any input loads or raises
// InputError.
#include "errors.h"
#include "fuzz_input.h"
#include "mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ro::load_obj(ro::fuzz::input_file(data, size, "input.obj"));
  } catch (const ro::InputError&) {
  }
  return 0;
}
