#include "scene_set.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "errors.h"
#include "scene.h"

namespace ro {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

void only_keys(const std::string& file, const json& j, const std::string& where, const std::set<std::string>& allowed) {
  if (!j.is_object()) input_error(file, where + ": expected an object");
  for (const auto& [key, value] : j.items())
    if (!allowed.count(key)) input_error(file, (where.empty() ? "" : where + ".") + key + ": unknown key");
}

std::string resolve(const std::string& file, const json& j, const std::string& key) {
  if (!j.is_string()) input_error(file, key + ": expected a string (a file path)");
  std::string p = j.get<std::string>();
  for (const auto& [variable, value] : {std::pair{std::string("${assets}"), asset_dir()},
                                        std::pair{std::string("${shared}"), shared_asset_dir()}})
    if (p.rfind(variable, 0) == 0) p = value + p.substr(variable.size());
  fs::path path = p;
  if (path.is_relative()) path = fs::path(file).parent_path() / path;
  return path.lexically_normal().string();
}

std::vector<Mode> read_modes(const std::string& file, const json& j, const std::string& key) {
  if (!j.is_array() || j.empty()) input_error(file, key + ": expected a non-empty array of mode names");
  std::vector<Mode> modes;
  for (const json& m : j) {
    if (!m.is_string()) input_error(file, key + ": expected mode names");
    const std::string name = m.get<std::string>();
    if (name == "all") {
      for (int i = 0; i < MODE_COUNT; ++i) modes.push_back(Mode(i));
    } else if (const auto mode = parse_mode(name)) {
      modes.push_back(*mode);
    } else {
      input_error(file, key + ": unknown mode '" + name + "'");
    }
  }
  return modes;
}

std::vector<float> read_angles(const std::string& file, const json& j, const std::string& key) {
  if (!j.is_array() || j.empty()) input_error(file, key + ": expected a non-empty array of degrees");
  std::vector<float> angles;
  for (const json& a : j) {
    if (!a.is_number() || !std::isfinite(a.get<double>())) input_error(file, key + ": expected numbers");
    angles.push_back(a.get<float>());
  }
  return angles;
}

}  // namespace

Thresholds default_thresholds() {
  Thresholds t;
  t.per_class[int(DiffClass::coverage)].pixels = 0;
  t.per_class[int(DiffClass::visibility)].pixels = 0;
  t.per_class[int(DiffClass::shading_1lsb)].percent = 1.0;
  t.per_class[int(DiffClass::shading_more)].percent = 0.1;
  t.per_class[int(DiffClass::texel)].percent = 0.1;
  return t;
}

Thresholds strict_thresholds() {
  Thresholds t;
  for (int c = 1; c < DIFF_CLASS_COUNT; ++c) t.per_class[c].pixels = 0;
  return t;
}

DiffClass parse_class(const std::string& where, const std::string& name) {
  for (int c = 1; c < DIFF_CLASS_COUNT; ++c)
    if (name == DIFF_CLASS_NAMES[c]) return DiffClass(c);
  input_error(where, "unknown class '" + name + "' (coverage, visibility, shading_1lsb, shading_more, texel)");
}

Threshold parse_threshold(const std::string& where, const std::string& text) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(R"(([0-9]+(\.[0-9]*)?)(%?))")))
    input_error(where, "expected a pixel count such as 0 or a percentage such as 0.5%, got '" + text + "'");
  Threshold t;
  (m[3].length() ? t.percent : t.pixels) = std::stod(m[1]);
  return t;
}

SceneSet load_scene_set(const std::string& path) {
  std::ifstream in(path);
  if (!in) input_error(path, "cannot open scene-set file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    input_error(path, std::string("invalid JSON: ") + e.what());
  }
  only_keys(path, j, "", {"scenes", "modes", "angles", "size", "thresholds"});
  SceneSet set;
  set.path = path;
  set.thresholds = default_thresholds();
  const std::vector<Mode> modes = j.contains("modes") ? read_modes(path, j["modes"], "modes") : read_modes(path, json::array({"all"}), "modes");
  const std::vector<float> angles = j.contains("angles") ? read_angles(path, j["angles"], "angles") : std::vector<float>{0.0f};
  std::string size;
  if (j.contains("size")) {
    if (!j["size"].is_string()) input_error(path, "size: expected \"WIDTHxHEIGHT\"");
    size = j["size"].get<std::string>();
  }
  if (j.contains("thresholds")) {
    const json& t = j["thresholds"];
    if (!t.is_object()) input_error(path, "thresholds: expected an object of class: limit");
    for (const auto& [name, value] : t.items()) {
      const std::string key = "thresholds." + name;
      const DiffClass c = parse_class(path + ": " + key, name);
      if (!value.is_string() && !value.is_number()) input_error(path, key + ": expected a number or \"N%\"");
      set.thresholds.per_class[int(c)] =
          parse_threshold(path + ": " + key, value.is_string() ? value.get<std::string>() : value.dump());
    }
  }
  if (!j.contains("scenes") || !j["scenes"].is_array() || j["scenes"].empty())
    input_error(path, "scenes: expected a non-empty array");
  std::set<std::string> names;
  for (size_t i = 0; i < j["scenes"].size(); ++i) {
    const json& s = j["scenes"][i];
    const std::string where = "scenes[" + std::to_string(i) + "]";
    only_keys(path, s, where, {"name", "scene", "mesh", "texture", "size", "modes", "angles"});
    SceneSetEntry e;
    if (!s.contains("name") || !s["name"].is_string()) input_error(path, where + ".name: expected a string");
    e.name = s["name"].get<std::string>();
    if (!std::regex_match(e.name, std::regex("[A-Za-z0-9_.-]+")))
      input_error(path, where + ".name: use letters, digits, '_', '-' and '.' only (it names a folder)");
    if (!names.insert(e.name).second) input_error(path, where + ".name: '" + e.name + "' appears twice");
    if (s.contains("scene")) e.scene = resolve(path, s["scene"], where + ".scene");
    if (s.contains("mesh")) e.mesh = resolve(path, s["mesh"], where + ".mesh");
    if (s.contains("texture")) e.texture = resolve(path, s["texture"], where + ".texture");
    e.size = size;
    if (s.contains("size")) {
      if (!s["size"].is_string()) input_error(path, where + ".size: expected \"WIDTHxHEIGHT\"");
      e.size = s["size"].get<std::string>();
    }
    e.modes = s.contains("modes") ? read_modes(path, s["modes"], where + ".modes") : modes;
    e.angles = s.contains("angles") ? read_angles(path, s["angles"], where + ".angles") : angles;
    set.scenes.push_back(e);
  }
  return set;
}

}  // namespace ro
