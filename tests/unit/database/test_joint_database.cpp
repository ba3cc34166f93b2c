// The joint database: the shipped data files hold the families and sizes the project promises
// (the paper's joints among them) without a problem, entries are found by family and size or by
// name, and a bad file is rejected entry by entry with its file, line and field.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "database/joint_database.hpp"
#include "../../support/deck_test_support.hpp"

using namespace database;

namespace {

std::string all(const std::vector<DatabaseProblem>& problems) {
  std::string s;
  for (const auto& p : problems) s += p.to_string() + "\n";
  return s;
}

}  // namespace

TEST(JointDatabase, ShippedFilesHoldEveryPromisedJoint) {
  std::vector<DatabaseProblem> problems;
  const JointDatabase db = JointDatabase::load(JointDatabase::default_folder(), problems);
  EXPECT_TRUE(problems.empty()) << all(problems);
  for (const char* size : {"M5", "M6", "M8", "M10"}) EXPECT_NE(db.find(JointFamily::bolt, size), nullptr) << size;
  for (const char* size : {"M5", "M6"}) EXPECT_NE(db.find(JointFamily::screw, size), nullptr) << size;
  for (const char* size : {"3", "4", "5", "6", "7"}) {
    const JointEntry* weld = db.find(JointFamily::weld, size);
    ASSERT_NE(weld, nullptr) << size;
    ASSERT_TRUE(weld->weld && weld->material);  // a nugget and its material
    EXPECT_DOUBLE_EQ(weld->weld->nugget_diameter, std::stod(size));
    EXPECT_LT(weld->weld->haz_failure_factor, 1.0);  // the heat-affected ring fails earlier
  }
  // The paper's joints (Sections 4.2-4.3): the rigid bolt with FS = 0.1, the screw meshed finer.
  const JointEntry* bolt = db.find("BOLT-m6");
  const JointEntry* screw = db.find("screw-M6");
  ASSERT_NE(bolt, nullptr);
  ASSERT_NE(screw, nullptr);
  EXPECT_DOUBLE_EQ(bolt->spg.fs, 0.1);
  EXPECT_LT(screw->spacing_at(Resolution::medium), bolt->spacing_at(Resolution::medium));
  EXPECT_GT(screw->attachment.thread_engagement, 0.0);
  EXPECT_GT(bolt->fastener->nut_height, 0.0);
  EXPECT_EQ(screw->fastener->nut_height, 0.0);
  // Both touch the sheets through contact, their shanks in clearance holes (a tie stays for comparison).
  EXPECT_EQ(bolt->attachment.hole, Attachment::Hole::contact);
  EXPECT_EQ(screw->attachment.hole, Attachment::Hole::contact);
  EXPECT_GT(bolt->fastener->hole_diameter, bolt->fastener->shank_diameter);
  EXPECT_GT(screw->fastener->clearance_diameter, screw->fastener->shank_diameter);
}

TEST(JointDatabase, BadEntriesAreNamedByFileLineAndField) {
  keyword::testing::TempDir dir;
  dir.write("bolt.toml",
            "schema = 1\nfamily = \"bolt\"\n"
            "[[joint]]\nsize = \"M6\"\n"
            "fastener = { shank_diameter = 6.0, hole_diameter = 6.6, head_diameter = 10.0, head_height = 4.0, nut_diameter = 10.0, "
            "nut_height = 5.2, density = 7.85e-3 }\n"
            "patch = { spg_radius = 6.5, solid_radius = 9.5, coupling_band = 1.0 }\n"
            "spacing = { coarse = 0.5, medium = 0.35, fine = 0.25 }\n"
            "[[joint]]\nsize = \"M8\"\n"                                                     // line 8
            "fastener = { shank_diameter = 8.0, hole_diameter = 9.0, head_diameter = 13.0, head_height = 5.3, nut_diameter = 13.0, "
            "nut_height = 6.8, density = 7.85e-3 }\n"
            "patch = { spg_radius = -1.0, solid_radius = 12.5, coupling_band = 1.2 }\n"      // line 11
            "spacing = { coarse = 0.6, medium = 0.45, fine = 0.3, finest = 0.1 }\n"          // line 12
            "spg = { dx = 1.5, kernel = 1, fs = 0.1 }\n"                                     // line 13
            "[[joint]]\nsize = \"m6\"\n"                                                     // line 15: twice
            "fastener = { shank_diameter = 6.0, hole_diameter = 6.6, head_diameter = 10.0, head_height = 4.0, nut_diameter = 10.0, "
            "nut_height = 5.2, density = 7.85e-3 }\n"
            "patch = { spg_radius = 6.5, solid_radius = 9.5, coupling_band = 1.0 }\n"
            "spacing = { coarse = 0.5, medium = 0.35, fine = 0.25 }\n");
  dir.write("weld.toml", "schema = 1\nfamily = \"weld\"\n[[joint]\n");  // a syntax error on line 3
  std::vector<DatabaseProblem> problems;
  const JointDatabase db = JointDatabase::load(dir.path(), problems);
  const std::string text = all(problems);
  const std::string bolt = (dir.path() / "bolt.toml").string(), weld = (dir.path() / "weld.toml").string();
  EXPECT_NE(text.find(bolt + ":11: error: joint[2].patch.spg_radius: must be positive"), std::string::npos) << text;
  EXPECT_NE(text.find(bolt + ":12: error: joint[2].spacing.finest: unknown key"), std::string::npos) << text;
  EXPECT_NE(text.find(bolt + ":13: error: joint[2].spg.kernel: must be 0 or 2"), std::string::npos) << text;
  EXPECT_NE(text.find(bolt + ":15: error: joint[3].size: size m6 is listed twice"), std::string::npos) << text;
  EXPECT_NE(text.find(weld + ":3: error: "), std::string::npos) << text;
  // The good entry stays; the bad ones are left out.
  ASSERT_EQ(db.entries().size(), 1u) << text;
  EXPECT_EQ(db.entries()[0].name(), "bolt-M6");
}

// A fastener in contact must start clear of the hole its shank passes: a bolt's hole_diameter, a
// screw's top-sheet clearance_diameter, wider than the shank; a bolt has no clearance_diameter.
TEST(JointDatabase, AFastenerInContactNeedsAHoleWiderThanItsShank) {
  keyword::testing::TempDir dir;
  dir.write("bolt.toml",
            "schema = 1\nfamily = \"bolt\"\n"
            "[[joint]]\nsize = \"M6\"\n"
            "fastener = { shank_diameter = 6.0, hole_diameter = 6.0, head_diameter = 10.0, head_height = 4.0, nut_diameter = 10.0, "
            "nut_height = 5.2, density = 7.85e-3 }\n"                                                              // line 5
            "patch = { spg_radius = 6.5, solid_radius = 9.5, coupling_band = 1.0 }\n"
            "spacing = { coarse = 0.5, medium = 0.35, fine = 0.25 }\n"
            "attachment = { hole = \"contact\" }\n"                                                              // line 8
            "[[joint]]\nsize = \"M8\"\n"
            "fastener = { shank_diameter = 8.0, hole_diameter = 9.0, clearance_diameter = 9.0, head_diameter = 13.0, head_height = 5.3, "
            "nut_diameter = 13.0, nut_height = 6.8, density = 7.85e-3 }\n"                                         // line 11
            "patch = { spg_radius = 8.5, solid_radius = 12.5, coupling_band = 1.2 }\n"
            "spacing = { coarse = 0.6, medium = 0.45, fine = 0.3 }\n");
  dir.write("screw.toml",
            "schema = 1\nfamily = \"screw\"\n"
            "[[joint]]\nsize = \"M6\"\n"
            "fastener = { shank_diameter = 6.0, hole_diameter = 5.4, head_diameter = 13.0, head_height = 3.5, density = 7.85e-3 }\n"
            "patch = { spg_radius = 6.0, solid_radius = 9.0, coupling_band = 1.0 }\n"
            "spacing = { coarse = 0.4, medium = 0.3, fine = 0.2 }\n"
            "attachment = { hole = \"contact\", thread_engagement = 2.5 }\n");                                     // line 8
  std::vector<DatabaseProblem> problems;
  const JointDatabase db = JointDatabase::load(dir.path(), problems);
  const std::string text = all(problems);
  const std::string bolt = (dir.path() / "bolt.toml").string(), screw = (dir.path() / "screw.toml").string();
  EXPECT_NE(text.find(bolt + ":8: error: joint[1].attachment.hole: a bolt in contact needs a hole_diameter wider than its shank"),
            std::string::npos) << text;
  EXPECT_NE(text.find(bolt + ":11: error: joint[2].fastener.clearance_diameter: a bolt's clearance hole is its hole_diameter"),
            std::string::npos) << text;
  EXPECT_NE(text.find(screw + ":8: error: joint[1].attachment.hole: a screw in contact needs a top-sheet clearance_diameter wider than its shank"),
            std::string::npos) << text;
  EXPECT_TRUE(db.entries().empty()) << text;
}

// A preload belongs to a bolt in contact and needs a time to be drawn up over; a good one is read
// with its values (N, ms).
TEST(JointDatabase, APreloadBelongsToABoltInContact) {
  keyword::testing::TempDir dir;
  const std::string bolt_rest =
      "fastener = { shank_diameter = 6.0, hole_diameter = 6.6, head_diameter = 10.0, head_height = 4.0, nut_diameter = 10.0, "
      "nut_height = 5.2, density = 7.85e-3 }\npatch = { spg_radius = 6.5, solid_radius = 9.5, coupling_band = 1.0 }\n"
      "spacing = { coarse = 0.5, medium = 0.35, fine = 0.25 }\n";
  dir.write("bolt.toml", "schema = 1\nfamily = \"bolt\"\n"
                         "[[joint]]\nsize = \"M6\"\n" + bolt_rest +
                         "attachment = { hole = \"contact\", preload = 10000.0, preload_time = 0.03 }\n"  // line 8
                         "[[joint]]\nsize = \"M8\"\n" + bolt_rest +
                         "attachment = { hole = \"tied\", preload = 10000.0 }\n"                          // line 14
                         "[[joint]]\nsize = \"M10\"\n" + bolt_rest +
                         "attachment = { hole = \"contact\", preload = 10000.0, preload_time = 0.0 }\n");  // line 20
  std::vector<DatabaseProblem> problems;
  const JointDatabase db = JointDatabase::load(dir.path(), problems);
  const std::string text = all(problems), file = (dir.path() / "bolt.toml").string();
  EXPECT_NE(text.find(file + ":14: error: joint[2].attachment.preload: a preload needs a bolt in contact"), std::string::npos) << text;
  EXPECT_NE(text.find(file + ":20: error: joint[3].attachment.preload_time: a preload needs a positive time"), std::string::npos) << text;
  ASSERT_EQ(problems.size(), 2u) << text;
  keyword::testing::TempDir good;
  good.write("bolt.toml", "schema = 1\nfamily = \"bolt\"\n[[joint]]\nsize = \"M6\"\n" + bolt_rest +
                          "attachment = { hole = \"contact\", preload = 10000.0, preload_time = 0.03 }\n");
  problems.clear();
  const JointDatabase read = JointDatabase::load(good.path(), problems);
  ASSERT_TRUE(problems.empty()) << all(problems);
  ASSERT_EQ(read.entries().size(), 1u);
  EXPECT_EQ(read.entries().front().attachment.preload, 10000.0);
  EXPECT_EQ(read.entries().front().attachment.preload_time, 0.03);
}

// A folder without a data file is no joint database: a problem naming it, not an empty database.
TEST(JointDatabase, AFolderWithoutDataFilesIsAProblem) {
  keyword::testing::TempDir dir;
  dir.write("README.md", "not a data file\n");
  std::vector<DatabaseProblem> problems;
  const JointDatabase db = JointDatabase::load(dir.path(), problems);
  EXPECT_EQ(all(problems), dir.path().string() + ":0: error: no *.toml file: not a joint database\n");
  EXPECT_TRUE(db.entries().empty());
}
