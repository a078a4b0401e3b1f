// The committed assets are the generator's current output, and they load as documented.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "mesh.h"
#include "test_support.h"

namespace ro {
namespace {

std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Assets, CommittedFilesMatchTheGenerator) {
  // A hand edit of a generated file (or a generator change without regenerating) fails here.
  const auto dir = test::temp_dir("assets");
  const auto r = test::run_command(std::string(RASTER_MAKE_ASSETS) + " " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"meshes/cube.obj", "meshes/torus_knot.obj", "textures/checker.tex", "textures/checker.png"}) {
    const std::string generated = bytes_of(dir / f);
    EXPECT_FALSE(generated.empty()) << f;
    EXPECT_EQ(generated, bytes_of(test::asset(f))) << f << " differs from the generator's output";
  }
}

TEST(Assets, CommittedStiffFilesMatchTheirGenerator) {
  // The stiff set's exact meshes are only exact as generated: a hand edit that moved a vertex
  // off its dyadic grid would silently turn a tie into a non-tie.
  const auto dir = test::temp_dir("stiff_assets");
  const auto r = test::run_command(std::string(RASTER_MAKE_STIFF_ASSETS) + " " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  size_t files = 0;
  for (const char* folder : {"meshes/stiff", "textures/stiff"})
    for (const auto& entry : std::filesystem::directory_iterator(dir / folder)) {
      const std::string f = std::string(folder) + "/" + entry.path().filename().string();
      EXPECT_EQ(bytes_of(entry.path()), bytes_of(test::asset(f))) << f << " differs from the generator's output";
      ++files;
    }
  EXPECT_EQ(files, 11u);
  // And nothing committed there that the generator no longer writes.
  for (const char* folder : {"meshes/stiff", "textures/stiff"})
    for (const auto& entry : std::filesystem::directory_iterator(test::asset(folder)))
      EXPECT_TRUE(std::filesystem::exists(dir / folder / entry.path().filename())) << entry.path();
}

TEST(Assets, CubeHas24VerticesWithNormalsAndUvs) {
  const Mesh cube = load_obj(test::asset("meshes/cube.obj"));
  EXPECT_EQ(cube.file_positions, 24u);
  EXPECT_EQ(cube.positions.size(), 24u);
  EXPECT_EQ(cube.triangles.size(), 12u);
  EXPECT_FALSE(cube.normals_computed);
  EXPECT_TRUE(cube.has_uvs);
  // Normalised to a 1.2 box centred at the origin.
  for (const glm::vec3& p : cube.positions)
    for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(std::fabs(p[i]), 0.6f);
}

TEST(Assets, TorusKnotIsCurvedWithNormalsAndUvs) {
  const Mesh knot = load_obj(test::asset("meshes/torus_knot.obj"));
  EXPECT_EQ(knot.triangles.size(), 8192u);
  EXPECT_FALSE(knot.normals_computed);
  EXPECT_TRUE(knot.has_uvs);
  // Every file normal points away from the triangle it belongs to's inside: outward, matching
  // the counter-clockwise winding seen from outside.
  int agree = 0;
  for (const glm::uvec3& t : knot.triangles) {
    const glm::vec3 face = glm::cross(knot.positions[t.y] - knot.positions[t.x], knot.positions[t.z] - knot.positions[t.x]);
    agree += glm::dot(face, knot.normals[t.x] + knot.normals[t.y] + knot.normals[t.z]) > 0.0f;
  }
  EXPECT_EQ(agree, 8192);
}

}  // namespace
}  // namespace ro
