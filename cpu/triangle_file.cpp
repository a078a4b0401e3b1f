#include "triangle_file.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "image_io.h"
#include "raster_shared.h"
#include "triangle_setup.h"
#include "vertex_stage.h"

namespace ro {
namespace {

// One record, as docs/external.md lays it out (little-endian on every target this builds for).
struct Record {
  float window[9];
  std::int32_t snapped[6];
  float colour[9];
  float uv[6];
  float face_colour[3];
  std::uint32_t object, triangle, setup;
};
static_assert(sizeof(Record) == 144 && offsetof(Record, snapped) == 36 && offsetof(Record, colour) == 60 &&
              offsetof(Record, uv) == 96 && offsetof(Record, face_colour) == 120 && offsetof(Record, object) == 132);

constexpr std::uint32_t CLIPPED_BIT = 256;

// The contract's setup decision for a triangle (renderer.cpp's order: clip first where a vertex
// is beyond the band); fills the snapped vertices where it did not clip.
std::uint32_t setup_of(const glm::vec3 w[3], int width, int height, Record& rec) {
  TriangleSetup t;
  Cull cull = setup_triangle(w[0], w[1], w[2], width, height, t);
  std::uint32_t clipped = 0;
  if (cull == Cull::clip) {
    ClippedSetup c;
    cull = setup_clipped(w[0], w[1], w[2], width, height, c);
    clipped = CLIPPED_BIT;
  } else if (cull != Cull::non_finite) {
    for (int k = 0; k < 3; ++k) rec.snapped[2 * k] = std::int32_t(snap(w[k].x)), rec.snapped[2 * k + 1] = std::int32_t(snap(w[k].y));
  }
  return std::uint32_t(cull) | clipped;
}

nlohmann::json rgb(glm::vec3 c) { return nlohmann::json::array({c.x, c.y, c.z}); }

}  // namespace

OutputFiles triangle_files(const LoadedScene& loaded, Mode mode, float angle_deg, const std::string& header_path) {
  namespace fs = std::filesystem;
  const Scene& scene = loaded.scene;
  const fs::path header = fs::absolute(header_path).lexically_normal();
  const fs::path data = fs::path(header).replace_extension(".bin");
  OutputFiles files;
  std::vector<std::uint8_t> bytes;
  nlohmann::json objects = nlohmann::json::array();
  const FrameTransforms frame = frame_transforms(scene);
  std::uint32_t first = 0;
  for (const LoadedObject& o : loaded.objects) {
    const Mesh& mesh = *o.mesh;
    const ObjectTransforms t = object_transforms(o.desc, angle_deg, frame, scene.light);
    const std::vector<WindowVertex> v = run_vertex_stage(mesh, t, o.desc.diffuse, scene.light);
    nlohmann::json object = {{"id", o.id}, {"mesh", o.desc.mesh.rfind("procedural:", 0) == 0 ? o.desc.mesh : fs::absolute(o.desc.mesh).lexically_normal().string()}, {"first_triangle", first},
                             {"triangle_count", mesh.triangles.size()}, {"diffuse", rgb(o.desc.diffuse)},
                             {"wire_rgba8", pack_rgb(o.desc.diffuse)}, {"texture", nullptr}};
    if (o.texture && mesh.has_uvs) {  // else texture modes use white texels
      const Texture& tex = *o.texture;
      std::vector<std::uint32_t> rgba(std::size_t(tex.width) * std::size_t(tex.height));  // bottom row first, as encode_png reads
      for (std::size_t i = 0; i < rgba.size(); ++i)
        rgba[i] = std::uint32_t(tex.rgb[3 * i]) | std::uint32_t(tex.rgb[3 * i + 1]) << 8 | std::uint32_t(tex.rgb[3 * i + 2]) << 16 | 0xff000000u;
      const fs::path png = header.parent_path() / ("texture-" + std::to_string(o.id) + ".png");
      files.emplace_back(png.string(), encode_png(tex.width, tex.height, rgba));
      object["texture"] = {{"png", png.string()}, {"width", tex.width}, {"height", tex.height}};
    }
    objects.push_back(object);
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
      const glm::uvec3 tri = mesh.triangles[k];
      const WindowVertex* c[3] = {&v[tri.x], &v[tri.y], &v[tri.z]};
      Record rec{};
      glm::vec3 w[3];
      for (int i = 0; i < 3; ++i) {
        w[i] = c[i]->window;
        for (int a = 0; a < 3; ++a) rec.window[3 * i + a] = c[i]->window[a], rec.colour[3 * i + a] = c[i]->colour[a];
        rec.uv[2 * i] = c[i]->uv.x, rec.uv[2 * i + 1] = c[i]->uv.y;
      }
      const glm::vec3 face = faceted_lambert(t.to_light_frame, t.light_position, o.desc.diffuse, scene.light.intensity,
                                             mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]);
      for (int a = 0; a < 3; ++a) rec.face_colour[a] = face[a];
      rec.object = std::uint32_t(o.id), rec.triangle = std::uint32_t(k);
      rec.setup = setup_of(w, scene.width, scene.height, rec);
      const auto* b = reinterpret_cast<const std::uint8_t*>(&rec);
      bytes.insert(bytes.end(), b, b + sizeof rec);
    }
    first += std::uint32_t(mesh.triangles.size());
  }
  auto field = [](const char* name, const char* type, int count, std::size_t offset) {
    return nlohmann::json{{"name", name}, {"type", type}, {"count", count}, {"offset", offset}};
  };
  const nlohmann::json j = {
      {"schema", "raster-oracle-triangles"}, {"version", 1}, {"width", scene.width}, {"height", scene.height},
      {"mode", mode_name(mode)}, {"angle_deg", angle_deg}, {"subpixel_bits", SUBPIXEL_BITS},
      {"guard_band_pixels", GUARD_BAND_PIXELS}, {"background", rgb(scene.background)},
      {"background_rgba8", pack_rgb(scene.background)}, {"objects", objects}, {"count", first},
      {"record_bytes", sizeof(Record)}, {"data", data.filename().string()},
      {"fields", {field("window", "float32", 9, offsetof(Record, window)), field("snapped", "int32", 6, offsetof(Record, snapped)),
                  field("colour", "float32", 9, offsetof(Record, colour)), field("uv", "float32", 6, offsetof(Record, uv)),
                  field("face_colour", "float32", 3, offsetof(Record, face_colour)),
                  field("object", "uint32", 1, offsetof(Record, object)), field("triangle", "uint32", 1, offsetof(Record, triangle)),
                  field("setup", "uint32", 1, offsetof(Record, setup))}},
      {"setup_values", {{"kept", 0}, {"non_finite", 2}, {"outside", 3}, {"degenerate", 4}, {"back_facing", 5}, {"clipped_bit", CLIPPED_BIT}}}};
  const std::string text = j.dump(2) + "\n";
  files.emplace_back(data.string(), std::move(bytes));
  files.emplace_back(header.string(), std::vector<std::uint8_t>(text.begin(), text.end()));
  return files;
}

}  // namespace ro
