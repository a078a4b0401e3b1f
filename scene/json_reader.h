// Strict reading of the project's JSON files (scene files, scene sets): an unknown key or a
// wrong type is an error naming the file and the key's path, since a misspelt key silently
// falling back to a default is the worse failure.
#pragma once
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <glm/vec3.hpp>

#include "errors.h"

namespace ro {

// Parses `path`; `what` names the kind of file in the error ("scene file").
inline nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) input_error(path, "cannot open " + what);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double such as 5e6096 (found by fuzz_scene).
    input_error(path, std::string("invalid JSON: ") + e.what());
  }
}

struct JsonReader {
  using json = nlohmann::json;
  std::string file;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    input_error(file, key + ": " + problem);
  }

  void only_keys(const json& j, const std::string& where, const std::set<std::string>& allowed) const {
    if (!j.is_object()) fail(where.empty() ? "top level" : where, "expected an object");
    for (const auto& [key, value] : j.items())
      if (!allowed.count(key)) fail(where.empty() ? key : where + "." + key, "unknown key");
  }

  float number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, "expected a number");
    double v = j.get<double>();
    if (!std::isfinite(float(v))) fail(key, "not a finite float");
    return float(v);
  }

  int integer(const json& j, const std::string& key) const {
    if (!j.is_number_integer()) fail(key, "expected an integer");
    // From 2^63 up nlohmann stores the value unsigned, and get<long long> would wrap it negative.
    if (j.is_number_unsigned() && j.get<unsigned long long>() > 1000000000ULL) fail(key, "out of range");
    long long v = j.get<long long>();
    if (v < -1000000000LL || v > 1000000000LL) fail(key, "out of range");
    return int(v);
  }

  glm::vec3 vec3(const json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 3) fail(key, "expected an array of 3 numbers");
    return {number(j[0], key + "[0]"), number(j[1], key + "[1]"), number(j[2], key + "[2]")};
  }

  // `expected` describes the string in the error: "a file path", "\"WIDTHxHEIGHT\"".
  std::string string(const json& j, const std::string& key, const std::string& expected) const {
    if (!j.is_string()) fail(key, "expected " + expected);
    return j.get<std::string>();
  }

  // A relative path is relative to the file being read.
  std::string relative_to_file(const std::string& p) const {
    std::filesystem::path path = p;
    if (path.is_relative()) path = std::filesystem::path(file).parent_path() / path;
    return path.lexically_normal().string();
  }

  std::string path(const json& j, const std::string& key) const {
    return relative_to_file(string(j, key, "a string (a file path)"));
  }
};

}  // namespace ro
