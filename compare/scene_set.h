// Scene sets: which scenes, modes, angles and sizes a compare run covers, and its thresholds
// (docs/compare.md gives the format).
#pragma once
#include <string>
#include <vector>

#include "mode.h"
#include "report.h"

namespace ro {

struct SceneSetEntry {
  std::string name;
  std::string comment;               // what the case stresses (JSON has no comments); not used otherwise
  std::string scene, mesh, texture;  // as raster render's --scene, --mesh, --texture; all "" = default scene
  std::string size;                  // WIDTHxHEIGHT, "" = the scene's
  std::vector<Mode> modes;
  std::vector<float> angles;
};

struct SceneSet {
  std::string path;  // "" for the built-in default
  std::vector<SceneSetEntry> scenes;
  Thresholds thresholds;  // the defaults, with the file's own limits in place
  Thresholds limits;      // the file's own limits alone (verdicts apply these on top)
};

// The defaults: coverage and visibility 0 pixels, shading by 1 LSB on at most 1 % of the
// pixels, larger shading and texel differences on at most 0.1 %.
Thresholds default_thresholds();
// Every class 0 pixels (--strict).
Thresholds strict_thresholds();

// "12" (pixels) or "0.5%" (of the frame); `where` names the option or key in errors.
Threshold parse_threshold(const std::string& where, const std::string& text);
// Index of a class name (coverage, visibility, shading_1lsb, shading_more, texel); throws InputError.
DiffClass parse_class(const std::string& where, const std::string& name);

// Reads a scene-set file; ${assets} and ${shared} in paths are the project's and the shared
// assets folders, other relative paths are relative to the file.
SceneSet load_scene_set(const std::string& path);

}  // namespace ro
