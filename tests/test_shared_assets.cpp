// The real meshes of ../shared/assets (SOURCES.md), loaded and rendered in every mode through the
// library. Counts are SOURCES.md's; each mesh covers a loader path the project's own assets do
// not (mtl textures in ../textures, no normals, quads, no UVs). A missing shared folder is a
// failure that says where it looked, never a skip: CI must not go green by not testing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "test_support.h"

namespace fs = std::filesystem;

namespace {

fs::path shared_dir() { return ro::shared_asset_dir(); }

std::string where_we_looked() {
  return fs::absolute(shared_dir()).lexically_normal().string() +
         " (RASTER_SHARED_ASSET_DIR at build time, or RASTER_SHARED_ASSETS at run time)";
}

struct Expected {
  const char* mesh;            // under meshes/
  const char* texture;         // under textures/; "" = none given (the .mtl's, if any)
  size_t file_positions;       // `v` lines (SOURCES.md "v")
  size_t triangles;            // after fan triangulation (SOURCES.md "tris")
  bool normals_computed;       // the file has no vn
  bool has_uvs;
  const char* mtl_texture;     // file name the .mtl's map_Kd must resolve to, "" = no .mtl texture
  int texture_side;            // expected texture width = height, 0 = no texture
};

// Loads one mesh as the only object of a small scene. Fails the test (not skips) when the shared
// folder or a file is missing, naming where it looked.
std::optional<ro::LoadedScene> load_or_fail(const Expected& e) {
  const fs::path dir = shared_dir();
  if (!fs::is_directory(dir)) {
    ADD_FAILURE() << "shared assets folder not found: looked in " << where_we_looked();
    return std::nullopt;
  }
  const fs::path mesh = dir / "meshes" / e.mesh;
  if (!fs::is_regular_file(mesh)) {
    ADD_FAILURE() << "shared asset missing: " << mesh.string() << " (shared folder: " << where_we_looked() << ")";
    return std::nullopt;
  }
  const std::string texture = *e.texture ? (dir / "textures" / e.texture).string() : "";
  try {
    return ro::load_scene(ro::test::one_object_scene(mesh.string(), texture));
  } catch (const std::exception& ex) {
    ADD_FAILURE() << "loading " << mesh.string() << " failed: " << ex.what();
    return std::nullopt;
  }
}

void check_mesh(const ro::LoadedScene& loaded, const Expected& e) {
  ASSERT_EQ(loaded.objects.size(), 1u);
  const ro::LoadedObject& object = loaded.objects[0];
  const ro::Mesh& mesh = *object.mesh;
  EXPECT_EQ(mesh.file_positions, e.file_positions);
  EXPECT_EQ(mesh.triangles.size(), e.triangles);
  EXPECT_EQ(mesh.normals_computed, e.normals_computed);
  EXPECT_EQ(mesh.has_uvs, e.has_uvs);
  EXPECT_EQ(mesh.positions.size(), mesh.normals.size());
  EXPECT_EQ(mesh.positions.size(), mesh.uvs.size());
  for (const glm::vec3& n : mesh.normals) {
    const float len = glm::length(n);
    ASSERT_TRUE(std::isfinite(len) && (len == 0.0f || std::fabs(len - 1.0f) < 1e-4f))
        << "normal of length " << len;
  }
  // Normalised to a 1.2-unit box centred at the origin (DESIGN.md seed default).
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 extent = hi - lo;
  EXPECT_NEAR(std::max(extent.x, std::max(extent.y, extent.z)), ro::NORMALISED_MESH_SIZE, 1e-4f);

  if (*e.mtl_texture) {
    // SOURCES.md: map_Kd holds a bare name and the file lives in ../textures/.
    EXPECT_EQ(fs::path(mesh.material_texture).filename().string(), e.mtl_texture)
        << "material_texture = '" << mesh.material_texture << "'";
    EXPECT_TRUE(fs::is_regular_file(mesh.material_texture)) << mesh.material_texture;
    ASSERT_TRUE(object.texture) << "the .mtl's texture was not loaded";
    EXPECT_EQ(object.texture->path, mesh.material_texture);
  }
  if (e.texture_side) {
    ASSERT_TRUE(object.texture) << "no texture loaded";
    EXPECT_EQ(object.texture->width, e.texture_side);
    EXPECT_EQ(object.texture->height, e.texture_side);
    EXPECT_EQ(object.texture->rgb.size(), size_t(e.texture_side) * size_t(e.texture_side) * 3);
  } else {
    EXPECT_FALSE(object.texture) << "unexpected texture " << object.texture->path;
  }
}

// Renders every mode and checks what must hold for any real mesh.
void check_renders(const ro::LoadedScene& loaded, float angle_deg) {
  const size_t triangles = loaded.objects[0].mesh->triangles.size();
  const std::uint32_t background = ro::pack_rgb(loaded.scene.background);
  std::optional<size_t> filled_back_facing, filled_degenerate;
  for (int m = 0; m < ro::MODE_COUNT; ++m) {
    const ro::Mode mode = static_cast<ro::Mode>(m);
    SCOPED_TRACE(std::string("mode ") + std::string(ro::mode_name(mode)) + ", angle " + std::to_string(angle_deg));
    const ro::RenderResult r = ro::render_cpu(loaded, mode, angle_deg);
    const ro::Framebuffer& fb = r.framebuffer;
    ASSERT_EQ(fb.width, loaded.scene.width);
    ASSERT_EQ(fb.height, loaded.scene.height);

    size_t coloured = 0, with_id = 0, bad_depth = 0, bad_id = 0;
    for (size_t i = 0; i < fb.colour.size(); ++i) {
      coloured += fb.colour[i] != background;
      with_id += fb.id[i] != ro::ID_NONE;
      bad_id += fb.id[i] != ro::ID_NONE && fb.id[i] >= triangles;
      bad_depth += !(std::isfinite(fb.depth[i]) && fb.depth[i] >= 0.0f && fb.depth[i] <= 1.0f);
    }
    EXPECT_GT(coloured, 0u) << "every pixel is the background";
    EXPECT_GT(with_id, 0u) << "no pixel has a triangle id";  // wireframe sets ids too
    EXPECT_EQ(bad_id, 0u) << "ids beyond the triangle count";
    EXPECT_EQ(bad_depth, 0u) << "depth values that are not finite or outside [0,1]";

    const ro::RenderStats& s = r.stats;
    EXPECT_EQ(s.triangles, triangles);
    EXPECT_EQ(s.vertices, loaded.objects[0].mesh->file_positions);
    EXPECT_LE(s.culled(), s.triangles);
    EXPECT_LE(s.culled(), s.triangles);
    EXPECT_GT(s.culled_back_facing, 0u) << "a closed or curved mesh has back faces";
    EXPECT_LT(s.culled(), s.triangles) << "nothing was drawn";
    EXPECT_EQ(s.clipped_guard_band, 0u) << "a normalised mesh is well inside the guard band";

    // Culling is decided before the mode is looked at, so it is the same in every mode
    // (DESIGN.md: culled and counted in every mode, wireframe included).
    if (!filled_back_facing) {
      filled_back_facing = s.culled_back_facing, filled_degenerate = s.culled_degenerate;
    } else {
      EXPECT_EQ(s.culled_back_facing, *filled_back_facing);
      EXPECT_EQ(s.culled_degenerate, *filled_degenerate);
    }
  }
}

void run_case(const Expected& e) {
  const std::optional<ro::LoadedScene> loaded = load_or_fail(e);
  if (!loaded) return;
  check_mesh(*loaded, e);
  for (float angle : {0.0f, 37.0f}) check_renders(*loaded, angle);
}

}  // namespace

// The folder itself, so a missing checkout of shared/ is one clear failure at the top.
TEST(SharedAssets, FolderExists) {
  EXPECT_TRUE(fs::is_directory(shared_dir())) << "shared assets folder not found: looked in " << where_we_looked();
}

// The largest mesh with every attribute; an open boundary, so back faces show through the hole.
TEST(SharedAssets, Ogre) {
  run_case({"ogre.obj", "ogre.png", 19985, 39856, false, true, "", 1024});
}

// No texture given: it must come from spot.mtl's bare map_Kd, found in ../textures/. UVs leave
// [0,1] slightly, so the sampler's wrap/clamp policy is exercised.
TEST(SharedAssets, SpotTextureFromMtl) {
  run_case({"spot.obj", "", 2930, 5856, false, true, "spot_texture.png", 1024});
}

// No vn at all: normals are averaged from the faces; a 2048^2 texture.
TEST(SharedAssets, BlubComputedNormals) {
  run_case({"blub.obj", "blub.png", 7106, 14208, true, true, "", 2048});
}

// 789 triangles + 1355 quads = 3499 triangles; three index streams that differ; an RGBA texture
// (alpha dropped) from its .mtl.
TEST(SharedAssets, TableQuadsAndRgbaTexture) {
  run_case({"table_long_decorated_C.obj", "", 1881, 3499, false, true, "dungeon_texture.png", 1024});
}

// Positions only: no UVs (texture modes draw white) and no normals; the most triangles.
TEST(SharedAssets, NefertitiNoUvsNoNormals) {
  run_case({"nefertiti.obj", "", 35002, 70000, true, false, "", 0});
}
