// student-raster: a naive first rasterizer, written the way a student writes one, as an
// `exec:` backend for `raster compare` (docs/external.md). It is deliberately NOT the contract:
// float32 edge functions on the unsnapped window x, y, stepped incrementally (rounding
// accumulates along a row), and no top-left rule (pixels on a shared edge are drawn twice).
// The oracle's compare is meant to find and explain exactly those differences.
//
//   student-raster CASE_JSON OUT_DIR   ->  OUT_DIR/color.png, ids.pfm, depth.pfm
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

// stb's writer has `= { 0 }` initialisers that -Wextra flags; the code is theirs, not ours.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace {

using json = nlohmann::json;

// Every bad input ends here: the file it is about and what is wrong with it (exit 2).
struct InputError {
  std::string file, what;
};
[[noreturn]] void fail(const std::string& file, const std::string& what) { throw InputError{file, what}; }

json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open file");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    fail(path, std::string("not valid JSON: ") + e.what());
  }
}

// One triangle record, unpacked from the binary by the header's field offsets.
struct Tri {
  float win[9], colour[9], uv[6], face[3];
  std::uint32_t object, triangle, setup;
};

struct Texture {  // empty rgb: the object has no texture, texels are white
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;  // as in the PNG: top row first
};

struct Object {
  std::uint32_t wire = 0;
  Texture tex;
};

struct Frame {
  int w = 0, h = 0;
  std::vector<std::uint32_t> colour;  // rgba8, red in the low byte; row 0 is the bottom row (y up)
  std::vector<float> depth, ids;      // ids: object, triangle, texel per pixel
};

struct Scene {
  std::string mode;
  std::vector<Tri> tris;
  std::map<std::uint32_t, Object> objects;  // by id
  std::uint32_t background = 0;
};

// clamp(c, 0, 1) that also sends NaN to 0, so the float-to-int casts below stay defined.
float unit(float c) { return c > 0.0f ? std::min(c, 1.0f) : 0.0f; }

std::uint32_t quantise(float r, float g, float b) {
  auto q = [](float c) { return std::uint32_t(std::floor(unit(c) * 255.0f + 0.5f)); };
  return q(r) | q(g) << 8 | q(b) << 16 | 0xff000000u;
}

Texture load_texture(const json& t, const std::string& header) {
  Texture tex;
  const std::string png = t.at("png").get<std::string>();
  int channels = 0;
  std::uint8_t* p = stbi_load(png.c_str(), &tex.w, &tex.h, &channels, 3);
  if (!p) fail(png, std::string("cannot read texture PNG: ") + stbi_failure_reason());
  tex.rgb.assign(p, p + size_t(tex.w) * size_t(tex.h) * 3);
  stbi_image_free(p);
  if (tex.w != t.at("width").get<int>() || tex.h != t.at("height").get<int>())
    fail(png, "size differs from the width and height " + header + " gives it");
  return tex;
}

// Reads the triangle header and its binary, checking what a wrong or cut file would break.
Scene load_triangles(const std::string& path, const std::string& mode, int width, int height) {
  const json h = read_json(path);
  Scene s;
  s.mode = mode;
  std::string data_path;
  size_t count = 0, record_bytes = 0;
  std::map<std::string, size_t> offset;  // field name -> byte offset in a record
  try {
    if (h.at("schema") != "raster-oracle-triangles" || h.at("version") != 1)
      fail(path, "not a raster-oracle-triangles version 1 file");
    if (h.at("width") != width || h.at("height") != height)
      fail(path, "its width and height differ from the case file's");
    s.background = h.at("background_rgba8").get<std::uint32_t>();
    for (const json& o : h.at("objects")) {
      Object obj;
      obj.wire = o.at("wire_rgba8").get<std::uint32_t>();
      if (!o.at("texture").is_null()) obj.tex = load_texture(o.at("texture"), path);
      s.objects[o.at("id").get<std::uint32_t>()] = std::move(obj);
    }
    count = h.at("count").get<size_t>();
    record_bytes = h.at("record_bytes").get<size_t>();
    data_path = (std::filesystem::path(path).parent_path() / h.at("data").get<std::string>()).string();
    // Each field we read must be there with the type and count we expect, inside a record.
    const std::map<std::string, std::pair<std::string, size_t>> want = {
        {"window", {"float32", 9}}, {"colour", {"float32", 9}},     {"uv", {"float32", 6}},
        {"face_colour", {"float32", 3}}, {"object", {"uint32", 1}}, {"triangle", {"uint32", 1}},
        {"setup", {"uint32", 1}}};
    for (const json& f : h.at("fields")) {
      auto it = want.find(f.at("name").get<std::string>());
      if (it == want.end()) continue;  // e.g. snapped: a student ignores it
      if (f.at("type") != it->second.first || f.at("count") != it->second.second ||
          f.at("offset").get<size_t>() + 4 * it->second.second > record_bytes)
        fail(path, "field " + it->first + " is not " + it->second.first + " x " +
                       std::to_string(it->second.second) + " inside a record");
      offset[it->first] = f.at("offset").get<size_t>();
    }
    for (const auto& [name, type] : want)
      if (!offset.count(name)) fail(path, "no field named " + name);
  } catch (const json::exception& e) {
    fail(path, std::string("wrong schema: ") + e.what());
  }

  std::ifstream in(data_path, std::ios::binary);
  if (!in) fail(data_path, "cannot open triangle data");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (count > bytes.size() / record_bytes || bytes.size() != count * record_bytes)  // record_bytes > 0: fields fit
    fail(data_path, "has " + std::to_string(bytes.size()) + " bytes, the header says " + std::to_string(count) +
                        " records of " + std::to_string(record_bytes) + " (truncated or not this header's data)");
  s.tris.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const char* r = bytes.data() + i * record_bytes;
    Tri& t = s.tris[i];
    std::memcpy(t.win, r + offset["window"], sizeof t.win);  // little-endian, as on this host
    std::memcpy(t.colour, r + offset["colour"], sizeof t.colour);
    std::memcpy(t.uv, r + offset["uv"], sizeof t.uv);
    std::memcpy(t.face, r + offset["face_colour"], sizeof t.face);
    std::memcpy(&t.object, r + offset["object"], 4);
    std::memcpy(&t.triangle, r + offset["triangle"], 4);
    std::memcpy(&t.setup, r + offset["setup"], 4);
    if (!s.objects.count(t.object))
      fail(data_path, "record " + std::to_string(i) + " names object " + std::to_string(t.object) +
                          ", which the header does not list");
  }
  return s;
}

// Point sampling: S, T from u, v clamped to [0, 1]; T = 0 is the bottom row of the texture,
// which is row h - 1 - T of the PNG. Returns the texel index T*w + S and its colour.
int sample(const Texture& t, float u, float v, float rgb[3]) {
  const int S = std::min(int(std::floor(float(t.w) * unit(u))), t.w - 1);
  const int T = std::min(int(std::floor(float(t.h) * unit(v))), t.h - 1);
  const std::uint8_t* p = &t.rgb[(size_t(t.h - 1 - T) * size_t(t.w) + size_t(S)) * 3];
  for (int c = 0; c < 3; ++c) rgb[c] = float(p[c]) / 255.0f;
  return T * t.w + S;
}

void shade(const Tri& t, const Object& o, const std::string& mode, const float b[3], size_t pixel, float z, Frame& f) {
  auto lerp = [&](const float* a, int stride) { return b[0] * a[0] + b[1] * a[stride] + b[2] * a[2 * stride]; };
  float c[3] = {1, 1, 1}, tex[3] = {1, 1, 1};
  int texel = -1;
  if (mode == "texture" || mode == "texture-faceted" || mode == "texture-smooth" || mode == "multi-object")
    if (!o.tex.rgb.empty()) texel = sample(o.tex, lerp(t.uv, 2), lerp(t.uv + 1, 2), tex);
  for (int k = 0; k < 3; ++k) {
    if (mode == "depth") c[k] = z;
    else if (mode == "faceted" || mode == "texture-faceted") c[k] = t.face[k];
    else if (mode == "smooth" || mode == "texture-smooth" || mode == "multi-object") c[k] = lerp(t.colour + k, 3);
    c[k] *= tex[k];  // white (1) where no texture is sampled
  }
  f.colour[pixel] = quantise(c[0], c[1], c[2]);
  f.depth[pixel] = z;
  f.ids[pixel * 3] = float(t.object), f.ids[pixel * 3 + 1] = float(t.triangle), f.ids[pixel * 3 + 2] = float(texel);
}

// The textbook loop: edge functions at the box's first pixel centre, then one float addition
// per pixel along a row and per row down the box. Inside is e >= 0 on all three edges.
void fill(const Tri& t, const Object& o, const std::string& mode, Frame& f) {
  const float x[3] = {t.win[0], t.win[3], t.win[6]}, y[3] = {t.win[1], t.win[4], t.win[7]};
  const float z[3] = {t.win[2], t.win[5], t.win[8]};
  // Edge k is opposite vertex k, from vertex k+1 to k+2: E(p) = (xb-xa)(py-ya) - (yb-ya)(px-xa),
  // positive inside a counter-clockwise triangle, so e_k / area is vertex k's barycentric.
  const float area = (x[2] - x[1]) * (y[0] - y[1]) - (y[2] - y[1]) * (x[0] - x[1]);
  if (!(area > 0.0f)) return;  // in float it can be 0 where the snapped area was not: nothing to divide by
  const float fx0 = std::max(std::floor(std::min({x[0], x[1], x[2]})), 0.0f);
  const float fx1 = std::min(std::floor(std::max({x[0], x[1], x[2]})), float(f.w - 1));
  const float fy0 = std::max(std::floor(std::min({y[0], y[1], y[2]})), 0.0f);
  const float fy1 = std::min(std::floor(std::max({y[0], y[1], y[2]})), float(f.h - 1));
  if (fx0 > fx1 || fy0 > fy1) return;  // off screen (clamping first keeps the int casts in range)
  const int x0 = int(fx0), x1 = int(fx1), y0 = int(fy0), y1 = int(fy1);
  float row[3], step_x[3], step_y[3];
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    step_x[k] = -(y[b] - y[a]);
    step_y[k] = x[b] - x[a];
    row[k] = (x[b] - x[a]) * (float(y0) + 0.5f - y[a]) - (y[b] - y[a]) * (float(x0) + 0.5f - x[a]);
  }
  for (int j = y0; j <= y1; ++j) {
    float e[3] = {row[0], row[1], row[2]};
    for (int i = x0; i <= x1; ++i) {
      if (e[0] >= 0 && e[1] >= 0 && e[2] >= 0) {  // no top-left rule: shared edges hit twice
        const float bary[3] = {e[0] / area, e[1] / area, e[2] / area};
        const float zp = bary[0] * z[0] + bary[1] * z[1] + bary[2] * z[2];
        const size_t pixel = size_t(j) * size_t(f.w) + size_t(i);
        if (zp >= 0.0f && zp <= 1.0f && zp < f.depth[pixel]) shade(t, o, mode, bary, pixel, zp, f);
      }
      for (int k = 0; k < 3; ++k) e[k] += step_x[k];
    }
    for (int k = 0; k < 3; ++k) row[k] += step_y[k];
  }
}

// Integer Bresenham (all octants) between two pixels; pixels off the framebuffer are skipped.
void line(int xa, int ya, int xb, int yb, const Tri& t, std::uint32_t colour, Frame& f) {
  const int dx = std::abs(xb - xa), sx = xa < xb ? 1 : -1, dy = -std::abs(yb - ya), sy = ya < yb ? 1 : -1;
  for (int err = dx + dy;;) {
    if (xa >= 0 && ya >= 0 && xa < f.w && ya < f.h) {
      const size_t p = size_t(ya) * size_t(f.w) + size_t(xa);
      f.colour[p] = colour;  // the last line drawn wins the colour, but the id is the first
      if (f.ids[p * 3] < 0)  // triangle's, as the oracle keeps it: else every crossing reads as visibility
        f.ids[p * 3] = float(t.object), f.ids[p * 3 + 1] = float(t.triangle), f.ids[p * 3 + 2] = -1.0f;
    }
    if (xa == xb && ya == yb) return;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, xa += sx;
    if (e2 <= dx) err += dx, ya += sy;
  }
}

void outline(const Tri& t, const Object& o, Frame& f) {
  const float limit = 16777216.0f;  // 2^24 px: beyond it a student's int Bresenham would overflow; left out
  for (int k = 0; k < 3; ++k) {
    const float* a = t.win + 3 * k;
    const float* b = t.win + 3 * ((k + 1) % 3);
    if (std::max({std::abs(a[0]), std::abs(a[1]), std::abs(b[0]), std::abs(b[1])}) > limit) continue;
    line(int(std::floor(a[0])), int(std::floor(a[1])), int(std::floor(b[0])), int(std::floor(b[1])), t, o.wire, f);
  }
}

Frame draw(const Scene& s, int width, int height) {
  Frame f{width, height, std::vector<std::uint32_t>(size_t(width) * size_t(height), s.background),
          std::vector<float>(size_t(width) * size_t(height), 1.0f),
          std::vector<float>(size_t(width) * size_t(height) * 3, -1.0f)};
  for (const Tri& t : s.tris) {
    if ((t.setup & 255u) != 0) continue;  // culled by the contract (back-facing, ...); clipped bit ignored
    if (!std::all_of(t.win, t.win + 9, [](float v) { return std::isfinite(v); })) continue;
    const Object& o = s.objects.at(t.object);
    if (s.mode == "wireframe") outline(t, o, f);
    else fill(t, o, s.mode, f);
  }
  return f;
}

static_assert(std::endian::native == std::endian::little, "PFM is written little-endian (scale -1.0)");

void write_pfm(const std::string& path, const Frame& f, const std::vector<float>& values, int channels) {
  // Header, then float32 rows bottom first: that is the framebuffer's y-up order already.
  const std::string header = std::string(channels == 3 ? "PF" : "Pf") + "\n" + std::to_string(f.w) + " " +
                             std::to_string(f.h) + "\n-1.0\n";
  std::ofstream out(path, std::ios::binary);
  out.write(header.data(), std::streamsize(header.size()));
  out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(float)));
  if (!out) fail(path, "cannot write");
}

void write_png(const std::string& path, const Frame& f) {
  std::vector<std::uint8_t> rgb(size_t(f.w) * size_t(f.h) * 3);
  for (int j = 0; j < f.h; ++j)  // PNG is top row first: flip the y-up framebuffer
    for (int i = 0; i < f.w; ++i)
      for (int c = 0; c < 3; ++c)
        rgb[(size_t(f.h - 1 - j) * size_t(f.w) + size_t(i)) * 3 + size_t(c)] =
            std::uint8_t(f.colour[size_t(j) * size_t(f.w) + size_t(i)] >> (8 * c));
  if (!stbi_write_png(path.c_str(), f.w, f.h, 3, rgb.data(), f.w * 3)) fail(path, "cannot write PNG");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: student-raster CASE_JSON OUT_DIR\n");
    return 2;
  }
  const std::string case_path = argv[1], out_dir = argv[2];
  try {
    const json c = read_json(case_path);
    std::string mode, triangles;
    int width = 0, height = 0;
    std::vector<std::string> outputs = {"colour", "ids", "depth"};
    try {
      if (c.at("schema") != "raster-oracle-case" || c.at("version") != 1)
        fail(case_path, "not a raster-oracle-case version 1 file");
      mode = c.at("mode").get<std::string>();
      width = c.at("width").get<int>(), height = c.at("height").get<int>();
      triangles = c.at("triangles").get<std::string>();
      if (c.contains("outputs")) outputs = c.at("outputs").get<std::vector<std::string>>();
    } catch (const json::exception& e) {
      fail(case_path, std::string("wrong schema: ") + e.what());
    }
    const std::vector<std::string> modes = {"wireframe", "depth", "faceted", "smooth", "texture",
                                            "texture-faceted", "texture-smooth", "multi-object"};
    if (std::find(modes.begin(), modes.end(), mode) == modes.end()) fail(case_path, "unknown mode '" + mode + "'");
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
      fail(case_path, "width and height must be 1..16384");

    const Frame f = draw(load_triangles(triangles, mode, width, height), width, height);
    auto wants = [&](const char* o) { return std::find(outputs.begin(), outputs.end(), o) != outputs.end(); };
    write_png(out_dir + "/color.png", f);
    if (wants("ids")) write_pfm(out_dir + "/ids.pfm", f, f.ids, 3);
    if (wants("depth")) write_pfm(out_dir + "/depth.pfm", f, f.depth, 1);
  } catch (const InputError& e) {
    std::fprintf(stderr, "student-raster: %s: %s\n", e.file.c_str(), e.what.c_str());
    return 2;
  }
  return 0;
}
