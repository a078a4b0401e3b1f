// Bad input through the real `raster` binary: every case must print a message naming the file
// (or option) and the problem, exit with status 2 (not a signal, not 1), and write no output
// (neither the --out PNG nor its .tmp). The positive controls at the end use the same command
// shapes with valid fixtures, so a harness that always "fails correctly" is caught.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_support.h"
#include "transforms.h"

namespace fs = std::filesystem;
using ro::test::asset;
using ro::test::CommandResult;
using ro::test::run_raster;
using ro::test::temp_dir;
using ro::test::one_object_scene;
using namespace ro;

namespace {

// With append: GCC 12 at -O3 reports a false -Wrestrict in `"'" + std::string` (GCC bug 105329).
std::string shell_quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  ASSERT_TRUE(out.good()) << "could not write fixture " << path;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A .tex file: 12-byte header (three little-endian int32) then `payload_bytes` texel bytes.
std::string tex_bytes(std::int32_t width, std::int32_t height, std::int32_t texel_bytes, size_t payload_bytes) {
  std::string s;
  for (std::int32_t v : {width, height, texel_bytes}) {
    const auto u = std::uint32_t(v);
    for (int i = 0; i < 4; ++i) s.push_back(char((u >> (8 * i)) & 0xff));
  }
  s.append(payload_bytes, char(0x80));
  return s;
}

// The cube of the project's assets: a valid mesh with UVs, for the texture cases.
std::string good_mesh() { return asset("meshes/cube.obj"); }

// A valid triangle OBJ with the given extra lines appended (or replacing the face).
const char* const TRIANGLE_VERTICES = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

std::string render_mesh(const fs::path& mesh, const fs::path& out, const std::string& extra = "") {
  return "render --backend cpu --mode faceted --mesh " + shell_quoted(mesh) + extra + " --out " + shell_quoted(out);
}

std::string render_scene(const fs::path& scene, const fs::path& out) {
  return "render --backend cpu --mode faceted --scene " + shell_quoted(scene) + " --out " + shell_quoted(out);
}

// The checks every bad input shares: status exactly 2, an error message containing each of
// `needles` (the file or option, and a word of the problem), and no output file left behind.
void expect_input_error(const CommandResult& r, const fs::path& out, const std::vector<std::string>& needles) {
  EXPECT_EQ(r.status, 2) << "expected exit status 2 (input error); output:\n" << r.output;
  EXPECT_NE(r.output.find("error"), std::string::npos) << "no error message; output:\n" << r.output;
  for (const std::string& n : needles)
    EXPECT_NE(r.output.find(n), std::string::npos) << "message does not mention '" << n << "'; output:\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << out << " was written";
  EXPECT_FALSE(fs::exists(out.string() + ".tmp")) << out << ".tmp was left behind";
  for (const fs::directory_entry& e : fs::directory_iterator(out.parent_path()))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path() << " was left behind";
}

// One OBJ case: `contents` written as `file_name` in a fresh folder `case_name`, rendered, and
// rejected as expect_input_error says, naming the file at `location` (":LINE", or "") and `problem`.
void expect_obj_rejected(const std::string& case_name, const std::string& file_name, const std::string& contents,
                         const std::string& location, const std::string& problem) {
  const fs::path dir = temp_dir(case_name);
  const fs::path mesh = dir / file_name, out = dir / "x.png";
  write_file(mesh, contents);
  expect_input_error(run_raster(render_mesh(mesh, out)), out, {mesh.string() + location, problem});
}

// One texture case: `bytes` written as `file_name` in a fresh folder `case_name`, given to the
// cube by --texture, and rejected, naming the texture and `problem`.
void expect_texture_rejected(const std::string& case_name, const std::string& file_name, const std::string& bytes,
                             const std::string& problem) {
  const fs::path dir = temp_dir(case_name);
  const fs::path texture = dir / file_name, out = dir / "x.png";
  write_file(texture, bytes);
  expect_input_error(run_raster(render_mesh(good_mesh(), out, " --texture " + shell_quoted(texture))), out,
                     {texture.string(), problem});
}

}  // namespace

// ---- OBJ ------------------------------------------------------------------------------------

// Missing file: must be reported before tinyobjloader, which only says "cannot open".
TEST(BadInput, MissingObj) {
  const fs::path dir = temp_dir("missing_obj");
  const fs::path mesh = dir / "no_such_mesh.obj", out = dir / "x.png";
  expect_input_error(run_raster(render_mesh(mesh, out)), out, {mesh.string(), "no such file"});
}

// tinyobjloader reads an unparsable number as 0, so `v 1 x 3` would silently become (1,0,3).
TEST(BadInput, ObjNonNumericCoordinate) {
  expect_obj_rejected("obj_non_numeric", "letters.obj", "v 1 x 3\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ":1", "malformed");
}

// A two-corner face is a line, not a triangle; fan triangulation would make zero triangles of it.
TEST(BadInput, ObjFaceWithTwoVertices) {
  expect_obj_rejected("obj_two_vertex_face", "two.obj", TRIANGLE_VERTICES + std::string("f 1 2\n"), ":4", "fewer than 3");
}

// Vertices but no faces parse cleanly; the renderer would draw an empty image without a word.
TEST(BadInput, ObjWithNoFaces) {
  expect_obj_rejected("obj_no_faces", "points.obj", TRIANGLE_VERTICES, "", "no faces");
}

// Binary bytes (NULs, high bytes, stray newlines) must not crash the line checker or the parser.
TEST(BadInput, ObjBinaryGarbage) {
  const fs::path dir = temp_dir("obj_garbage");
  const fs::path mesh = dir / "garbage.obj", out = dir / "x.png";
  std::string bytes;
  std::uint32_t state = 12345;
  for (int i = 0; i < 4096; ++i) {
    state = state * 1664525u + 1013904223u;  // fixed LCG: the same garbage every run
    bytes.push_back(char(state >> 24));
  }
  write_file(mesh, bytes);
  expect_input_error(run_raster(render_mesh(mesh, out)), out, {mesh.string()});
}

// tinyobjloader does not range-check indices: index 99 of 3 would read past the array.
TEST(BadInput, ObjFaceIndexTooLarge) {
  expect_obj_rejected("obj_index_too_large", "big_index.obj", TRIANGLE_VERTICES + std::string("f 1 2 99\n"),
                      ":4", "out of range");
}

// A relative index -9 with 3 vertices resolves to -6: before the start, a negative array index.
TEST(BadInput, ObjNegativeFaceIndexBeforeStart) {
  expect_obj_rejected("obj_negative_index", "negative_index.obj", TRIANGLE_VERTICES + std::string("f -1 -2 -9\n"),
                      ":4", "out of range");
}

// A relative texture-coordinate index one before the start (-2 with 1 vt) resolves to -1, which
// is exactly how tinyobjloader stores "no texture coordinate": it would silently drop the UVs.
TEST(BadInput, ObjNegativeTexcoordIndexBeforeStart) {
  expect_obj_rejected("obj_negative_vt_index", "negative_vt.obj", TRIANGLE_VERTICES + std::string("vt 0 0\nf 1/1 2/-2 3/1\n"),
                      ":5", "out of range");
}

// tinyobjloader reads an index with atoi, so "3.7" would silently become vertex 3.
TEST(BadInput, ObjFractionalFaceIndex) {
  expect_obj_rejected("obj_fractional_index", "fractional.obj", TRIANGLE_VERTICES + std::string("f 1 2 3.7\n"),
                      ":4", "malformed");
}

// Index 0 is not an OBJ index (they start at 1); the message should say so, not "cannot parse".
TEST(BadInput, ObjZeroFaceIndex) {
  expect_obj_rejected("obj_zero_index", "zero_index.obj", TRIANGLE_VERTICES + std::string("f 0 1 2\n"), ":4", "start at 1");
}

// strtod accepts "nan" but tinyobjloader's own parser does not (it reads 0): the check must
// catch the NaN itself, not rely on the value tinyobjloader stores.
TEST(BadInput, ObjNanPosition) {
  expect_obj_rejected("obj_nan", "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", ":2", "NaN");
}

// Same as NaN for the literal "inf"; a NaN or Inf vertex would poison the bounding box.
TEST(BadInput, ObjInfPosition) {
  expect_obj_rejected("obj_inf", "inf.obj", "v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n", "", "infinite");
}

// 1e39 is finite as a double but overflows float32: the check must be on the stored float.
TEST(BadInput, ObjPositionOverflowsFloat) {
  expect_obj_rejected("obj_float_overflow", "huge.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n", "", "infinite");
}

// ---- .tex -----------------------------------------------------------------------------------

// Found by fuzz_png (fuzz/regressions/png/tga_header_361m_pixels.png): 26 bytes of TGA header
// claiming 361 million pixels, which stb_image would allocate before anything failed; and
// (jpeg_huffman_overflow.jpg) a JPEG whose Huffman table overflows stb_image 2.27's arrays.
// Only PNG goes to stb_image (DESIGN.md: textures are .tex or PNG), as a texture and as a render
// to compare.
const std::string TINY_HUGE_TGA("\x00\x00\x02\x8d\x26\xfb\xd1\x26\x02\x8d\x26\xfb\x07\xd1\x68\x1a"
                                "\x18\x0d\x7f\x2e\xc1\x38\x68\x1a\x18\x0d", 26);
TEST(BadInput, ImageOtherThanPngRefused) {
  expect_texture_rejected("stb_tga", "huge.png", TINY_HUGE_TGA, "not a PNG file");
  expect_texture_rejected("stb_jpeg", "photo.jpg", std::string("\xff\xd8\xff\xe0\x00\x10JFIF\x00", 11), "not a PNG file");
  const fs::path dir = temp_dir("stb_tga_compare");
  const fs::path image = dir / "huge.png", out = dir / "report";
  write_file(image, TINY_HUGE_TGA);
  const CommandResult r = run_raster("compare " + shell_quoted(image) + " " + shell_quoted(image) + " --out " + shell_quoted(out));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(image.string() + ": not a PNG file"), std::string::npos) << r.output;
}

// A PNG header may claim more pixels than its file could hold (8 x 1032 a byte, deflate's
// largest ratio): 10000x10000 in 45 bytes is refused from the header, before any allocation.
const std::string PNG_SIGNATURE("\x89PNG\r\n\x1a\n", 8);
const std::string HUGE_IHDR("\x00\x00\x00\x0dIHDR\x00\x00\x27\x10\x00\x00\x27\x10\x08\x02\x00\x00\x00\x00\x00\x00\x00", 25);
const std::string IEND("\x00\x00\x00\x00IEND\xae\x42\x60\x82", 12);
TEST(BadInput, PngHeaderClaimsMorePixelsThanFileHolds) {
  expect_texture_rejected("png_huge_header", "huge.png", PNG_SIGNATURE + HUGE_IHDR + IEND, "more pixels than a file of 45 bytes");
  const fs::path dir = temp_dir("png_huge_header_compare");
  const fs::path image = dir / "huge.png", out = dir / "report";
  write_file(image, PNG_SIGNATURE + HUGE_IHDR + IEND);
  const CommandResult r = run_raster("compare " + shell_quoted(image) + " " + shell_quoted(image) + " --out " + shell_quoted(out));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(image.string() + ": image header says 10000x10000"), std::string::npos) << r.output;
}

// Found by fuzz_png (fuzz/regressions/png/idat_length_2gib.png): a 1x1 PNG whose second IDAT
// chunk declares 0x5300000c bytes. stb_image grows its buffer to 2 GiB for it before reading, so
// the chunk walk refuses the file first, naming the chunk.
TEST(BadInput, PngChunkLongerThanFile) {
  const std::string ihdr("\x00\x00\x00\x0dIHDR\x00\x00\x00\x01\x00\x00\x00\x01\x08\x06\x00\x00\x00\x1f\x15\xc4\x89", 25);
  const std::string idat_header("\x53\x00\x00\x0cIDAT", 8);
  expect_texture_rejected("png_chunk_too_long", "chunk.png", PNG_SIGNATURE + ihdr + idat_header + std::string(16, 'x'),
                          "PNG chunk IDAT at byte 33 claims 1392508940 bytes");
}

// The header is trusted for the allocation size: reading 4x4x3 bytes from 10 would overrun.
TEST(BadInput, TexHeaderClaimsMoreTexelsThanFileHolds) {
  expect_texture_rejected("tex_short", "short.tex", tex_bytes(4, 4, 3, 10), "holds");
}

// 65536*65536 = 2^32 wraps to 0 in int32, which would pass a "file holds enough" check.
TEST(BadInput, TexSizeOverflowsInt32) {
  expect_texture_rejected("tex_overflow", "overflow.tex", tex_bytes(65536, 65536, 3, 48), "overflow");
}

// A header shorter than 12 bytes: reading the three int32 would read past the end.
TEST(BadInput, TexTruncatedHeader) {
  expect_texture_rejected("tex_truncated_header", "truncated.tex", tex_bytes(4, 4, 3, 0).substr(0, 7), "truncated");
}

// Width 0 makes 0 texels, which "fits" in any file; sampling it would divide or index by zero.
TEST(BadInput, TexZeroWidth) {
  expect_texture_rejected("tex_zero_width", "zero.tex", tex_bytes(0, 4, 3, 48), "positive");
}

// A negative width times a negative height is positive: the sign must be checked per side.
TEST(BadInput, TexNegativeWidthAndHeight) {
  expect_texture_rejected("tex_negative", "negative.tex", tex_bytes(-4, -4, 3, 48), "positive");
}

// ---- PNG ------------------------------------------------------------------------------------

// The extension says PNG, the bytes do not: refused before stb_image, which would try its other
// formats on them.
TEST(BadInput, PngGarbage) {
  expect_texture_rejected("png_garbage", "garbage.png", std::string(256, char(0x5a)), "not a PNG file");
}

// A real PNG cut in the middle: its last chunk claims more bytes than are left.
TEST(BadInput, PngTruncated) {
  const std::string whole = read_file(asset("textures/checker.png"));
  ASSERT_GT(whole.size(), 100u) << "could not read " << asset("textures/checker.png");
  expect_texture_rejected("png_truncated", "cut.png", whole.substr(0, whole.size() / 2), "truncated or corrupt");
}

// ---- options --------------------------------------------------------------------------------

// A misspelt mode must not fall back to a default mode.
TEST(BadInput, UnknownMode) {
  const fs::path dir = temp_dir("unknown_mode");
  const fs::path out = dir / "x.png";
  const CommandResult r = run_raster("render --backend cpu --mode facetted --mesh " + shell_quoted(good_mesh()) +
                                     " --out " + shell_quoted(out));
  expect_input_error(r, out, {"--mode", "unknown mode", "facetted"});
}

// A zero-sized framebuffer is an empty allocation and a division by zero in the aspect ratio.
TEST(BadInput, Size0x0) {
  const fs::path dir = temp_dir("size_0x0");
  const fs::path out = dir / "x.png";
  expect_input_error(run_raster(render_mesh(good_mesh(), out, " --size 0x0")), out, {"--size", "outside"});
}

// Only one side zero: a check on width*height > 0 would catch it, one on width alone would not.
TEST(BadInput, Size0x100) {
  const fs::path dir = temp_dir("size_0x100");
  const fs::path out = dir / "x.png";
  expect_input_error(run_raster(render_mesh(good_mesh(), out, " --size 0x100")), out, {"--size", "outside"});
}

// 10^10 pixels: the allocation would fail (or be killed), and fixed-point sample positions overflow.
TEST(BadInput, SizeTooLarge) {
  const fs::path dir = temp_dir("size_huge");
  const fs::path out = dir / "x.png";
  expect_input_error(run_raster(render_mesh(good_mesh(), out, " --size 100000x100000")), out,
                     {"--size", "outside"});
}

// std::stoi on "abc" throws std::invalid_argument: it must become a usage message, not a crash.
TEST(BadInput, SizeNotNumbers) {
  const fs::path dir = temp_dir("size_abc");
  const fs::path out = dir / "x.png";
  expect_input_error(run_raster(render_mesh(good_mesh(), out, " --size abc")), out, {"--size", "expected WIDTHxHEIGHT"});
}

// ---- scene files ----------------------------------------------------------------------------

namespace {
// A valid one-object scene, with `object_extra` added to the object and `top_extra` at top level.
std::string scene_json(const std::string& object_extra = "", const std::string& top_extra = "") {
  return "{" + top_extra + "\"objects\": [{\"mesh\": \"" + good_mesh() + "\"" + object_extra + "}]}";
}

// One scene case: `contents` written as scene.json in a fresh folder `case_name`, rendered, and
// rejected, naming the scene file and each of `needles` (the key's path, the problem).
void expect_scene_rejected(const std::string& case_name, const std::string& contents, std::vector<std::string> needles) {
  const fs::path dir = temp_dir(case_name);
  const fs::path scene = dir / "scene.json", out = dir / "x.png";
  write_file(scene, contents);
  needles.insert(needles.begin(), scene.string());
  expect_input_error(run_raster(render_scene(scene, out)), out, needles);
}
}  // namespace

// A misspelt top-level key would otherwise silently keep the default it meant to override.
TEST(BadInput, SceneUnknownTopLevelKey) {
  expect_scene_rejected("scene_unknown_top", scene_json("", "\"backgrund\": [1, 0, 0], "), {"backgrund", "unknown key"});
}

// Nested keys need their full path in the message, or the user cannot find which object.
TEST(BadInput, SceneUnknownNestedKey) {
  expect_scene_rejected("scene_unknown_nested", scene_json(", \"scal\": 2"), {"objects[0].scal", "unknown key"});
}

// nlohmann::json's get<int>() on a string throws type_error: it must be a message, not a crash.
TEST(BadInput, SceneWidthAsString) {
  expect_scene_rejected("scene_width_string", scene_json("", "\"window\": {\"width\": \"640\", \"height\": 360}, "),
                        {"window.width", "integer"});
}

// Found by fuzz_scene (fuzz/regressions/scene/): a number beyond double makes nlohmann::json
// throw out_of_range rather than parse_error; it was reported without naming the file.
TEST(BadInput, SceneNumberBeyondDouble) {
  expect_scene_rejected("scene_number_overflow", scene_json("", "\"window\": {\"width\": 5e6096, \"height\": 360}, "),
                        {"invalid JSON", "number overflow"});
}

// The same through a scene-set file, which shares the reader.
TEST(BadInput, SceneSetNumberBeyondDouble) {
  const fs::path dir = temp_dir("set_number_overflow");
  const fs::path set = dir / "set.json", out = dir / "report";
  write_file(set, R"({"angles": [1e999], "scenes": [{"name": "a"}]})");
  const CommandResult r = run_raster("compare --backends cpu,cpu --set " + shell_quoted(set) + " --out " + shell_quoted(out));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(set.string() + ": invalid JSON"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "report.json"));
}

// Two numbers for a vec3: indexing j[2] of a 2-element const array is undefined behaviour.
TEST(BadInput, SceneTranslationWithTwoNumbers) {
  expect_scene_rejected("scene_translation2", scene_json(", \"translation\": [1, 2]"),
                        {"objects[0].translation", "3 numbers"});
}

// 2^64-1 is stored unsigned by the JSON parser; read as a signed integer it wraps to -1, which
// is a valid draw order, so the scene would render with a silently changed order.
TEST(BadInput, SceneDrawOrderBeyondInt64) {
  expect_scene_rejected("scene_draw_order_huge", scene_json(", \"draw_order\": 18446744073709551615"),
                        {"objects[0].draw_order", "out of range"});
}

// A trailing comma is valid in many JSON-ish formats but not JSON; the parser throws.
TEST(BadInput, SceneInvalidJson) {
  expect_scene_rejected("scene_invalid_json", "{\"objects\": [{\"mesh\": \"" + good_mesh() + "\",}]", {"invalid JSON"});
}

// Scale 0 parses fine and only fails when the model matrix is inverted for lighting.
TEST(BadInput, SceneScaleZeroIsNotInvertible) {
  const fs::path dir = temp_dir("scene_scale0");
  const fs::path scene = dir / "scene.json", out = dir / "x.png";
  write_file(scene, scene_json(", \"scale\": 0"));
  expect_input_error(run_raster(render_scene(scene, out)), out, {"cube.obj", "not invertible", "scale component"});
}

// eye == target gives lookAt a zero view direction: a NaN matrix that used to draw nothing and
// blame the guard band. It is an input error naming the key.
TEST(BadInput, SceneEyeEqualsTarget) {
  expect_scene_rejected("scene_eye_target", scene_json("", "\"camera\": {\"eye\": [1, 2, 3], \"target\": [1, 2, 3]}, "),
                        {"camera.eye", "equals camera.target"});
}

// up along the view direction leaves lookAt no horizontal axis (cross product zero): NaN again.
// Tricky: up opposite to the view direction, and up nearly (1e-8 rad) parallel, fail the same way.
TEST(BadInput, SceneUpParallelToViewDirection) {
  for (const char* up : {"[0, 0, -3]", "[0, 0, 5]", "[0.00000001, 0, 1]"})
    expect_scene_rejected("scene_up_parallel", scene_json("", std::string("\"camera\": {\"up\": ") + up + "}, "),
                          {"camera.up", "parallel to the view direction"});
  expect_scene_rejected("scene_up_zero", scene_json("", "\"camera\": {\"up\": [0, 0, 0]}, "), {"camera.up", "zero"});
}

// Positive control for the camera checks: a tilted up (not perpendicular to the view
// direction) and an eye far from the target are valid.
TEST(BadInput, PositiveControlTiltedUpRenders) {
  const fs::path dir = temp_dir("control_tilted_up");
  const fs::path scene = dir / "scene.json", out = dir / "x.png";
  write_file(scene, scene_json("", "\"camera\": {\"eye\": [0, 0, 100000], \"up\": [0, 1, 1], \"near\": 99990, \"far\": 100010}, "));
  const CommandResult r = run_raster(render_scene(scene, out) + " --size 64x36");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out)) << r.output;
}

// A mesh in millimetres: scale 1e-7 has |det| = 1e-21, which the old absolute test (1e-12)
// refused. The test is relative to the matrix's own scale now, so it renders, and with a
// camera of the same scale it covers as many pixels as scale 1 with a camera of scale 1.
TEST(BadInput, TinyAndHugeUniformScalesRender) {
  auto covered = [](float scale) {
    Scene s = one_object_scene(asset("meshes/cube.obj"), "", 64, 36);
    s.objects[0].scale = glm::vec3(scale);
    s.objects[0].angle_deg = 30.0f;
    s.camera.bottom = -1.5f * scale, s.camera.top = 1.5f * scale;
    s.camera.eye.z = 10.0f * scale, s.camera.near = 8.0f * scale, s.camera.far = 12.0f * scale;
    const RenderResult r = render_cpu(load_scene(s), Mode::faceted, 0.0f);
    size_t n = 0;
    for (std::uint32_t id : r.framebuffer.id) n += id != ID_NONE;
    return n;
  };
  const size_t reference = covered(1.0f);
  EXPECT_GT(reference, 100u);
  EXPECT_EQ(covered(1e-7f), reference);
  EXPECT_EQ(covered(1e-6f), reference);
  EXPECT_EQ(covered(1e6f), reference);
}

// A matrix singular relative to its own scale is still refused: one scale component 0, or a
// component so small (1e-39, subnormal) that the inverse overflows float32.
TEST(BadInput, SingularMatricesAreRefused) {
  EXPECT_NE(singular_matrix_problem(glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0, 0), glm::vec3(0, 0, 1))), "");
  EXPECT_NE(singular_matrix_problem(glm::mat3(glm::vec3(1, 0, 0), glm::vec3(1, 1e-7f, 0), glm::vec3(0, 0, 1))), "");
  EXPECT_NE(singular_matrix_problem(glm::mat3(1e-39f)), "");
  EXPECT_EQ(singular_matrix_problem(glm::mat3(1e-7f)), "");
  EXPECT_EQ(singular_matrix_problem(glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 1e-3f, 0), glm::vec3(0, 0, 1e3f))), "");
}

// ---- positive controls ----------------------------------------------------------------------

// The same command shape with a valid hand-made mesh succeeds: the harness can see success.
TEST(BadInput, PositiveControlValidObjRenders) {
  const fs::path dir = temp_dir("control_obj");
  const fs::path mesh = dir / "triangle.obj", out = dir / "x.png";
  write_file(mesh, std::string(TRIANGLE_VERTICES) + "f 1 2 3\n");
  const CommandResult r = run_raster(render_mesh(mesh, out));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out)) << r.output;
  EXPECT_GT(fs::exists(out) ? fs::file_size(out) : 0, 8u);
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}

// A valid .tex made by the same writer as the bad ones, and a whole PNG, are accepted.
TEST(BadInput, PositiveControlValidTexturesRender) {
  const fs::path dir = temp_dir("control_tex");
  const fs::path tex = dir / "good.tex", png = dir / "good.png";
  write_file(tex, tex_bytes(4, 4, 3, 48));
  write_file(png, read_file(asset("textures/checker.png")));
  for (const fs::path& texture : {tex, png}) {
    const fs::path out = dir / (texture.stem().string() + texture.extension().string().substr(1) + ".png");
    const CommandResult r = run_raster(render_mesh(good_mesh(), out, " --texture " + shell_quoted(texture)));
    EXPECT_EQ(r.status, 0) << texture << ": " << r.output;
    EXPECT_TRUE(fs::is_regular_file(out)) << texture << ": " << r.output;
  }
}

// A valid scene file from the same template as the bad ones, with a valid --size, renders.
TEST(BadInput, PositiveControlValidSceneRenders) {
  const fs::path dir = temp_dir("control_scene");
  const fs::path scene = dir / "scene.json", out = dir / "x.png";
  write_file(scene, scene_json(", \"scale\": 1.5, \"translation\": [0.1, 0, 0]",
                               "\"window\": {\"width\": 320, \"height\": 180}, "));
  const CommandResult r = run_raster(render_scene(scene, out) + " --size 160x90");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out)) << r.output;
}
