#include "shader_module.h"

#include <cstdlib>
#include <fstream>

#include "install_dirs.h"
#include "vk_check.h"

namespace ro::gpu {
namespace {

std::string spirv_dir() {
  if (const char* env = std::getenv("RASTER_SPIRV_DIR")) return env;
  if (std::string installed = installed_data_dir("spirv"); !installed.empty()) return installed;
  return RASTER_SPIRV_DIR;
}

}  // namespace

std::vector<std::uint32_t> read_spirv(const std::string& name) {
  const std::string path = spirv_dir() + "/" + name + ".spv";
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw DeviceError("cannot open compiled shader " + path + " (build the raster_shaders target, or set RASTER_SPIRV_DIR)");
  const std::streamsize size = in.tellg();
  if (size <= 0 || size % 4) throw DeviceError(path + ": not a SPIR-V module");
  std::vector<std::uint32_t> words(std::size_t(size) / 4);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(words.data()), size);
  return words;
}

VkShaderModule create_shader_module(VkDevice device, const std::string& name) {
  const std::vector<std::uint32_t> code = read_spirv(name);
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = code.size() * 4;
  info.pCode = code.data();
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  return module;
}

}  // namespace ro::gpu
