// MotionBenchMaker problems: the small templates of tests/io/data/, and the real problem sets
// when they are on this machine (mbm_data_dir(); skipped otherwise, saying where to get them).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "hump/io/input_error.hpp"
#include "hump/io/mbm_problem.hpp"

namespace hump {
namespace {

namespace fs = std::filesystem;

const std::string kDataDir = std::string(HUMP_SOURCE_DIR) + "/tests/io/data/";
const std::vector<std::string> kScenes = {
    "bookshelf_small", "bookshelf_tall",  "bookshelf_thin", "box", "cage",
    "table_pick",      "table_under_pick"};

Eigen::Matrix3d rotation_xyzw(double x, double y, double z, double w) {
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

// The MBM folder, or skip the test with the message that says where to get it.
#define REQUIRE_MBM(dir)                  \
  const std::string dir = mbm_data_dir(); \
  if (dir.empty()) GTEST_SKIP() << kMbmDataMissing;

// --- templates (no data needed) ---

TEST(MbmScene, ReadsPrimitivesPosesAndAllowedPairs) {
  const MbmScene s = read_mbm_scene(kDataDir + "mbm_scene_minimal.yaml");
  ASSERT_EQ(s.scene.objects.size(), 3u);
  const Object& can = s.scene.objects[0];
  EXPECT_EQ(can.name, "can");
  ASSERT_TRUE(std::holds_alternative<Cylinder>(can.shape));
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(can.shape).height, 0.14);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(can.shape).radius, 0.03);
  EXPECT_TRUE(can.X_WO.translation().isApprox(Eigen::Vector3d(0.5, 0.3, -0.3)));
  EXPECT_TRUE(can.X_WO.linear().isApprox(rotation_xyzw(0, 0, 0.0740684, 0.9972532), 1e-12));
  EXPECT_FALSE(can.support);

  // Several primitives: id, id#1; primitive poses are relative to the object's pose.
  const Object& board = s.scene.objects[1];
  const Object& ball = s.scene.objects[2];
  EXPECT_EQ(board.name, "shelf");
  EXPECT_EQ(ball.name, "shelf#1");
  ASSERT_TRUE(std::holds_alternative<Box>(board.shape));
  EXPECT_TRUE(std::get<Box>(board.shape).size.isApprox(Eigen::Vector3d(0.7, 0.7, 0.04)));
  ASSERT_TRUE(std::holds_alternative<Sphere>(ball.shape));
  EXPECT_DOUBLE_EQ(std::get<Sphere>(ball.shape).radius, 0.05);
  // pose: (0.1, 0, 0.2), 90° about z; the board 1 m along the object's x = the world's y.
  EXPECT_TRUE(board.X_WO.translation().isApprox(Eigen::Vector3d(0.1, 1.0, 0.2), 1e-6));
  const Eigen::Matrix3d Rz90 = rotation_xyzw(0, 0, 0.7071068, 0.7071068);
  EXPECT_TRUE(board.X_WO.linear().isApprox(Rz90, 1e-12));
  // The sphere's quaternion [0, 0, 0, 2] is normalised to the identity.
  EXPECT_TRUE(ball.X_WO.translation().isApprox(Eigen::Vector3d(0.1, 0, 0.7), 1e-12));
  EXPECT_TRUE(ball.X_WO.linear().isApprox(Rz90, 1e-12));

  // Allowed pairs: the upper triangle's true entries, in entry_names order.
  const std::vector<std::pair<std::string, std::string>> pairs = {{"panda_hand", "panda_link1"},
                                                                  {"panda_link0", "panda_link1"}};
  EXPECT_EQ(s.allowed_pairs, pairs);
}

TEST(MbmRequest, ReadsStartGoalAndPlannerFields) {
  const MbmRequest r = read_mbm_request(kDataDir + "mbm_request_minimal.yaml");
  const MbmJointValues start = {{"j1", 0.0}, {"j2", -0.785}, {"j3", 0.5}, {"finger", 0.065}};
  const MbmJointValues goal = {{"j1", 0.45}, {"j2", -0.87}, {"j3", 2.6}};
  EXPECT_EQ(r.start, start);
  EXPECT_EQ(r.goal, goal);
  EXPECT_EQ(r.group_name, "arm");
  EXPECT_EQ(r.planner_id, "BKPIECEGood");
  ASSERT_TRUE(r.allowed_planning_time.has_value());
  EXPECT_DOUBLE_EQ(*r.allowed_planning_time, 60.0);
}

TEST(MbmProblems, ListsPairsSortedAndReportsAMissingRequest) {
  const fs::path root = fs::path(::testing::TempDir()) / "hump_mbm_list" / "bot";
  fs::remove_all(root.parent_path());
  const auto touch = [](const fs::path& p) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "{}\n";
  };
  for (const char* scene : {"zeta_bot", "alpha_bot"})
    for (const char* n : {"0002", "0001", "0010"}) {
      touch(root / "problems" / scene / (std::string("scene") + n + ".yaml"));
      touch(root / "problems" / scene / (std::string("request") + n + ".yaml"));
    }
  touch(root / "problems" / "alpha_bot" / "notes.txt");
  const std::vector<MbmProblemFiles> all = list_mbm_problems(root.string());
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all[0].scene, "alpha");
  EXPECT_EQ(all[0].number, 1);
  EXPECT_EQ(all[2].number, 10);
  EXPECT_EQ(all[3].scene, "zeta");
  EXPECT_EQ(fs::path(all[1].scene_file).filename(), "scene0002.yaml");
  EXPECT_EQ(fs::path(all[1].request_file).filename(), "request0002.yaml");

  const std::vector<MbmProblemFiles> some = list_mbm_problems(root.string(), {"zeta"}, 2, 10);
  ASSERT_EQ(some.size(), 2u);
  EXPECT_EQ(some[0].number, 2);
  EXPECT_EQ(some[1].number, 10);
  EXPECT_THROW(list_mbm_problems(root.string(), {}, 3, 2), std::invalid_argument);

  try {
    list_mbm_problems(root.string(), {"zet"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("found no scene \"zet\" (did you mean \"zeta\"?)"),
              std::string::npos)
        << e.what();
  }

  fs::remove(root / "problems" / "zeta_bot" / "request0002.yaml");
  try {
    list_mbm_problems(root.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string scene_file = (root / "problems" / "zeta_bot" / "scene0002.yaml").string();
    EXPECT_EQ(e.file(), scene_file);
    EXPECT_NE(std::string(e.what()).find("without its request file, expected " +
                                         (root / "problems/zeta_bot/request0002.yaml").string()),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(root.parent_path());
}

TEST(MbmProblems, MissingFolderIsAnInputError) {
  EXPECT_THROW(list_mbm_problems("/nonexistent/panda"), InputError);
}

TEST(MbmDataDir, EnvironmentVariableWins) {
  const char* old = std::getenv("HUMP_MBM_DIR");
  const std::string saved = old ? old : "";
  ::setenv("HUMP_MBM_DIR", "/some/where", 1);
  EXPECT_EQ(mbm_data_dir(), "/some/where");
  if (old)
    ::setenv("HUMP_MBM_DIR", saved.c_str(), 1);
  else
    ::unsetenv("HUMP_MBM_DIR");
  EXPECT_NE(std::string(kMbmDataMissing).find("github.com/KavrakiLab/vamp"), std::string::npos);
  EXPECT_NE(std::string(kMbmDataMissing).find("HUMP_MBM_DIR"), std::string::npos);
}

// --- the real problem sets ---

TEST(MbmRealData, PandaBoxScene0001) {
  REQUIRE_MBM(dir);
  const std::string path = dir + "/panda/problems/box_panda/scene0001.yaml";
  const MbmScene s = read_mbm_scene(path);
  // Can1, base, side_back, side_cap, side_front, side_left, side_right.
  ASSERT_EQ(s.scene.objects.size(), 7u);
  const Object* can = s.scene.find_object("Can1");
  ASSERT_NE(can, nullptr);
  ASSERT_TRUE(std::holds_alternative<Cylinder>(can->shape));
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(can->shape).height, 0.14);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(can->shape).radius, 0.03);
  EXPECT_TRUE(can->X_WO.translation().isApprox(
      Eigen::Vector3d(0.5408380884576693, 0.3580155146897772, -0.3762264457751537), 1e-15));
  EXPECT_TRUE(can->X_WO.linear().isApprox(
      rotation_xyzw(0, 0, 0.07406844364750122, 0.9972531602635496), 1e-12));
  const Object* cap = s.scene.find_object("side_cap");
  ASSERT_NE(cap, nullptr);
  ASSERT_TRUE(std::holds_alternative<Box>(cap->shape));
  EXPECT_TRUE(std::get<Box>(cap->shape).size.isApprox(Eigen::Vector3d(0.7, 0.7, 0.04)));
  EXPECT_TRUE(cap->X_WO.linear().isApprox(rotation_xyzw(-0.0283616206065852, 0.3818591884381666,
                                                        0.06842333535374601, 0.9212477548743235),
                                          1e-12));
  // 11 links in the matrix; the hand and the left finger may touch.
  EXPECT_FALSE(s.allowed_pairs.empty());
  const std::set<std::pair<std::string, std::string>> pairs(s.allowed_pairs.begin(),
                                                            s.allowed_pairs.end());
  EXPECT_TRUE(pairs.contains({"panda_hand", "panda_leftfinger"}));
  EXPECT_FALSE(pairs.contains({"panda_hand", "panda_link0"}));

  const MbmRequest r = read_mbm_request(dir + "/panda/problems/box_panda/request0001.yaml");
  EXPECT_EQ(r.start.size(), 9u);  // 7 arm joints and 2 fingers
  EXPECT_EQ(r.start[7].first, "panda_finger_joint1");
  EXPECT_DOUBLE_EQ(r.start[7].second, 0.065);
  ASSERT_EQ(r.goal.size(), 7u);
  EXPECT_EQ(r.goal[0].first, "panda_joint1");
  EXPECT_DOUBLE_EQ(r.goal[0].second, 0.4534448383669427);
  EXPECT_EQ(r.group_name, "panda_arm");
}

// UR5 table_pick: objects carry a pose, and their primitive poses are relative to it.
TEST(MbmRealData, Ur5TablePickComposesObjectPoses) {
  REQUIRE_MBM(dir);
  const MbmScene s = read_mbm_scene(dir + "/ur5/problems/table_pick_ur5/scene0046.yaml");
  const Object* top = s.scene.find_object("table_top");
  const Object* leg = s.scene.find_object("table_leg_left_back");
  ASSERT_NE(top, nullptr);
  ASSERT_NE(leg, nullptr);
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation() << -0.08335039689523316, 0.0636584015431961, 0.1185407837198754;
  X_WT.linear() = rotation_xyzw(0, 0, 0.9826133158976097, 0.1856638667611561);
  EXPECT_TRUE(top->X_WO.translation().isApprox(X_WT * Eigen::Vector3d(1.05, 0, 0.7), 1e-12));
  EXPECT_TRUE(leg->X_WO.translation().isApprox(X_WT * Eigen::Vector3d(1.5, 0.85, 0.35), 1e-12));
  EXPECT_TRUE(top->X_WO.linear().isApprox(X_WT.linear(), 1e-12));
  // A leg (0.7 m tall, centred at table-frame z 0.35) reaches the top's mid-plane.
  EXPECT_NEAR(leg->X_WO.translation().z() + 0.35, top->X_WO.translation().z(), 1e-12);
}

TEST(MbmRealData, EveryProblemReads) {
  REQUIRE_MBM(dir);
  for (const auto& [robot, goal_joints] : {std::pair{"panda", 7u}, std::pair{"ur5", 6u}}) {
    const std::vector<MbmProblemFiles> problems = list_mbm_problems(dir + "/" + robot);
    EXPECT_EQ(problems.size(), 350u) << robot;
    std::set<std::string> scenes;
    for (const MbmProblemFiles& p : problems) {
      scenes.insert(p.scene);
      EXPECT_GE(p.number, 1);
      EXPECT_LE(p.number, 50);
      try {
        const MbmScene s = read_mbm_scene(p.scene_file);
        EXPECT_FALSE(s.scene.objects.empty()) << p.scene_file;
        EXPECT_FALSE(s.allowed_pairs.empty()) << p.scene_file;
        const MbmRequest r = read_mbm_request(p.request_file);
        EXPECT_EQ(r.goal.size(), goal_joints) << p.request_file;
        EXPECT_GE(r.start.size(), goal_joints) << p.request_file;
      } catch (const InputError& e) {
        ADD_FAILURE() << e.what();
      }
    }
    EXPECT_EQ(std::vector<std::string>(scenes.begin(), scenes.end()), kScenes) << robot;
  }
}

}  // namespace
}  // namespace hump
