#include "scene_set.h"

#include <cmath>
#include <set>

#include "errors.h"
#include "text_parse.h"
#include "json_reader.h"
#include "procedural_mesh.h"
#include "scene.h"

namespace ro {
namespace {

using nlohmann::json;

// A path whose ${assets} or ${shared} prefix names the project's or the shared assets folder;
// a procedural mesh's name (procedural:KIND:PARAMETERS) is not a path and stays as it is.
std::string resolve(const JsonReader& r, const json& j, const std::string& key) {
  std::string p = r.string(j, key, "a string (a file path)");
  if (is_procedural_mesh(p)) return p;
  for (const auto& [variable, value] : {std::pair{std::string("${assets}"), asset_dir()},
                                        std::pair{std::string("${shared}"), shared_asset_dir()}})
    if (p.rfind(variable, 0) == 0) p = value + p.substr(variable.size());
  return r.relative_to_file(p);
}

std::vector<Mode> read_modes(const JsonReader& r, const json& j, const std::string& key) {
  if (!j.is_array() || j.empty()) r.fail(key, "expected a non-empty array of mode names");
  std::vector<Mode> modes;
  for (const json& m : j) {
    if (!m.is_string()) r.fail(key, "expected mode names");
    const std::string name = m.get<std::string>();
    if (name == "all") {
      for (int i = 0; i < MODE_COUNT; ++i) modes.push_back(Mode(i));
    } else if (const auto mode = parse_mode(name)) {
      modes.push_back(*mode);
    } else {
      r.fail(key, "unknown mode '" + name + "'");
    }
  }
  return modes;
}

std::vector<float> read_angles(const JsonReader& r, const json& j, const std::string& key) {
  if (!j.is_array() || j.empty()) r.fail(key, "expected a non-empty array of degrees");
  std::vector<float> angles;
  for (const json& a : j) {
    if (!a.is_number() || !std::isfinite(a.get<double>())) r.fail(key, "expected numbers");
    angles.push_back(a.get<float>());
  }
  return angles;
}

// A WIDTHxHEIGHT string, checked now so a bad size fails before any case is rendered.
std::string read_size(const JsonReader& r, const json& j, const std::string& key) {
  const std::string size = r.string(j, key, "\"WIDTHxHEIGHT\"");
  int width = 0, height = 0;
  parse_size(r.file + ": " + key, size, width, height);
  return size;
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
  std::string names;
  for (int c = 1; c < DIFF_CLASS_COUNT; ++c) {
    if (name == DIFF_CLASS_NAMES[c]) return DiffClass(c);
    names += (c > 1 ? ", " : "") + std::string(DIFF_CLASS_NAMES[c]);
  }
  input_error(where, "unknown class '" + name + "' (" + names + ")");
}

Threshold parse_threshold(const std::string& where, const std::string& text) {
  // DIGITS, optionally "." and more digits, optionally "%"
  const bool percent = !text.empty() && text.back() == '%';
  const std::string number = text.substr(0, text.size() - (percent ? 1 : 0));
  const std::size_t dot = number.find('.');
  const std::string whole = number.substr(0, dot), fraction = dot == std::string::npos ? "" : number.substr(dot + 1);
  auto digits = [](const std::string& d) { return d.find_first_not_of("0123456789") == std::string::npos; };
  if (whole.empty() || !digits(whole) || !digits(fraction))
    input_error(where, "expected a pixel count such as 0 or a percentage such as 0.5%, got '" + text + "'");
  Threshold t;
  (percent ? t.percent : t.pixels) = std::stod(number);
  return t;
}

SceneSet load_scene_set(const std::string& path) {
  const json j = read_json_file(path, "scene-set file");
  const JsonReader r{path};
  r.only_keys(j, "", {"scenes", "modes", "angles", "size", "thresholds"});
  SceneSet set;
  set.path = path;
  set.thresholds = default_thresholds();
  const std::vector<Mode> modes = j.contains("modes") ? read_modes(r, j["modes"], "modes") : read_modes(r, json::array({"all"}), "modes");
  const std::vector<float> angles = j.contains("angles") ? read_angles(r, j["angles"], "angles") : std::vector<float>{0.0f};
  const std::string size = j.contains("size") ? read_size(r, j["size"], "size") : "";
  if (j.contains("thresholds")) {
    const json& t = j["thresholds"];
    if (!t.is_object()) r.fail("thresholds", "expected an object of class: limit");
    for (const auto& [name, value] : t.items()) {
      const std::string key = "thresholds." + name;
      const DiffClass c = parse_class(path + ": " + key, name);
      if (!value.is_string() && !value.is_number()) r.fail(key, "expected a number or \"N%\"");
      set.thresholds.per_class[int(c)] = set.limits.per_class[int(c)] =
          parse_threshold(path + ": " + key, value.is_string() ? value.get<std::string>() : value.dump());
    }
  }
  if (!j.contains("scenes") || !j["scenes"].is_array() || j["scenes"].empty())
    r.fail("scenes", "expected a non-empty array");
  std::set<std::string> names;
  for (size_t i = 0; i < j["scenes"].size(); ++i) {
    const json& s = j["scenes"][i];
    const std::string where = "scenes[" + std::to_string(i) + "]";
    r.only_keys(s, where, {"name", "comment", "scene", "mesh", "texture", "size", "modes", "angles"});
    SceneSetEntry e;
    if (!s.contains("name")) r.fail(where + ".name", "expected a string");
    e.name = r.string(s["name"], where + ".name", "a string");
    if (!letters_digits_or(e.name, "_.-"))
      r.fail(where + ".name", "use letters, digits, '_', '-' and '.' only (it names a folder)");
    if (!names.insert(e.name).second) r.fail(where + ".name", "'" + e.name + "' appears twice");
    if (s.contains("comment")) e.comment = r.string(s["comment"], where + ".comment", "a string");
    if (s.contains("scene")) e.scene = resolve(r, s["scene"], where + ".scene");
    if (s.contains("mesh")) e.mesh = resolve(r, s["mesh"], where + ".mesh");
    if (s.contains("texture")) e.texture = resolve(r, s["texture"], where + ".texture");
    e.size = s.contains("size") ? read_size(r, s["size"], where + ".size") : size;
    e.modes = s.contains("modes") ? read_modes(r, s["modes"], where + ".modes") : modes;
    e.angles = s.contains("angles") ? read_angles(r, s["angles"], where + ".angles") : angles;
    set.scenes.push_back(e);
  }
  return set;
}

}  // namespace ro
