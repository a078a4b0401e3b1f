// The GLFW window of `raster view` (GLFW_NO_API: Vulkan presents into it), its keys as ViewKeys
// and the Vulkan surface factory for gpu::Presenter. Owns glfwInit/glfwTerminate.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "present_device.h"
#include "viewer_state.h"

struct GLFWwindow;

namespace ro {

// No window can be opened here (no display, no window system, or GLFW finds no Vulkan loader).
struct NoDisplay : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ViewWindow {
 public:
  ViewWindow(int width, int height, const std::string& title);  // throws NoDisplay
  ~ViewWindow();
  ViewWindow(const ViewWindow&) = delete;
  ViewWindow& operator=(const ViewWindow&) = delete;

  // The instance extensions the window system needs (VK_KHR_surface and its platform's).
  std::vector<std::string> vulkan_extensions() const;
  gpu::SurfaceFactory surface_factory() const;

  void poll();                          // handles pending events (keys, resize, close)
  void wait(double seconds);            // sleeps until an event or the timeout (minimised window)
  std::vector<ViewKey> take_keys();     // the keys pressed since the last call, in order
  bool close_requested() const;         // the window manager's close button
  void framebuffer_size(int& width, int& height) const;
  void set_title(const std::string& title);

 private:
  static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);
  GLFWwindow* window_ = nullptr;
  std::vector<ViewKey> keys_;
  std::string title_;
};

}  // namespace ro
