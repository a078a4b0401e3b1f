#include "headless_device.h"

#include "instance.h"

namespace ro::gpu {

std::uint32_t first_queue_family(VkPhysicalDevice d, VkQueueFlags flags, std::uint32_t* timestamp_bits) {
  std::uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(d, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(d, &n, families.data());
  for (std::uint32_t i = 0; i < n; ++i)
    if ((families[i].queueFlags & flags) == flags) {
      if (timestamp_bits) *timestamp_bits = families[i].timestampValidBits;
      return i;
    }
  return UINT32_MAX;
}

HeadlessDevice::HeadlessDevice(const char* application, int device_index, bool validation, const std::string& purpose,
                               VkQueueFlags queue_flags, const std::function<std::string(VkPhysicalDevice)>& unsuitable) {
  instance_ = create_instance(application, VK_API_VERSION_1_2, {}, validation);
  try {
    if (validation) messenger_ = std::make_unique<ValidationMessenger>(instance_, "");
    physical_ = choose_physical_device(instance_, device_index, purpose, unsuitable);
    vkGetPhysicalDeviceProperties(physical_, &properties_);
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
    queue_family_ = first_queue_family(physical_, queue_flags, &timestamp_bits_);
  } catch (...) {
    release();
    throw;
  }
}

HeadlessDevice::~HeadlessDevice() { release(); }

void HeadlessDevice::create_logical_device(const std::vector<const char*>& extensions, const void* features) {
  device_ = create_device(physical_, queue_family_, extensions, features);
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
}

void HeadlessDevice::throw_on_validation_messages() const {
  if (const std::size_t n = validation_messages())
    throw DeviceError(std::to_string(n) + " Vulkan validation message(s); the first: " + first_validation_message());
}

void HeadlessDevice::release() {
  if (device_) vkDestroyDevice(device_, nullptr);
  device_ = VK_NULL_HANDLE;
  messenger_.reset();  // before its instance
  if (instance_) vkDestroyInstance(instance_, nullptr);
  instance_ = VK_NULL_HANDLE;
}

}  // namespace ro::gpu
