// Robots as data: robot description files (envs/robots/robot_description.h) and their errors, the
// Jaco-like arm's three-finger hand and its gap table, a hand with another finger count.

#include "envs/physics/asset_path.h"
#include "envs/physics/world.h"
#include "envs/robots/robot.h"
#include "envs/robots/robot_description.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include <unistd.h>

namespace mb {
namespace {

/// A description file in a fresh temporary folder; returns its path.
std::string writeDescription(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("mb_robots_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(RobotDescription, PandaFileNamesItsHand) {
  const RobotDescription d = loadRobotDescription(assetPath("robots/panda.yaml"));
  EXPECT_EQ(d.urdf, (std::filesystem::path(assetPath("robots/panda.yaml")).parent_path() / "panda.urdf").string());
  EXPECT_EQ(d.grasp_frame, "tcp");
  EXPECT_EQ(d.hand_root, "gripper_base");
  ASSERT_EQ(d.fingers.size(), 2u);
  EXPECT_EQ(d.fingers[1].link, "right_finger");
  EXPECT_EQ(d.fingers[1].open, 0.04);
  EXPECT_EQ(d.fingers[1].closed, 0.0);
}

TEST(RobotDescription, ErrorsNameTheFileAndTheProblem) {
  const auto expectError = [](const std::string& path, const std::string& what) {
    try {
      loadRobotDescription(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  };
  expectError("/nonexistent/robot.yaml", "no such file");
  const std::string folder = writeDescription("folder.yaml", "");
  std::filesystem::remove(folder);
  std::filesystem::create_directories(folder);
  expectError(folder, "is a folder, not a file");
  expectError(writeDescription("bad.yaml", "urdf: [unclosed\n"), "malformed YAML");
  expectError(writeDescription("nohand.yaml", "urdf: x.urdf\ngrasp_frame: tcp\n"), "'hand'");
  expectError(writeDescription("nolink.yaml", "urdf: x.urdf\ngrasp_frame: tcp\nhand:\n  root: g\n  fingers:\n"
                                              "    - {open: 0.04, closed: 0}\n"),
              "hand.fingers[0].link");
  expectError(writeDescription("same.yaml", "urdf: x.urdf\ngrasp_frame: tcp\nhand:\n  root: g\n  fingers:\n"
                                            "    - {link: f, open: 0.01, closed: 0.01}\n"),
              "same joint value");
  // A description whose links the URDF lacks: Robot names the description.
  const std::string urdf = assetPath("robots/panda.urdf");
  const std::string wrong = writeDescription(
      "wrong.yaml", "urdf: " + urdf + "\ngrasp_frame: tcp\nhand:\n  root: gripper_base\n  fingers:\n"
                                      "    - {link: thumb, open: 0, closed: 1}\n");
  Scene scene;
  RobotConfig rc;
  rc.description = wrong;
  rc.home = Eigen::VectorXd::Zero(7);
  try {
    Robot r(scene, rc);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(wrong), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'thumb'"), std::string::npos) << e.what();
  }
  rc.description = assetPath("robots/panda.yaml");
  rc.home = Eigen::VectorXd::Zero(6);
  EXPECT_THROW(Robot(scene, rc), std::runtime_error);  // the arm has 7 joints
}

TEST(RobotDescription, JacoHasThreeFingersOneGripperCommandAndAGapTable) {
  const RobotDescription d = loadRobotDescription(assetPath("robots/jaco.yaml"));
  EXPECT_EQ(d.hand_root, "hand");
  ASSERT_EQ(d.fingers.size(), 3u);
  EXPECT_EQ(d.fingers[0].link, "thumb");
  EXPECT_EQ(d.fingers[2].link, "pinky");
  ASSERT_GE(d.gap.size(), 2u);
  for (size_t i = 1; i < d.gap.size(); ++i) {
    EXPECT_GT(d.gap[i].first, d.gap[i - 1].first);
    EXPECT_GT(d.gap[i].second, d.gap[i - 1].second);  // a wider opening is a wider gap
  }
  auto scene = std::make_shared<Scene>();
  RobotConfig rc;
  rc.name = "jaco";
  rc.description = assetPath("robots/jaco.yaml");
  rc.home.resize(7);
  rc.home << 3.192, 3.680, -0.000, 1.170, 0.050, 3.760, 3.142;  // robosuite's init_qpos of the Jaco (docs/robots.md)
  const Robot robot(*scene, rc);
  EXPECT_EQ(robot.armSize(), 7);
  EXPECT_EQ(robot.fingerCount(), 3);
  EXPECT_EQ(scene->bodies[robot.body()].actuators.size(), 10u);
  World world(scene);
  robot.resetArm(world, rc.home);
  // Open: every finger at 0, the opening 3 x 1.2 rad, the gap the table's last row.
  EXPECT_NEAR(robot.gripperOpening(world), 3.6, 1e-12);
  EXPECT_NEAR(robot.gripperGap(world), d.gap.back().second, 1e-12);
  // One command drives the three knuckle servos; between rows the gap is interpolated.
  robot.commandGripper(world, 0.0);
  for (int f = 0; f < 3; ++f) EXPECT_NEAR(world.actuatorTarget(robot.body(), robot.fingerActuator(f)), 0.6, 1e-12);
  robot.resetFingers(world, Eigen::Vector3d(0.65, 0.65, 0.65));
  const double opening = robot.gripperOpening(world);
  size_t i = 1;
  while (d.gap[i].first < opening) ++i;
  const double t = (opening - d.gap[i - 1].first) / (d.gap[i].first - d.gap[i - 1].first);
  EXPECT_NEAR(robot.gripperGap(world), d.gap[i - 1].second + t * (d.gap[i].second - d.gap[i - 1].second), 1e-12);
  // effortForGap reads the table backwards: commanding that effort puts every finger back at 0.65.
  const double e = robot.effortForGap(robot.gripperGap(world));
  robot.commandGripper(world, e);
  for (int f = 0; f < 3; ++f) EXPECT_NEAR(world.actuatorTarget(robot.body(), robot.fingerActuator(f)), 0.65, 1e-9);
  EXPECT_EQ(robot.effortForGap(1.0), -1.0);  // wider than the open hand: fully open
  // A gap table must have two rows at least, with openings increasing.
  const auto error = [](const std::string& name, const std::string& gap) {
    const std::string path = writeDescription(name, "urdf: x.urdf\ngrasp_frame: tcp\nhand:\n  root: g\n  fingers: []\n  gap: " + gap + "\n");
    try {
      loadRobotDescription(path);
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("gap1.yaml", "[[0, 0.01]]").find("at least two"), std::string::npos);
  EXPECT_NE(error("gap2.yaml", "[[0, 0.01], [0, 0.02]]").find("openings must increase"), std::string::npos);
  EXPECT_NE(error("gap3.yaml", "[[0, 0.01], [1, x]]").find("hand.gap[1]"), std::string::npos);
}

TEST(RobotDescription, HandWithOneFingerGetsOneServoAndOneGripperEntry) {
  // The Panda URDF with only its left finger actuated: 7 + 1 servos, the slice follows the arm.
  const std::string path = writeDescription(
      "one_finger.yaml", "urdf: " + assetPath("robots/panda.urdf") +
                             "\ngrasp_frame: tcp\nhand:\n  root: gripper_base\n  fingers:\n"
                             "    - {link: left_finger, open: 0.04, closed: 0.01}\n");
  auto scene = std::make_shared<Scene>();
  RobotConfig rc;
  rc.name = "one";
  rc.description = path;
  rc.home = Eigen::VectorXd::Zero(7);
  rc.home[3] = -1.5;
  const Robot robot(*scene, rc);
  EXPECT_EQ(robot.armSize(), 7);
  EXPECT_EQ(robot.fingerCount(), 1);
  ASSERT_EQ(scene->bodies[robot.body()].actuators.size(), 8u);
  EXPECT_EQ(scene->bodies[robot.body()].actuators[robot.fingerActuator(0)].link,
            scene->bodies[robot.body()].model->linkIndex("left_finger"));
  World world(scene);
  robot.resetArm(world, rc.home);
  EXPECT_EQ(world.actuatorTarget(robot.body(), robot.fingerActuator(0)), 0.04);
  EXPECT_NEAR(robot.gripperOpening(world), 0.03, 1e-12);  // 0.04 open minus 0.01 closed
  robot.commandGripper(world, 0.0);
  EXPECT_NEAR(world.actuatorTarget(robot.body(), robot.fingerActuator(0)), 0.025, 1e-12);
  robot.commandGripper(world, 1.0);
  EXPECT_EQ(world.actuatorTarget(robot.body(), robot.fingerActuator(0)), 0.01);
}

}  // namespace
}  // namespace mb
