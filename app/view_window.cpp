#include "view_window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

namespace ro {
namespace {

std::string glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

}  // namespace

ViewWindow::ViewWindow(int width, int height, const std::string& title) {
  if (!glfwInit()) throw NoDisplay("cannot open a window: " + glfw_error() + " (is DISPLAY set?)");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw NoDisplay("the window system offers no Vulkan surface (GLFW found no Vulkan loader or no surface extensions)");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // Vulkan presents; no OpenGL context
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = glfw_error();
    glfwTerminate();
    throw NoDisplay("cannot create a window: " + why);
  }
  title_ = title;
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, &ViewWindow::on_key);
}

ViewWindow::~ViewWindow() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<std::string> ViewWindow::vulkan_extensions() const {
  std::uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  if (!names) throw NoDisplay("no Vulkan driver offers the window-surface extensions (no driver installed? Debian: mesa-vulkan-drivers)");
  return std::vector<std::string>(names, names + n);
}

gpu::SurfaceFactory ViewWindow::surface_factory() const {
  GLFWwindow* w = window_;
  return [w](VkInstance instance, VkSurfaceKHR* surface) { return glfwCreateWindowSurface(instance, w, nullptr, surface); };
}

void ViewWindow::on_key(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;  // no auto-repeat: one press, one step
  auto* self = static_cast<ViewWindow*>(glfwGetWindowUserPointer(window));
  // GLFW_KEY_A..Z are the ASCII capitals; Esc maps to 27.
  const int c = key == GLFW_KEY_ESCAPE ? 27 : (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) ? key : -1;
  if (const auto k = key_for_char(c)) self->keys_.push_back(*k);
}

void ViewWindow::poll() { glfwPollEvents(); }
void ViewWindow::wait(double seconds) { glfwWaitEventsTimeout(seconds); }

std::vector<ViewKey> ViewWindow::take_keys() {
  std::vector<ViewKey> keys;
  keys.swap(keys_);
  return keys;
}

bool ViewWindow::close_requested() const { return glfwWindowShouldClose(window_); }

void ViewWindow::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

void ViewWindow::set_title(const std::string& title) {
  if (title == title_) return;
  glfwSetWindowTitle(window_, title.c_str());
  title_ = title;
}

}  // namespace ro
