#include "frame_outputs.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>

#include "image_io.h"

namespace ro {

std::vector<std::uint8_t> depth_pfm(const Framebuffer& fb) {
  return encode_pfm(fb.width, fb.height, 1, fb.depth);
}

std::vector<std::uint8_t> id_pfm(const Framebuffer& fb, const std::vector<ObjectRange>& objects) {
  std::vector<float> values(fb.id.size() * 3, -1.0f);
  for (size_t i = 0; i < fb.id.size(); ++i) {
    const std::uint32_t g = fb.id[i];
    if (const ObjectRange* o = object_of(objects, g)) {
      values[3 * i] = float(o->object_id);
      values[3 * i + 1] = float(g - o->first);
      values[3 * i + 2] = fb.texel[i] == ID_NONE ? -1.0f : float(fb.texel[i]);
    }
  }
  return encode_pfm(fb.width, fb.height, 3, values);
}

FrameTimes frame_times(std::vector<double> ms) {
  FrameTimes t;
  t.count = int(ms.size());
  if (ms.empty()) return t;
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  t.median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  t.min = ms.front();
  return t;
}

std::string stats_json(const RenderStats& s, int width, int height, float angle_deg, const FrameTimes* times) {
  nlohmann::json j = {{"model", s.model},
                      {"vertices", s.vertices},
                      {"triangles", s.triangles},
                      {"culled", s.culled()},
                      {"culled_back_facing", s.culled_back_facing},
                      {"culled_degenerate", s.culled_degenerate},
                      {"culled_outside", s.culled_outside},
                      {"clipped_guard_band", s.clipped_guard_band},
                      {"clipped_near", s.clipped_near},
                      {"rejected_non_finite", s.rejected_non_finite},
                      {"mode", s.mode},
                      {"backend", s.backend},
                      {"ms", s.ms},
                      {"width", width},
                      {"height", height},
                      {"angle_deg", angle_deg}};
  if (times) {
    j["repeat"] = times->count;
    j["ms_median"] = times->median;
    j["ms_min"] = times->min;
  }
  nlohmann::json left_out = nlohmann::json::array();
  for (const LeftOut& l : s.left_out) left_out.push_back({{"item", l.item}, {"reason", l.reason}});
  j["left_out"] = left_out;
  if (!s.stage_ms.empty()) {
    nlohmann::json stages = nlohmann::json::object();
    for (const auto& [stage, ms] : s.stage_ms) stages[stage] = ms;
    j["gpu_stage_ms"] = stages;
  }
  return j.dump(2) + "\n";
}

std::string summary_line(const RenderStats& s, const FrameTimes* times) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "%s: %zu vertices, %zu triangles, %zu culled | %s | %s | %.2f ms",
                s.model.c_str(), s.vertices, s.triangles, s.culled(), s.mode.c_str(), s.backend.c_str(), s.ms);
  std::string line = buffer;
  if (times) {
    std::snprintf(buffer, sizeof buffer, " | %.2f ms median, %.2f ms min of %d", times->median, times->min, times->count);
    line += buffer;
  }
  return line;
}

}  // namespace ro
