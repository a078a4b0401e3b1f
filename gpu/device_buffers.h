// The compute backend's storage buffers, one a binding of gpu_shared.h (BINDING_*), grown as
// frames need and kept between frames; nine of them also viewed as uniform texel buffers
// (VIEW_*); and the frame's colour, which may be the caller's framebuffer imported in place.
#pragma once
#include <array>
#include <cstring>
#include <vector>

#include "gpu_context.h"
#include "gpu_layout.h"
#include "host_import.h"
#include "mapped_buffer.h"

namespace ro::gpu {

class DescriptorLayout;

struct DeviceBuffers {
  explicit DeviceBuffers(const GpuContext& c) : context(&c) {}
  ~DeviceBuffers();
  DeviceBuffers(const DeviceBuffers&) = delete;
  DeviceBuffers& operator=(const DeviceBuffers&) = delete;

  const GpuContext* context;
  std::array<MappedBuffer, BINDING_COUNT> b;
  std::array<VkBufferView, VIEW_COUNT> views{};
  bool changed = true;  // a buffer was (re)created: rewrite the descriptor set
  // Depth keys [0, n) are all ones (as the fill leaves them): the resolve puts each key it reads
  // back, so after a whole frame of n pixels the next frame of at most n needs no fill. 0 for a
  // new buffer (its memory is whatever the driver gives, also beyond the last frame's pixels: a
  // buffer is at least 256 bytes) and while a frame is between its raster and its resolve.
  std::uint64_t depth_keys_cleared = 0;
  // The frame's colour: the caller's framebuffer imported for the frame (host_import.h), else
  // b[BINDING_COLOUR], copied out after the frame.
  HostImport colour_import;
  VkDeviceSize colour_bytes = 0;  // the imported range
  VkBuffer colour_buffer() const { return colour_import ? colour_import.buffer : b[BINDING_COLOUR].buffer; }
  VkDeviceSize colour_offset() const { return colour_import ? colour_import.offset : 0; }

  // Makes binding `i` hold at least `bytes`; a new buffer does not keep the old contents. Throws
  // DeviceError naming `what` beyond the device's storage or texel-buffer limits.
  void ensure(std::uint32_t i, VkDeviceSize bytes, const char* what);
  template <class T>
  void upload(std::uint32_t i, const std::vector<T>& data, const char* what) {
    ensure(i, data.size() * sizeof(T), what);
    if (!data.empty()) std::memcpy(b[i].mapped, data.data(), data.size() * sizeof(T));
  }
  template <class T>
  const T* view(std::uint32_t i) const { return static_cast<const T*>(b[i].mapped); }
  // Points the set at the buffers, where one changed since the last call.
  void write_descriptors(const DescriptorLayout& layout);

  // The descriptor types of the set: the storage buffers, then the views.
  static std::vector<VkDescriptorType> descriptor_types();
};

}  // namespace ro::gpu
