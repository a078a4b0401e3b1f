// gl-raster: an external rasterizer for `raster compare --backends exec:...` (docs/external.md).
// It draws a triangle file with Mesa's OpenGL (llvmpipe here) through EGL with no window, so the
// oracle can measure a real GL implementation against the contract.
//
//   gl-raster [--window-floats] [--time N] CASE_JSON OUT_DIR
//
// writes OUT_DIR/color.png, ids.pfm and depth.pfm; exit 2 on errors. --time N then draws the
// frame N more times, timed, into OUT_DIR/times.json (`raster bench`'s anchor, docs/benchmarks.md). GL gets the contract's
// snapped vertices (X / 2^subpixel_bits), so it covers and interpolates over the same triangle;
// --window-floats gives it the window floats instead, to snap them with its own rule (llvmpipe
// interpolates attributes over the unsnapped triangle, so depth and texels then differ more).
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <iostream>
#include <numeric>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

// stb is not ours to fix: keep its warnings out of -Werror.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

std::string hex(unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04x", value);
  return text;
}

// One record of the triangle file, as docs/external.md lays it out (little-endian).
struct Record {
  float window[9];
  std::int32_t snapped[6];
  float colour[9], uv[6], face_colour[3];
  std::uint32_t object, triangle, setup;
};
static_assert(sizeof(Record) == 144);

// What the vertex shader reads; a triangle's flat values are repeated on its three vertices.
struct Vertex {
  float pos[3], colour[3], uv[2], face[3];
  std::int32_t ids[2];  // object id, triangle index in its mesh
};

struct Object {
  int id;
  std::size_t first, count;
  float wire[3];
  std::string png;  // empty: no texture (texture modes use white)
  int tex_w = 0, tex_h = 0;
};

const char* const MODES[] = {"wireframe", "depth", "faceted", "smooth", "texture", "texture-faceted", "texture-smooth",
                             "multi-object"};

json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) fail("cannot open " + path.string());
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    fail("bad JSON in " + path.string() + ": " + e.what());
  }
}

// Runs `read` on a parsed file; a missing key or a wrong type then names the file.
template <class Read>
auto from_file(const fs::path& path, Read read) {
  try {
    return read();
  } catch (const json::exception& e) {
    fail(path.string() + ": " + e.what());
  }
}

// Window coordinates go to NDC upside down: x = 2x/W - 1, y = 1 - 2y/H. llvmpipe applies its
// top-left rule to its memory rows, where a framebuffer object's row 0 is GL's window row 0, so
// drawn the GL way up the edges it owns would be the bottom and left ones on screen (the stiff
// `slivers` case: every pixel's winner flips). Upside down, its top is the contract's top, the
// contract's counter-clockwise fronts are clockwise to GL, and GL's row 0 is the image's top row.
// z_ndc = z with glClipControl(ZERO_TO_ONE), so GL's window z is the file's z bit for bit (the
// default 2z - 1 and back would round where z < 0.25).
const char* const VERTEX_SHADER = R"(#version 450 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 colour;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec3 face;
layout(location = 4) in ivec2 ids;
uniform vec2 size;
noperspective out vec3 v_colour;
noperspective out vec2 v_uv;
noperspective out float v_z;
flat out vec3 v_face;
flat out ivec2 v_ids;
void main() {
  gl_Position = vec4(2.0 * pos.x / size.x - 1.0, 1.0 - 2.0 * pos.y / size.y, pos.z, 1.0);
  v_colour = colour; v_uv = uv; v_z = pos.z; v_face = face; v_ids = ids;
}
)";

// Orthographic frames (w = 1), so noperspective is the contract's screen-linear interpolation.
const char* const FRAGMENT_SHADER = R"(#version 450 core
noperspective in vec3 v_colour;
noperspective in vec2 v_uv;
noperspective in float v_z;
flat in vec3 v_face;
flat in ivec2 v_ids;
uniform int mode;         // index into MODES
uniform bool textured;    // a texture mode and the object has a texture
uniform sampler2D tex;
uniform ivec2 tex_size;
uniform vec3 wire;
layout(location = 0) out vec4 out_colour;
layout(location = 1) out ivec4 out_ids;
void main() {
  // The contract clips depth per fragment; GL_DEPTH_CLAMP turned GL's clip planes off.
  if (mode != 0 && (v_z < 0.0 || v_z > 1.0)) discard;
  vec3 texel = vec3(1.0);
  int texel_index = -1;
  if (textured) {
    texel = texture(tex, v_uv).rgb;  // GL_NEAREST, CLAMP_TO_EDGE: GL's own choice of texel
    // The contract's S = min(floor(w clamp(u, 0, 1)), w - 1), for the id buffer.
    ivec2 st = min(ivec2(floor(vec2(tex_size) * clamp(v_uv, 0.0, 1.0))), tex_size - 1);
    texel_index = st.y * tex_size.x + st.x;
  }
  vec3 c;
  if (mode == 0) c = wire;
  else if (mode == 1) c = vec3(gl_FragCoord.z);
  else if (mode == 2) c = v_face;
  else if (mode == 3) c = v_colour;
  else if (mode == 4) c = texel;
  else if (mode == 5) c = texel * v_face;
  else c = texel * v_colour;  // texture-smooth, multi-object
  out_colour = vec4(c, 1.0);
  out_ids = ivec4(v_ids, texel_index, 0);
}
)";

GLuint compile(GLenum kind, const char* source) {
  GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    fail(std::string("shader compile failed: ") + log);
  }
  return s;
}

// A GL context with no window or surface: Mesa's surfaceless platform (llvmpipe without /dev/dri).
void make_context() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client || !std::strstr(client, "EGL_MESA_platform_surfaceless"))
    fail("EGL: no EGL_MESA_platform_surfaceless (is Mesa's libegl-mesa0 installed?)");
  EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor))
    fail("EGL: cannot initialise the surfaceless display (error " + hex(unsigned(eglGetError())) + ")");
  if (!eglBindAPI(EGL_OPENGL_API)) fail("EGL: no desktop OpenGL API");
  // 4.5 for glClipControl (llvmpipe has it).
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  // EGL_KHR_no_config_context and EGL_KHR_surfaceless_context: we draw only into our own FBO.
  EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) fail("EGL: cannot create an OpenGL 4.5 core context");
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) fail("EGL: cannot make the context current");
  std::cerr << "gl-raster: GL_RENDERER " << glGetString(GL_RENDERER) << ", GL_VERSION " << glGetString(GL_VERSION) << "\n";
}

GLuint load_texture(const Object& o) {
  stbi_set_flip_vertically_on_load(1);  // the PNG is top row first; GL's row 0 is T = 0, the bottom
  int w = 0, h = 0, n = 0;
  unsigned char* rgb = stbi_load(o.png.c_str(), &w, &h, &n, 3);  // alpha is ignored
  if (!rgb) fail("cannot read texture " + o.png + ": " + stbi_failure_reason());
  if (w != o.tex_w || h != o.tex_h) fail("texture " + o.png + " is not the header's size");
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  stbi_image_free(rgb);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

void write_pfm(const fs::path& path, int w, int h, int channels, const std::vector<float>& values) {
  std::ofstream out(path, std::ios::binary);
  out << (channels == 3 ? "PF" : "Pf") << "\n" << w << " " << h << "\n-1.0\n";  // -1: little-endian
  out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(float)));
  if (!out) fail("cannot write " + path.string());
}

// The centre of a snapped vertex's pixel (X >> subpixel_bits), where the contract's Bresenham
// line starts and ends.
float wire_point(float x, int subpixel_bits) {
  const double scale = std::ldexp(1.0, subpixel_bits);
  return float(std::floor(std::nearbyint(double(x) * scale) / scale) + 0.5);
}

// One outline edge between pixel centres. On a tie (the ideal line passes midway between two
// pixels) Bresenham steps the minor coordinate late, toward the end with the smaller major
// coordinate; GL's diamond rule breaks ties its own way. Moving the line that way by one of GL's
// subpixels (1/2^bits) breaks every tie as Bresenham does and moves no other decision when
// q = major / gcd(major, minor) is even (else there are no ties) and q < 2^bits (else other
// decisions lie within a subpixel of a midpoint). Other ties stay GL's: a difference to expect.
void push_edge(std::vector<Vertex>& v, Vertex a, Vertex b, int gl_subpixel_bits) {
  const double dx = double(b.pos[0]) - a.pos[0], dy = double(b.pos[1]) - a.pos[1];
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  const double major = std::fabs(x_major ? dx : dy), minor = std::fabs(x_major ? dy : dx);
  if (major > 0 && major < 65536) {  // whole pixels, so exact; beyond, the nudge would round away
    const long q = long(major) / std::gcd(long(major), long(minor));
    if (q % 2 == 0 && q < (1L << gl_subpixel_bits)) {
      const float nudge = (dx * dy >= 0 ? 1.0f : -1.0f) * std::ldexp(1.0f, -gl_subpixel_bits);
      a.pos[x_major ? 1 : 0] -= nudge, b.pos[x_major ? 1 : 0] -= nudge;
    }
  }
  v.push_back(a), v.push_back(b);
}

// The case and its triangle file: what run() draws.
struct Frame {
  int width = 0, height = 0, mode = -1, subpixel_bits = 8;
  std::uint32_t background = 0;
  std::vector<Object> objects;  // in draw order
  std::vector<Record> records;
};

Frame read_frame(const fs::path& case_path) {
  Frame f;
  const json c = read_json(case_path);
  const fs::path header_path = from_file(case_path, [&] {
    f.width = c.at("width"), f.height = c.at("height");
    for (int m = 0; m < 8; ++m)
      if (c.at("mode") == MODES[m]) f.mode = m;
    return c.at("triangles").get<std::string>();
  });
  if (f.mode < 0) fail(case_path.string() + ": unknown mode " + c["mode"].dump());
  const json h = read_json(header_path);
  const fs::path data_path = from_file(header_path, [&] {
    if (h.at("schema") != "raster-oracle-triangles" || h.at("record_bytes") != 144)
      fail(header_path.string() + " is not a triangle file of 144-byte records");
    if (h.at("width") != f.width || h.at("height") != f.height) fail("the case and " + header_path.string() + " differ in size");
    f.subpixel_bits = h.at("subpixel_bits");
    f.background = h.at("background_rgba8");
    f.records.resize(h.at("count").get<std::size_t>());
    for (const json& o : h.at("objects")) {
      Object ob{o.at("id"), o.at("first_triangle"), o.at("triangle_count"), {}, {}};
      const std::uint32_t wire = o.at("wire_rgba8");
      for (int k = 0; k < 3; ++k) ob.wire[k] = float((wire >> (8 * k)) & 255u) / 255.0f;
      if (!o.at("texture").is_null()) {
        ob.png = o["texture"].at("png");
        ob.tex_w = o["texture"].at("width"), ob.tex_h = o["texture"].at("height");
      }
      if (ob.first + ob.count > f.records.size()) fail("object " + std::to_string(ob.id) + "'s triangles run past count");
      f.objects.push_back(ob);
    }
    return header_path.parent_path() / h.at("data").get<std::string>();
  });
  // Records are in draw order, so objects are drawn in the order of their first triangle.
  std::sort(f.objects.begin(), f.objects.end(), [](const Object& a, const Object& b) { return a.first < b.first; });
  // The records, read with one call.
  std::ifstream data(data_path, std::ios::binary);
  if (!data) fail("cannot open " + data_path.string());
  const auto bytes = std::streamsize(f.records.size() * sizeof(Record));
  data.read(reinterpret_cast<char*>(f.records.data()), bytes);
  if (data.gcount() != bytes) fail(data_path.string() + " holds fewer records than the header's count");
  return f;
}

// The frame on GL's side: the program, the offscreen target, one vertex buffer holding every
// object's vertices and each object's texture, uploaded once; draw() then draws it again and again.
class GlFrame {
 public:
  GlFrame(const Frame& frame, bool window_floats) : frame_(frame) {
    make_context();
    program_ = glCreateProgram();
    glAttachShader(program_, compile(GL_VERTEX_SHADER, VERTEX_SHADER));
    glAttachShader(program_, compile(GL_FRAGMENT_SHADER, FRAGMENT_SHADER));
    glLinkProgram(program_);
    GLint linked = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &linked);
    if (!linked) fail("shader link failed");
    glUseProgram(program_);
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);  // z_ndc = z (see VERTEX_SHADER)
    glUniform2f(uniform("size"), float(frame.width), float(frame.height));
    glUniform1i(uniform("mode"), frame.mode);
    glUniform1i(uniform("tex"), 0);
    make_target();
    upload(window_floats);
  }

  // Clears and draws the frame (no glFinish). `ids`: the id attachment too, with wireframe's
  // second pass; without it only what a GL application drawing this picture would: colour, and
  // the depth buffer for the depth test (the timing mode, --time).
  void draw(bool ids) {
    const std::uint32_t b = frame_.background;
    const GLfloat bg[4] = {float(b & 255u) / 255.0f, float((b >> 8) & 255u) / 255.0f, float((b >> 16) & 255u) / 255.0f, 1.0f};
    const GLint no_ids[4] = {-1, -1, -1, -1};
    const GLfloat far_depth = 1.0f;
    const GLenum both[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(ids ? 2 : 1, both);
    glClearBufferfv(GL_COLOR, 0, bg);
    if (ids) glClearBufferiv(GL_COLOR, 1, no_ids);
    glClearBufferfv(GL_DEPTH, 0, &far_depth);
    const bool wireframe = frame_.mode == 0;
    for (const Draw& d : draws_) {
      glUniform1i(uniform("textured"), d.texture != 0);
      glUniform2i(uniform("tex_size"), d.object->tex_w, d.object->tex_h);
      glUniform3fv(uniform("wire"), 1, d.object->wire);
      glBindTexture(GL_TEXTURE_2D, d.texture);
      if (!wireframe) {
        glDrawArrays(GL_TRIANGLES, d.first, d.count);
        continue;
      }
      // Lines, and points on their ends: llvmpipe leaves out the first pixel of some lines that
      // start on a pixel centre, while Bresenham lights both ends.
      auto outline = [&] {
        glDrawArrays(GL_LINES, d.first, d.count);
        glDrawArrays(GL_POINTS, d.first, d.count);
      };
      // Colour: every line in draw order, no depth test, the last one wins.
      if (ids) glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      outline();
      if (!ids) continue;
      glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      // Ids: as the CPU backend, the smallest record index wins where outlines cross; a depth
      // test on the index does that (the depth buffer is not returned in wireframe).
      glColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glEnable(GL_DEPTH_TEST);
      outline();
      glDisable(GL_DEPTH_TEST);
      glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    if (GLenum e = glGetError(); e != GL_NO_ERROR) fail("GL error " + hex(e) + " while drawing");
  }

  // Reads back what draw(true) drew and writes color.png, ids.pfm and depth.pfm. GL's row 0 is
  // the image's top row (upside down): as PNG wants, while PFM rows are bottom first.
  void write(const fs::path& out_dir) const {
    const int width = frame_.width, height = frame_.height;
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    std::vector<std::uint8_t> rgba(pixels * 4), rgb(pixels * 3);
    std::vector<GLint> ids(pixels * 4);
    std::vector<float> depth(pixels, 1.0f), id_values(pixels * 3), depth_values(pixels);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, width, height, GL_RGBA_INTEGER, GL_INT, ids.data());
    if (frame_.mode != 0) glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    if (GLenum e = glGetError(); e != GL_NO_ERROR) fail("GL error " + hex(e) + " while reading back");
    for (std::size_t from = 0; from < pixels; ++from) {
      const std::size_t x = from % std::size_t(width), row = from / std::size_t(width);
      const std::size_t to = (std::size_t(height) - 1 - row) * std::size_t(width) + x;
      for (int k = 0; k < 3; ++k) rgb[3 * from + k] = rgba[4 * from + k], id_values[3 * to + k] = float(ids[4 * from + k]);
      depth_values[to] = depth[from];
    }
    if (!stbi_write_png((out_dir / "color.png").c_str(), width, height, 3, rgb.data(), width * 3))
      fail("cannot write " + (out_dir / "color.png").string());
    write_pfm(out_dir / "ids.pfm", width, height, 3, id_values);
    write_pfm(out_dir / "depth.pfm", width, height, 1, depth_values);
  }

 private:
  struct Draw {
    const Object* object;
    GLint first;
    GLsizei count;
    GLuint texture;  // 0: none (a texture mode then uses white)
  };

  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

  // The offscreen target: RGBA8 colour, (object, triangle, texel) ids, 32-bit float depth.
  void make_target() {
    GLuint fbo = 0, rb[3] = {};
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(3, rb);
    const GLenum formats[3] = {GL_RGBA8, GL_RGBA32I, GL_DEPTH_COMPONENT32F};
    const GLenum points[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT};
    for (int k = 0; k < 3; ++k) {
      glBindRenderbuffer(GL_RENDERBUFFER, rb[k]);
      glRenderbufferStorage(GL_RENDERBUFFER, formats[k], frame_.width, frame_.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, points[k], GL_RENDERBUFFER, rb[k]);
    }
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, buffers);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("GL: the framebuffer is incomplete");
    glViewport(0, 0, frame_.width, frame_.height);
    glEnable(GL_DEPTH_CLAMP);  // no near/far clip planes: the shader clips depth per fragment
    if (frame_.mode != 0) {
      glEnable(GL_CULL_FACE);  // counter-clockwise in the file's y-up frame faces the viewer
      glFrontFace(GL_CW);      // and is clockwise upside down
      glCullFace(GL_BACK);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);  // strictly less: the earlier triangle wins a tie
    }
  }

  // Every object's kept triangles into one vertex buffer (object after object, in draw order),
  // and the textures of the objects that sample one.
  void upload(bool window_floats) {
    GLuint vao = 0, vbo = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    const int sizes[4] = {3, 3, 2, 3};
    const std::size_t offsets[4] = {offsetof(Vertex, pos), offsetof(Vertex, colour), offsetof(Vertex, uv), offsetof(Vertex, face)};
    for (GLuint k = 0; k < 4; ++k) {
      glEnableVertexAttribArray(k);
      glVertexAttribPointer(k, sizes[k], GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsets[k]));
    }
    glEnableVertexAttribArray(4);
    glVertexAttribIPointer(4, 2, GL_INT, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, ids)));

    const bool wireframe = frame_.mode == 0;
    GLint gl_subpixel_bits = 8;
    glGetIntegerv(GL_SUBPIXEL_BITS, &gl_subpixel_bits);
    std::vector<Vertex> v;
    for (const Object& o : frame_.objects) {
      const std::size_t first = v.size();
      for (std::size_t i = o.first; i < o.first + o.count; ++i) {
        const Record& r = frame_.records[i];
        if ((r.setup & 255u) != 0) continue;  // the contract's culls (back-facing, degenerate, outside, non-finite)
        Vertex tri[3];
        for (int k = 0; k < 3; ++k) {
          Vertex& x = tri[k];
          std::memcpy(x.pos, r.window + 3 * k, sizeof x.pos);
          std::memcpy(x.colour, r.colour + 3 * k, sizeof x.colour);
          std::memcpy(x.uv, r.uv + 2 * k, sizeof x.uv);
          std::memcpy(x.face, r.face_colour, sizeof x.face);
          x.ids[0] = std::int32_t(r.object), x.ids[1] = std::int32_t(r.triangle);
          if (!window_floats && !(r.setup & 256u))  // a clipped record has no snapped vertices
            for (int a = 0; a < 2; ++a) x.pos[a] = std::ldexp(float(r.snapped[2 * k + a]), -frame_.subpixel_bits);
          if (wireframe) {
            x.pos[0] = wire_point(x.pos[0], frame_.subpixel_bits), x.pos[1] = wire_point(x.pos[1], frame_.subpixel_bits);
            x.pos[2] = float(i) / 16777216.0f;  // the id pass's depth: the smallest record index wins
          }
        }
        if (wireframe)
          for (int e = 0; e < 3; ++e) push_edge(v, tri[e], tri[(e + 1) % 3], gl_subpixel_bits);
        else
          v.insert(v.end(), tri, tri + 3);
      }
      if (v.size() == first) continue;
      const bool textured = frame_.mode >= 4 && !o.png.empty();
      draws_.push_back({&o, GLint(first), GLsizei(v.size() - first), textured ? load_texture(o) : 0});
    }
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(Vertex)), v.data(), GL_STATIC_DRAW);
    vertices_ = std::move(v);
  }

  const Frame& frame_;
  GLuint program_ = 0;
  std::vector<Draw> draws_;
  std::vector<Vertex> vertices_;  // what the buffer holds, for the timing frame (TimingFrame)

  friend class TimingFrame;
};

// What a GL application drawing this picture would draw, for the timing mode (--time; the fair
// anchor of docs/benchmarks.md, issue 41): one program for the mode with only the attributes and
// varyings it reads, its own framebuffer with an RGBA8 colour attachment and a 24-bit depth
// attachment (GL_DEPTH_COMPONENT24: the depth a window's default framebuffer has, and what
// moderngl's simple_framebuffer gives the plain program, ../shared/anchors/), nothing else
// bound, the depth test with GL's own near/far clipping (no clamp, no discard). The same
// vertices (the triangle file's snapped window positions), textures and draws as GlFrame.
class TimingFrame {
 public:
  explicit TimingFrame(const GlFrame& gl) : gl_(gl) {
    const int mode = gl.frame_.mode;
    const bool faceted = mode == 2 || mode == 5, smooth = mode == 3 || mode >= 6, textured = mode >= 4;
    std::string vs = "#version 450 core\nlayout(location = 0) in vec3 pos;\nuniform vec2 size;\n", fs = "#version 450 core\n";
    std::string vs_body = "  gl_Position = vec4(2.0 * pos.x / size.x - 1.0, 1.0 - 2.0 * pos.y / size.y, pos.z, 1.0);\n";
    auto varying = [&](int location, const char* type, const char* name, const char* qualifier) {
      vs += "layout(location = " + std::to_string(location) + ") in " + type + " a_" + name + ";\n" + qualifier + "out " + type +
            " v_" + name + ";\n";
      fs += std::string(qualifier) + "in " + type + " v_" + name + ";\n";
      vs_body += std::string("  v_") + name + " = a_" + name + ";\n";
    };
    if (smooth) varying(1, "vec3", "colour", "");
    if (textured) varying(2, "vec2", "uv", "");
    if (faceted) varying(3, "vec3", "face", "flat ");
    if (textured) fs += "uniform sampler2D tex;\n";
    fs += "layout(location = 0) out vec4 out_colour;\nvoid main() {\n";
    const std::string texel = textured ? "texture(tex, v_uv).rgb" : "vec3(1.0)";
    const std::string colour = mode == 1 ? "vec3(gl_FragCoord.z)" : mode == 2 ? "v_face" : mode == 3 ? "v_colour"
                               : mode == 4 ? texel : mode == 5 ? texel + " * v_face" : texel + " * v_colour";
    fs += "  out_colour = vec4(" + colour + ", 1.0);\n}\n";
    vs += "void main() {\n" + vs_body + "}\n";
    program_ = glCreateProgram();
    glAttachShader(program_, compile(GL_VERTEX_SHADER, vs.c_str()));
    glAttachShader(program_, compile(GL_FRAGMENT_SHADER, fs.c_str()));
    glLinkProgram(program_);
    GLint linked = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &linked);
    if (!linked) fail("timing shader link failed");
    glUseProgram(program_);
    glUniform2f(glGetUniformLocation(program_, "size"), float(gl.frame_.width), float(gl.frame_.height));
    if (textured) glUniform1i(glGetUniformLocation(program_, "tex"), 0);
    // Only the attributes the program reads, packed.
    std::vector<float> data;
    for (const Vertex& v : gl.vertices_) {
      data.insert(data.end(), v.pos, v.pos + 3);
      if (smooth) data.insert(data.end(), v.colour, v.colour + 3);
      if (textured) data.insert(data.end(), v.uv, v.uv + 2);
      if (faceted) data.insert(data.end(), v.face, v.face + 3);
    }
    const GLsizei stride = GLsizei((3 + (smooth ? 3 : 0) + (textured ? 2 : 0) + (faceted ? 3 : 0)) * sizeof(float));
    GLuint vbo = 0;
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    std::size_t offset = 0;
    auto attribute = [&](GLuint location, int size) {
      glEnableVertexAttribArray(location);
      glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset * sizeof(float)));
      offset += std::size_t(size);
    };
    attribute(0, 3);
    if (smooth) attribute(1, 3);
    if (textured) attribute(2, 2);
    if (faceted) attribute(3, 3);
    GLuint rb[2] = {};
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenRenderbuffers(2, rb);
    const GLenum formats[2] = {GL_RGBA8, GL_DEPTH_COMPONENT24}, points[2] = {GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT};
    for (int k = 0; k < 2; ++k) {
      glBindRenderbuffer(GL_RENDERBUFFER, rb[k]);
      glRenderbufferStorage(GL_RENDERBUFFER, formats[k], gl.frame_.width, gl.frame_.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, points[k], GL_RENDERBUFFER, rb[k]);
    }
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("GL: the timing framebuffer is incomplete");
    glDisable(GL_DEPTH_CLAMP);
    if (GLenum e = glGetError(); e != GL_NO_ERROR) fail("GL error " + hex(e) + " while setting up the timing frame");
  }

  void draw() {
    const std::uint32_t b = gl_.frame_.background;
    glClearColor(float(b & 255u) / 255.0f, float((b >> 8) & 255u) / 255.0f, float((b >> 16) & 255u) / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const GlFrame::Draw& d : gl_.draws_) {
      glBindTexture(GL_TEXTURE_2D, d.texture);
      glDrawArrays(GL_TRIANGLES, d.first, d.count);
    }
  }

 private:
  const GlFrame& gl_;
  GLuint program_ = 0, vao_ = 0, fbo_ = 0;
};

// The timing mode (`raster bench`'s anchor, docs/benchmarks.md): after the frame written for
// the oracle, WARMUP untimed and then `frames` timed frames of clear, draw and glFinish, no
// read-back, each one's wall-clock ms into OUT_DIR/times.json.
void time_frames(GlFrame& gl, const Frame& frame, int frames, const fs::path& out_dir) {
  constexpr int WARMUP = 2;  // the colour-only state is a new shader variant for llvmpipe to compile
  // Wireframe keeps its own passes (lines and their end points, colour only); the filled modes
  // draw as a GL application would (TimingFrame).
  const bool wireframe = frame.mode == 0;
  std::unique_ptr<TimingFrame> timing = wireframe ? nullptr : std::make_unique<TimingFrame>(gl);
  std::vector<double> ms;
  for (int k = 0; k < WARMUP + frames; ++k) {
    const auto start = std::chrono::steady_clock::now();
    if (timing) timing->draw();
    else gl.draw(false);
    glFinish();
    const double elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (k >= WARMUP) ms.push_back(elapsed);
  }
  const char* threads = std::getenv("LP_NUM_THREADS");
  const json times = {{"frames_ms", ms}, {"warmup_frames", WARMUP},
                      {"gl_renderer", reinterpret_cast<const char*>(glGetString(GL_RENDERER))},
                      {"lp_num_threads", threads ? json(threads) : json(nullptr)},
                      {"program", wireframe ? "the adapter's (lines and end points, colour only)" : "one for the mode, its varyings only"},
                      {"depth_format", wireframe ? "none (no depth test)" : "GL_DEPTH_COMPONENT24"}};
  std::ofstream out(out_dir / "times.json");
  out << times.dump(2) << "\n";
  if (!out) fail("cannot write " + (out_dir / "times.json").string());
}

int run(const fs::path& case_path, const fs::path& out_dir, bool window_floats, int frames) {
  const Frame frame = read_frame(case_path);
  GlFrame gl(frame, window_floats);
  gl.draw(true);
  gl.write(out_dir);
  if (frames > 0) time_frames(gl, frame, frames, out_dir);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool window_floats = false;
  int frames = 0;
  std::vector<std::string> files;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--window-floats") {
      window_floats = true;
    } else if (a == "--time" && k + 1 < argc) {
      char* end = nullptr;
      const long n = std::strtol(argv[++k], &end, 10);
      if (*end || n < 1 || n > 100000) {
        std::cerr << "gl-raster: --time: expected a number of frames, 1 to 100000\n";
        return 2;
      }
      frames = int(n);
    } else {
      files.push_back(a);
    }
  }
  if (files.size() != 2) {
    std::cerr << "usage: gl-raster [--window-floats] [--time N] CASE_JSON OUT_DIR\n";
    return 2;
  }
  try {
    return run(files[0], files[1], window_floats, frames);
  } catch (const std::exception& e) {
    std::cerr << "gl-raster: " << e.what() << "\n";
    return 2;
  }
}
