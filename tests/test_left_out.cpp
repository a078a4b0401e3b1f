// The left-out items as data (frame/left_out.h): every item --explain can print names the one
// field a backend reads to skip it and the proof in docs/numerics.md; the plan lists an item
// exactly when it clears that field; and every field is read by a backend's code. (The gpu's own
// choices are checked against its frames in tests/gpu/gpu_leave_out_test.cpp.)
#include <gtest/gtest.h>

#include <filesystem>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "frame_plan.h"
#include "frame_plan_scenes.h"
#include "left_out.h"
#include "test_support.h"

namespace ro {
namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool is_plan_omission(Omission o) { return o <= Omission::barycentrics; }

// "FramePlan::depth_test" -> {"FramePlan", "depth_test"}.
std::pair<std::string, std::string> split_field(const std::string& field) {
  const std::size_t colons = field.find("::");
  if (colons == std::string::npos) return {"", ""};
  return {field.substr(0, colons), field.substr(colons + 2)};
}

// Whether `line` reads member `name` of one of `objects` ("plan." ...): the name ends there, and
// what follows is not an assignment.
bool reads_member(const std::string& line, const std::vector<std::string>& objects, const std::string& name) {
  auto ident = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
  for (const std::string& object : objects) {
    const std::string access = object + name;
    for (std::size_t at = line.find(access); at != std::string::npos; at = line.find(access, at + 1)) {
      if (at > 0 && (ident(line[at - 1]) || line[at - 1] == '.')) continue;  // "xplan." or "f.plan." for "plan."
      std::size_t after = at + access.size();
      if (after < line.size() && ident(line[after])) continue;
      while (after < line.size() && line[after] == ' ') ++after;
      const bool assigned = after < line.size() && line[after] == '=' && (after + 1 >= line.size() || line[after + 1] != '=');
      if (!assigned) return true;
    }
  }
  return false;
}

TEST(LeftOut, EveryItemNamesOneFieldAndItsProofInNumerics) {
  const std::string numerics = read_text(std::filesystem::path(RASTER_SOURCE_DIR) / "docs/numerics.md");
  ASSERT_FALSE(numerics.empty());
  std::set<std::string> items;
  for (std::size_t k = 0; k < OMISSION_COUNT; ++k) {
    const OmissionInfo& o = omissions()[k];
    EXPECT_EQ(std::size_t(o.id), k) << o.item << ": the table is in the enum's order";
    EXPECT_TRUE(items.insert(o.item).second) << o.item << ": printed twice";
    const auto [owner, name] = split_field(o.field);
    EXPECT_TRUE(owner == "FramePlan" || owner == "GpuFrameChoices") << o.item << ": " << o.field;
    FramePlan plan;
    EXPECT_EQ(plan_field(plan, o.id) != nullptr, is_plan_omission(o.id)) << o.item;
    // The proof: `row "X"` is a row of numerics.md's "Leaving out" table, `"Y"` a bold paragraph.
    const std::string proof = o.proof;
    int rows = 0;
    for (std::size_t open = proof.find('"'); open != std::string::npos; open = proof.find('"', open + 1)) {
      const std::size_t close = proof.find('"', open + 1);
      ASSERT_NE(close, std::string::npos) << o.item << ": " << proof;
      const std::string text = proof.substr(open + 1, close - open - 1);
      const bool row = open >= 4 && proof.compare(open - 4, 4, "row ") == 0;
      rows += row;
      const std::string want = row ? "\n| " + text + " |" : "**" + text + "**";
      EXPECT_NE(numerics.find(want), std::string::npos) << o.item << ": docs/numerics.md has no " << want;
      open = close;
    }
    EXPECT_EQ(rows, 1) << o.item << ": one table row proves it";
  }
}

// The field is read (not only set) somewhere in cpu/, gpu/ or vk_raster/: a member access that is
// not an assignment, outside choice_field()'s pointers.
TEST(LeftOut, EveryFieldIsReadByABackend) {
  std::vector<std::pair<std::string, std::string>> sources;
  for (const char* dir : {"cpu", "gpu", "vk_raster"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::filesystem::path(RASTER_SOURCE_DIR) / dir))
      if (e.path().extension() == ".cpp" || e.path().extension() == ".h")
        sources.emplace_back(e.path().lexically_relative(RASTER_SOURCE_DIR).string(), read_text(e.path()));
  ASSERT_GT(sources.size(), 20u);
  for (const OmissionInfo& o : omissions()) {
    const auto [owner, name] = split_field(o.field);
    const std::vector<std::string> objects =
        owner == "FramePlan" ? std::vector<std::string>{"plan.", "p.", "f.plan."} : std::vector<std::string>{"c.", "choices.", "f.choices."};
    std::string where;
    for (const auto& [path, text] : sources) {
      std::istringstream lines(text);
      for (std::string line; std::getline(lines, line);)
        if (line.find("return &") == std::string::npos && reads_member(line, objects, name)) where = path;
    }
    EXPECT_FALSE(where.empty()) << o.item << ": no backend reads " << o.field;
  }
}

// The plan lists an item exactly when its field is cleared, and explain() prints each once.
TEST(LeftOut, ThePlanListsAnItemExactlyWhenItClearsItsField) {
  std::size_t frames = 0, listed = 0;
  for (const test::PlanCase& c : test::plan_cases(false)) {
    const LoadedScene loaded = load_scene(c.scene);
    for (int m = 0; m < MODE_COUNT; ++m)
      for (const FrameOutputs& outputs : {FrameOutputs::all(), FrameOutputs::colour_only()}) {
        FramePlan plan = plan_frame(loaded, Mode(m), 37.0f, outputs, false);
        const std::string what = c.name + " " + std::string(mode_name(Mode(m)));
        std::set<Omission> in_list;
        for (const LeftOut& l : plan.left_out) {
          EXPECT_TRUE(is_plan_omission(l.what)) << what << ": " << l.item;
          EXPECT_EQ(l.item, omission(l.what).item) << what;
          EXPECT_TRUE(in_list.insert(l.what).second) << what << ": " << l.item << " twice";
        }
        for (std::size_t k = 0; k < OMISSION_COUNT; ++k) {
          if (bool* field = plan_field(plan, Omission(k))) {
            EXPECT_EQ(!*field, in_list.count(Omission(k)) == 1) << what << ": " << omissions()[k].item;
          }
        }
        const std::string explained = explain(plan);
        for (const LeftOut& l : plan.left_out)
          EXPECT_NE(explained.find("left out: " + l.item + ": " + l.reason + "\n"), std::string::npos) << what;
        listed += plan.left_out.size();
        ++frames;
      }
  }
  EXPECT_GT(frames, 50u);
  EXPECT_GT(listed, frames * 3);
}

// What `raster render --explain` prints is the catalogue's items, on the cpu and the gpu.
TEST(LeftOut, ExplainPrintsOnlyCataloguedItems) {
  std::set<std::string> items;
  for (const OmissionInfo& o : omissions()) items.insert(o.item);
  std::set<std::string> printed;
  for (const char* backend : {"cpu", "gpu"})
    for (const char* args : {"--mode faceted --mesh " RASTER_ASSET_DIR "/meshes/cube.obj", "--mode texture-smooth",
                             "--mode multi-object", "--mode wireframe"}) {
      const auto r = test::run_raster(std::string("render --backend ") + backend + " --size 160x96 --explain " + args +
                                      " --out " + (test::temp_dir("left_out_explain") / "f.png").string());
      ASSERT_EQ(r.status, 0) << r.output;
      const std::string marker = ": left out: ";
      for (std::size_t at = r.output.find(marker); at != std::string::npos; at = r.output.find(marker, at + 1)) {
        const std::size_t start = at + marker.size(), end = r.output.find(": ", start);
        const std::string item = r.output.substr(start, end - start);
        if (item.rfind("nothing", 0) == 0) continue;
        EXPECT_EQ(items.count(item), 1u) << backend << " " << args << " printed an item not in left_out.h: " << item;
        printed.insert(item);
      }
    }
  EXPECT_GE(printed.size(), 15u);  // the plan's and the gpu's, both printed
}

}  // namespace
}  // namespace ro
