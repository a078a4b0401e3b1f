// The eight rendering modes of DESIGN.md, in its order (the window's W key cycles them).
#pragma once
#include <array>
#include <optional>
#include <string_view>

namespace ro {

enum class Mode {
  wireframe = 0,
  depth = 1,
  faceted = 2,
  smooth = 3,
  texture = 4,
  texture_faceted = 5,
  texture_smooth = 6,
  multi_object = 7,
};

inline constexpr int MODE_COUNT = 8;
inline constexpr std::array<std::string_view, MODE_COUNT> MODE_NAMES = {
    "wireframe", "depth",           "faceted",        "smooth",
    "texture",   "texture-faceted", "texture-smooth", "multi-object"};

inline std::string_view mode_name(Mode m) { return MODE_NAMES[static_cast<int>(m)]; }

inline std::optional<Mode> parse_mode(std::string_view name) {
  for (int i = 0; i < MODE_COUNT; ++i)
    if (MODE_NAMES[i] == name) return static_cast<Mode>(i);
  return std::nullopt;
}

inline bool mode_uses_texture(Mode m) {
  return m == Mode::texture || m == Mode::texture_faceted || m == Mode::texture_smooth ||
         m == Mode::multi_object;
}

}  // namespace ro
