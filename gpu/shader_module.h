// Compiled SPIR-V, for the compute backend and vk-raster alike: RASTER_SPIRV_DIR from the
// environment, else the installed copy (install_dirs.h), else the build tree's.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ro::gpu {

// The words of NAME.spv. Throws DeviceError naming the file when it is missing or not SPIR-V.
std::vector<std::uint32_t> read_spirv(const std::string& name);

// A shader module of NAME.spv on `device`. Throws DeviceError.
VkShaderModule create_shader_module(VkDevice device, const std::string& name);

}  // namespace ro::gpu
