// Generates the meshes and textures of the stiff scene set (assets/scenes/sets/stiff.json,
// docs/numerics.md, "Stiff and extreme cases") into OUTPUT_DIR/meshes/stiff and OUTPUT_DIR/textures/stiff.
//
// Exact meshes: every vertex is a dyadic rational (a multiple of 2^-16) and each mesh ends with
// an "anchor", a zero-area triangle from (-0.6,-0.6,0) through (0,0,0) to (0.6,0.6,0), so the
// bounding box is exactly [-0.6, 0.6] and the loader's normalisation is the identity. Under the
// stiff scenes' cameras (window = model * 2^k + 2^m) every window coordinate is then exact in
// float32, and a test can compute the expected coverage in integers by itself.
// Usage: raster_make_stiff_assets OUTPUT_DIR. The committed files are this program's output.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "image_io.h"

namespace {

// Window pixel -> model unit for the 64x64 exact scenes (left = bottom = -0.5, right = top = 0.5,
// so x_w = x*64 + 32 and the anchor at +-0.6 lies off screen).
double model_of_pixel(double window) { return (window - 32.0) / 64.0; }

// The shortest decimal that reads back as exactly v (a dyadic v has an exact short decimal).
std::string number(double v) {
  char buffer[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

struct Obj {
  std::string text;
  int vertices = 0;
  bool uvs = false;  // texture coordinates only where a case samples a texture (smaller files)
  explicit Obj(const std::string& comment, bool with_uvs = false) : text("# " + comment + "\n"), uvs(with_uvs) {}
  int vertex(double x, double y, double z, double u = 0.0, double v = 0.0) {
    text += "v " + number(x) + " " + number(y) + " " + number(z) + "\n";
    if (uvs) text += "vt " + number(u) + " " + number(v) + "\n";
    return ++vertices;
  }
  void face(int a, int b, int c, int normal = 1) {  // position and uv share an index
    auto corner = [&](int i) {
      return std::to_string(i) + "/" + (uvs ? std::to_string(i) : "") + "/" + std::to_string(normal);
    };
    text += "f " + corner(a) + " " + corner(b) + " " + corner(c) + "\n";
  }
  // The zero-area triangle that pins the bounding box to [-0.6, 0.6] (see the top comment).
  void anchor() {
    text += "# anchor: zero area, fixes the bounding box so normalisation is the identity\n";
    const int a = vertex(-0.6, -0.6, 0), b = vertex(0, 0, 0), c = vertex(0.6, 0.6, 0);
    face(a, b, c);
  }
};

// A unit +z normal as normal 1 (every exact mesh is flat, facing the camera).
Obj flat_obj(const std::string& comment, bool with_uvs = false) {
  Obj o(comment, with_uvs);
  o.text += "vn 0 0 1\n";
  return o;
}

// Window-pixel vertex of the 64x64 exact scenes.
int pixel_vertex(Obj& o, double x, double y, double u = 0.0, double v = 0.0) {
  return o.vertex(model_of_pixel(x), model_of_pixel(y), 0.0, u, v);
}

// A small deterministic generator (the files must not depend on the standard library's).
struct Lcg {
  std::uint64_t s;
  std::uint32_t next() { return std::uint32_t((s = s * 6364136223846793005ull + 1442695040888963407ull) >> 33); }
  double unit() { return double(next()) / 2147483648.0; }  // [0, 1), 31 bits
};

// Quantises to the 2^-10 pixel grid (model 2^-16), where every window coordinate is exact.
double on_grid(double pixel) { return std::round(pixel * 1024.0) / 1024.0; }

std::string fan_obj() {
  Obj o = flat_obj("stiff fan: 2048 triangles around one vertex on the pixel centre (32.5, 32.5), rim radius 16 px");
  const int centre = pixel_vertex(o, 32.5, 32.5);
  const int n = 2048;
  std::vector<int> rim;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * double(k) / double(n);
    rim.push_back(pixel_vertex(o, on_grid(32.0 + 16.0 * std::cos(a)), on_grid(32.0 + 16.0 * std::sin(a))));
  }
  for (int k = 0; k < n; ++k) o.face(centre, rim[k], rim[(k + 1) % n]);
  o.anchor();
  return o.text;
}

// 256x16 window, x_w = x*512 + 128, y_w = y*16 + 8: slabs 1/64 px tall and 512 px long.
std::string slivers_obj() {
  Obj o = flat_obj("stiff slivers: 1024 slabs 512 px x 1/64 px, each split along its long shallow diagonal");
  const int slabs = 1024;
  for (int k = 0; k < slabs; ++k) {
    const double y0 = -0.5 + double(k) / slabs, y1 = -0.5 + double(k + 1) / slabs;
    const int a = o.vertex(-0.5, y0, 0), b = o.vertex(0.5, y0, 0), c = o.vertex(0.5, y1, 0), d = o.vertex(-0.5, y1, 0);
    o.face(a, b, c);
    o.face(a, c, d);
  }
  o.anchor();
  return o.text;
}

std::string subpixel_obj() {
  Obj o = flat_obj("stiff subpixel: 2048 triangles inside one snapping cell each, then 1024 smaller than a pixel");
  Lcg r{1};
  // Each vertex within 1/1024 px of a multiple of 1/256 px: all three snap to one point.
  for (int t = 0; t < 2048; ++t) {
    const double cx = 4.0 + (t % 64) * 0.875 + double(r.next() % 256) / 256.0;
    const double cy = 4.0 + (t / 64) * 1.75 + double(r.next() % 256) / 256.0;
    const double d = 1.0 / 1024.0;
    const int a = pixel_vertex(o, cx - d, cy - d), b = pixel_vertex(o, cx + d, cy - d), c = pixel_vertex(o, cx, cy + d);
    o.face(a, b, c);
  }
  // Pixel-sized: legs of 0.1 to 0.9 px at random positions, counter-clockwise.
  for (int t = 0; t < 1024; ++t) {
    const double x = on_grid(4.0 + 56.0 * r.unit()), y = on_grid(4.0 + 56.0 * r.unit());
    const double w = on_grid(0.1 + 0.8 * r.unit()), h = on_grid(0.1 + 0.8 * r.unit());
    const int a = pixel_vertex(o, x, y), b = pixel_vertex(o, x + w, y), c = pixel_vertex(o, x, y + h);
    o.face(a, b, c);
  }
  o.anchor();
  return o.text;
}

std::string ties_obj() {
  Obj o = flat_obj("stiff ties: vertices and edges on pixel centres, vertices half a subpixel off a centre");
  // A 4x4 grid of 4-pixel squares with corners on pixel centres (diagonals through centres too).
  int grid[5][5];
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) grid[j][i] = pixel_vertex(o, 8.5 + 4 * i, 8.5 + 4 * j);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      o.face(grid[j][i], grid[j][i + 1], grid[j + 1][i + 1]);
      o.face(grid[j][i], grid[j + 1][i + 1], grid[j + 1][i]);
    }
  // A fan of 8 around a pixel centre, rim on pixel centres: every edge runs through centres.
  const double fx = 44.5, fy = 16.5;
  const int centre = pixel_vertex(o, fx, fy);
  const int ring[8][2] = {{4, 0}, {4, 4}, {0, 4}, {-4, 4}, {-4, 0}, {-4, -4}, {0, -4}, {4, -4}};
  int rim[8];
  for (int k = 0; k < 8; ++k) rim[k] = pixel_vertex(o, fx + ring[k][0], fy + ring[k][1]);
  for (int k = 0; k < 8; ++k) o.face(centre, rim[k], rim[(k + 1) % 8]);
  // Rectangles whose edges sit an odd number of half subpixels (1/512 px) from pixel centres:
  // x*256 lands exactly on a .5, where round-half-to-even and round-half-up disagree.
  const double half = 1.0 / 512.0;
  const int offsets[8] = {1, -1, 3, -3, 5, -5, 255, -255};
  for (int m = 0; m < 8; ++m) {
    const double x0 = 4.5 + 7 * m + offsets[m] * half, x1 = x0 + 3.0 + 2 * half;
    const double y0 = 36.5 + offsets[7 - m] * half, y1 = 56.5 - offsets[m] * half;
    const int a = pixel_vertex(o, x0, y0), b = pixel_vertex(o, x1, y0), c = pixel_vertex(o, x1, y1), d = pixel_vertex(o, x0, y1);
    o.face(a, b, c);
    o.face(a, c, d);
  }
  o.anchor();
  return o.text;
}

// A 32x32-pixel square (16..48 in the 64x64 scenes) with texture coordinates 0..1.
std::string quad_obj() {
  Obj o = flat_obj("stiff quad: a square from pixel 16 to 48, texture coordinates 0..1", true);
  const int a = pixel_vertex(o, 16, 16, 0, 0), b = pixel_vertex(o, 48, 16, 1, 0), c = pixel_vertex(o, 48, 48, 1, 1),
            d = pixel_vertex(o, 16, 48, 0, 1);
  o.face(a, b, c);
  o.face(a, c, d);
  o.anchor();
  return o.text;
}

// Eight 12x12-pixel squares, each with one constant texture coordinate (the last with 0..1).
std::string uv_probe_obj() {
  Obj o = flat_obj("stiff uv probe: squares with texture coordinates exactly 0, exactly 1, just below 1, outside [0,1]", true);
  const double below_one = 1.0 - std::ldexp(1.0, -24);  // the float just below 1
  const double uv[7][2] = {{0, 0}, {1, 1}, {below_one, below_one}, {-0.5, 1.5}, {1.5, -0.5}, {0.5, 0.5}, {below_one, 0}};
  for (int q = 0; q < 8; ++q) {
    const double x = 4.0 + 15.0 * (q % 4), y = 8.0 + 28.0 * (q / 4);
    double s[4], t[4];
    for (int k = 0; k < 4; ++k)
      if (q < 7) s[k] = uv[q][0], t[k] = uv[q][1];
    if (q == 7) s[0] = 0, t[0] = 0, s[1] = 1, t[1] = 0, s[2] = 1, t[2] = 1, s[3] = 0, t[3] = 1;
    const int a = pixel_vertex(o, x, y, s[0], t[0]), b = pixel_vertex(o, x + 12, y, s[1], t[1]),
              c = pixel_vertex(o, x + 12, y + 12, s[2], t[2]), d = pixel_vertex(o, x, y + 12, s[3], t[3]);
    o.face(a, b, c);
    o.face(a, c, d);
  }
  o.anchor();
  return o.text;
}

// Four 12x24-pixel rectangles whose file normals are +z at lengths 1, 1e-30, 1e30 and 0.
std::string normals_obj() {
  Obj o("stiff normals: the same +z normal at lengths 1, 1e-30, 1e30 and 0");
  o.text += "vn 0 0 1\nvn 0 0 1e-30\nvn 0 0 1e30\nvn 0 0 0\n";
  for (int q = 0; q < 4; ++q) {
    const double x = 4.0 + 15.0 * q;
    const int a = pixel_vertex(o, x, 20), b = pixel_vertex(o, x + 12, 20), c = pixel_vertex(o, x + 12, 44),
              d = pixel_vertex(o, x, 44);
    o.face(a, b, c, q + 1);
    o.face(a, c, d, q + 1);
  }
  o.anchor();
  return o.text;
}

// One triangle around the origin; scaled by 3e5 its vertices are ~1e7 pixels off screen.
std::string cover_obj() {
  Obj o = flat_obj("stiff cover: one triangle around the origin, to be scaled far beyond the screen");
  // Written one by one: the order of a call's arguments is unspecified (GCC and clang differ),
  // and the committed file has the top vertex first.
  const int top = o.vertex(0, 0.6, 0), right = o.vertex(0.6, -0.3, 0), left = o.vertex(-0.6, -0.3, 0);
  o.face(left, right, top);
  return o.text;
}

// Texel (x, y) of the stiff textures: a pattern a test can recompute, distinct for every texel
// of a 4096x4096 texture (low bits of x and y, then their high nibbles).
std::uint32_t pattern(int x, int y) {
  const std::uint32_t r = std::uint32_t(x & 255), g = std::uint32_t(y & 255), b = std::uint32_t(((x >> 8) << 4) | (y >> 8));
  return r | g << 8 | (b & 255) << 16 | 0xff000000u;
}

std::vector<std::uint8_t> pattern_png(int w, int h) {
  std::vector<std::uint32_t> rgba(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) rgba[size_t(y) * size_t(w) + size_t(x)] = pattern(x, y);  // bottom row first
  return ro::encode_png(w, h, rgba);
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: raster_make_stiff_assets OUTPUT_DIR\n";
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path out = argv[1];
  fs::create_directories(out / "meshes" / "stiff");
  fs::create_directories(out / "textures" / "stiff");
  const fs::path m = out / "meshes" / "stiff";
  write_text(m / "fan.obj", fan_obj());
  write_text(m / "slivers.obj", slivers_obj());
  write_text(m / "subpixel.obj", subpixel_obj());
  write_text(m / "ties.obj", ties_obj());
  write_text(m / "quad.obj", quad_obj());
  write_text(m / "uv_probe.obj", uv_probe_obj());
  write_text(m / "normals.obj", normals_obj());
  write_text(m / "cover.obj", cover_obj());
  const fs::path t = out / "textures" / "stiff";
  ro::write_files_atomically({{(t / "pattern_1x1.png").string(), pattern_png(1, 1)},
                              {(t / "pattern_333x217.png").string(), pattern_png(333, 217)},
                              {(t / "pattern_4096.png").string(), pattern_png(4096, 4096)}});
  std::cout << "wrote the stiff set's assets to " << out.string() << "\n";
  return 0;
}
