#include "vk_check.h"

namespace ro::gpu {

const char* vk_result_name(VkResult r) {
  switch (r) {
#define RO_CASE(x) case x: return #x;
    RO_CASE(VK_SUCCESS)
    RO_CASE(VK_NOT_READY)
    RO_CASE(VK_TIMEOUT)
    RO_CASE(VK_EVENT_SET)
    RO_CASE(VK_EVENT_RESET)
    RO_CASE(VK_INCOMPLETE)
    RO_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    RO_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    RO_CASE(VK_ERROR_INITIALIZATION_FAILED)
    RO_CASE(VK_ERROR_DEVICE_LOST)
    RO_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    RO_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    RO_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    RO_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    RO_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    RO_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    RO_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    RO_CASE(VK_ERROR_FRAGMENTED_POOL)
    RO_CASE(VK_ERROR_UNKNOWN)
    RO_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    RO_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    RO_CASE(VK_ERROR_FRAGMENTATION)
    RO_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    RO_CASE(VK_SUBOPTIMAL_KHR)
    RO_CASE(VK_ERROR_OUT_OF_DATE_KHR)
    RO_CASE(VK_ERROR_SURFACE_LOST_KHR)
    RO_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
#undef RO_CASE
    default: return "VK_RESULT_UNKNOWN";
  }
}

void vk_fail(const char* file, int line, const char* call, VkResult r) {
  throw DeviceError(std::string(file) + ":" + std::to_string(line) + ": " + call + " failed: " +
                    vk_result_name(r) + " (" + std::to_string(int(r)) + ")");
}

}  // namespace ro::gpu
