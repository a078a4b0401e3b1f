// Keeps the Vulkan driver and layers loaded until the process exits.
//
// The Vulkan loader dlclose()s the driver (ICD) and the layers in vkDestroyInstance. Memory a
// driver still holds then (Mesa 22.3's lavapipe keeps 128 bytes from a realloc) is referenced
// only from the driver's own globals, which are unmapped with it, so LeakSanitizer at exit
// reports it as a direct leak in "<unknown module>": a leak it can neither attribute nor
// suppress. With every module that is loaded once the instance (or device) exists marked
// RTLD_NODELETE, the driver's globals stay mapped: what they reference is reachable, and what
// a driver really leaks is reported with its module's name, which a suppression can match
// (__lsan_default_suppressions in keep_drivers_loaded.cpp; docs/decisions.md, "Leak checking
// with a Vulkan driver").
#pragma once

namespace ro::gpu {

// Marks every shared object now in the process RTLD_NODELETE (dlopen with RTLD_NOLOAD). Cheap
// (one dlopen per loaded module, no loading); safe to call more than once.
void keep_drivers_loaded();

}  // namespace ro::gpu
