// Tests of the generated assets (assets/, made by tools/make_assets.py): every URDF loads, the
// names, joint counts, limits and masses other code relies on are there, the robots' forward
// kinematics match the published joint origins, objects' joints stay put under gravity, the
// gripper can pinch a 4 cm cube, and broken files fail with messages naming the file.

#include "envs/physics/urdf_loader.h"
#include "envs/physics/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

namespace mb {
namespace {

const double kPi = 3.14159265358979323846;

std::string assetFile(const std::string& rel) { return std::string(MB_SOURCE_DIR) + "/assets/" + rel; }

std::shared_ptr<BodyModel> load(const std::string& rel, bool fixed_base = true) {
  return std::make_shared<BodyModel>(loadUrdf(assetFile(rel), fixed_base));
}

const std::vector<std::string> kAllUrdfs = {
    "robots/sawyer.urdf",           "robots/panda.urdf",
    "robots/gripper.urdf",          "robots/jaco.urdf",             "objects/table_metaworld.urdf",
    "objects/table_robosuite.urdf", "objects/cube.urdf",
    "objects/drawer.urdf",          "objects/kitchen_counter.urdf",
    "objects/kitchen_burners.urdf", "objects/kitchen_light.urdf",
    "objects/kitchen_slide_cabinet.urdf", "objects/kitchen_hinge_cabinet.urdf",
    "objects/kitchen_microwave.urdf", "objects/kitchen_kettle.urdf",
};

const LinkModel& linkByJoint(const BodyModel& m, const std::string& joint) {
  for (const auto& l : m.links)
    if (l.joint_name == joint) return l;
  ADD_FAILURE() << m.source << ": no joint " << joint;
  static LinkModel none;
  return none;
}

double totalMass(const BodyModel& m) {
  double s = 0;
  for (const auto& l : m.links) s += l.mass;
  return s;
}

int meshTriangles(const BodyModel& m, int* mesh_count = nullptr) {
  int tris = 0, count = 0;
  for (const auto& l : m.links)
    for (const auto& g : l.visuals)
      if (g.kind == Geometry::Kind::Mesh) {
        tris += static_cast<int>(g.triangles.size());
        ++count;
      }
  if (mesh_count) *mesh_count = count;
  return tris;
}

/// Pose of `link` in the root frame with all joints at zero, from the model's joint frames.
Eigen::Isometry3d modelZeroPose(const BodyModel& m, const std::string& link) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = m.linkIndex(link); i > 0; i = m.links[i].parent) t = m.links[i].parent_to_joint * t;
  return t;
}

/// URDF joint origin: translation, then rotation R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d origin(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

struct Limit {
  std::string joint;
  double lower, upper, effort;
};

void expectLimits(const BodyModel& m, const std::vector<Limit>& limits) {
  for (const auto& lim : limits) {
    const LinkModel& l = linkByJoint(m, lim.joint);
    EXPECT_TRUE(l.movable()) << lim.joint;
    EXPECT_NEAR(l.lower, lim.lower, 1e-6) << lim.joint;
    EXPECT_NEAR(l.upper, lim.upper, 1e-6) << lim.joint;
    if (lim.effort > 0) {
      EXPECT_NEAR(l.effort, lim.effort, 1e-9) << lim.joint;
    }
  }
}

void expectLinks(const BodyModel& m, const std::vector<std::string>& names) {
  for (const auto& n : names) EXPECT_NO_THROW(m.linkIndex(n)) << m.source << " lacks link " << n;
}

// ------------------------------------------------------------------------------------------

TEST(Assets, EveryUrdfLoadsWithPositiveMasses) {
  for (const auto& rel : kAllUrdfs) {
    SCOPED_TRACE(rel);
    std::shared_ptr<BodyModel> m;
    ASSERT_NO_THROW(m = load(rel, true));
    ASSERT_FALSE(m->links.empty());
    for (const auto& l : m->links) {
      EXPECT_GT(l.mass, 0) << l.name;
      EXPECT_GT(l.inertia.minCoeff(), 0) << l.name;
      for (const auto& g : l.visuals) EXPECT_GT(g.rgba.w(), 0.99f) << l.name;  // opaque colors
    }
    // Floating loads work too (every link, the root included, has an inertial).
    EXPECT_NO_THROW(load(rel, false));
  }
}

TEST(Assets, GeneratorOutputIsUpToDate) {
  if (std::system("/usr/bin/python3 -c 'pass' > /dev/null 2>&1") != 0) GTEST_SKIP() << "no /usr/bin/python3";
  const std::string cmd = "/usr/bin/python3 '" + std::string(MB_SOURCE_DIR) + "/tools/make_assets.py' --check --quiet";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "assets/ differs from tools/make_assets.py's output; rerun it";
}

TEST(Assets, SawyerNamesLimitsAndMasses) {
  auto m = load("robots/sawyer.urdf");
  EXPECT_EQ(m->links[0].name, "base");
  EXPECT_EQ(m->dofCount(), 9);
  expectLinks(*m, {"base", "right_l0", "right_l1", "right_l2", "right_l3", "right_l4", "right_l5", "right_l6",
                   "right_hand", "gripper_base", "left_finger", "right_finger", "tcp"});
  expectLimits(*m, {{"right_j0", -3.0503, 3.0503, 80},
                    {"right_j1", -3.8095, 2.2736, 80},
                    {"right_j2", -3.0426, 3.0426, 40},
                    {"right_j3", -3.0439, 3.0439, 40},
                    {"right_j4", -2.9761, 2.9761, 9},
                    {"right_j5", -2.9761, 2.9761, 9},
                    {"right_j6", -4.7124, 4.7124, 9},
                    {"left_finger_joint", 0, 0.04, 70},
                    {"right_finger_joint", 0, 0.04, 70}});
  for (int j = 0; j < 7; ++j) {
    const LinkModel& l = linkByJoint(*m, "right_j" + std::to_string(j));
    EXPECT_EQ(l.name, "right_l" + std::to_string(j));
    EXPECT_EQ(l.joint, JointType::Revolute);
  }
  const double mass = totalMass(*m);
  EXPECT_GT(mass, 18.0);
  EXPECT_LT(mass, 21.0);
}

TEST(Assets, PandaNamesLimitsAndMasses) {
  auto m = load("robots/panda.urdf");
  EXPECT_EQ(m->links[0].name, "panda_link0");
  EXPECT_EQ(m->dofCount(), 9);
  expectLinks(*m, {"panda_link0", "panda_link1", "panda_link2", "panda_link3", "panda_link4", "panda_link5",
                   "panda_link6", "panda_link7", "panda_link8", "gripper_base", "left_finger", "right_finger", "tcp"});
  expectLimits(*m, {{"panda_joint1", -2.8973, 2.8973, 87},
                    {"panda_joint2", -1.7628, 1.7628, 87},
                    {"panda_joint3", -2.8973, 2.8973, 87},
                    {"panda_joint4", -3.0718, -0.0698, 87},
                    {"panda_joint5", -2.8973, 2.8973, 12},
                    {"panda_joint6", -0.0175, 3.7525, 12},
                    {"panda_joint7", -2.8973, 2.8973, 12},
                    {"left_finger_joint", 0, 0.04, 70},
                    {"right_finger_joint", 0, 0.04, 70}});
  EXPECT_GT(m->links[m->linkIndex("panda_link1")].mass, 3.5);
  const double mass = totalMass(*m);
  EXPECT_GT(mass, 16.0);
  EXPECT_LT(mass, 20.0);
}

TEST(Assets, GripperAloneAndOnBothArmsIsTheSame) {
  auto g = load("robots/gripper.urdf", false);
  EXPECT_EQ(g->links[0].name, "gripper_base");
  EXPECT_EQ(g->dofCount(), 2);
  EXPECT_NEAR(totalMass(*g), 0.771, 0.05);
  const LinkModel& left = linkByJoint(*g, "left_finger_joint");
  const LinkModel& right = linkByJoint(*g, "right_finger_joint");
  EXPECT_EQ(left.name, "left_finger");
  EXPECT_EQ(right.name, "right_finger");
  EXPECT_EQ(left.joint, JointType::Prismatic);
  EXPECT_EQ(right.joint, JointType::Prismatic);
  EXPECT_TRUE(left.axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(right.axis.isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(left.parent_to_joint.translation().isApprox(Eigen::Vector3d(0, 0, 0.0584)));
  EXPECT_TRUE(right.parent_to_joint.translation().isApprox(Eigen::Vector3d(0, 0, 0.0584)));
  const LinkModel& tcp = g->links[g->linkIndex("tcp")];
  EXPECT_EQ(tcp.parent, 0);
  EXPECT_TRUE(tcp.parent_to_joint.isApprox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.1034))));
  EXPECT_TRUE(tcp.visuals.empty());
  EXPECT_TRUE(tcp.collisions.empty());
  EXPECT_NEAR(tcp.mass, 0.001, 1e-12);

  // Finger collisions are boxes; the pads' inner faces lie at y = 0 in the finger frame (touching
  // when closed) and the pads reach past the tcp height.
  for (const LinkModel* f : {&left, &right}) {
    const double sign = f == &left ? 1 : -1;
    double inner = 1e9, z_lo = 1e9, z_hi = -1e9;
    for (const auto& c : f->collisions) {
      ASSERT_EQ(c.kind, Geometry::Kind::Box) << f->name;
      const double face = sign * c.origin.translation().y() - c.size.y() / 2;
      if (face < inner) {
        inner = face;
        z_lo = c.origin.translation().z() - c.size.z() / 2;
        z_hi = c.origin.translation().z() + c.size.z() / 2;
      }
    }
    EXPECT_NEAR(inner, 0.0, 1e-9) << f->name;
    EXPECT_LT(z_lo + 0.0584, 0.1034 - 0.01) << f->name;
    EXPECT_GT(z_hi + 0.0584, 0.1034 + 0.005) << f->name;
  }

  // The same gripper (link frames relative to gripper_base, masses, collision boxes) on both arms.
  for (const std::string rel : {"robots/sawyer.urdf", "robots/panda.urdf"}) {
    SCOPED_TRACE(rel);
    auto r = load(rel);
    const Eigen::Isometry3d base = modelZeroPose(*r, "gripper_base");
    for (const std::string name : {"gripper_base", "left_finger", "right_finger", "tcp"}) {
      const LinkModel& a = g->links[g->linkIndex(name)];
      const LinkModel& b = r->links[r->linkIndex(name)];
      EXPECT_NEAR(a.mass, b.mass, 1e-12) << name;
      EXPECT_TRUE(modelZeroPose(*g, name).isApprox(base.inverse() * modelZeroPose(*r, name), 1e-9)) << name;
      ASSERT_EQ(a.collisions.size(), b.collisions.size()) << name;
      for (size_t k = 0; k < a.collisions.size(); ++k) {
        EXPECT_TRUE(a.collisions[k].size.isApprox(b.collisions[k].size)) << name;
        EXPECT_TRUE(a.collisions[k].origin.isApprox(b.collisions[k].origin)) << name;
      }
    }
    EXPECT_EQ(r->links[r->linkIndex("tcp")].parent, r->linkIndex("gripper_base"));
  }
}

TEST(Assets, RobotsUseGeneratedMeshesWithinBudget) {
  for (const std::string rel : {"robots/sawyer.urdf", "robots/panda.urdf", "robots/gripper.urdf"}) {
    auto m = load(rel);
    int meshes = 0;
    const int tris = meshTriangles(*m, &meshes);
    EXPECT_GE(meshes, 3) << rel;
    EXPECT_GT(tris, 100) << rel;
    EXPECT_LT(tris, 3000) << rel;
  }
  auto kettle = load("objects/kitchen_kettle.urdf", false);
  int meshes = 0;
  EXPECT_GT(meshTriangles(*kettle, &meshes), 100);
  EXPECT_EQ(meshes, 1);
}

TEST(Assets, ColorsSetRobotGripperAndObjectsApart) {
  auto s = load("robots/sawyer.urdf");
  auto p = load("robots/panda.urdf");
  auto color = [](const BodyModel& m, const std::string& link) {
    return m.links[m.linkIndex(link)].visuals.at(0).rgba.head<3>();
  };
  const Eigen::Vector3f arm = color(*s, "right_l2"), panda_arm = color(*p, "panda_link3");
  const Eigen::Vector3f grip = color(*s, "gripper_base");
  EXPECT_GT((arm - grip).norm(), 0.5f);
  EXPECT_GT((panda_arm - grip).norm(), 0.5f);
  EXPECT_GT(grip.z(), grip.x() + 0.3f);  // blue
  auto cube = load("objects/cube.urdf", false);
  const Eigen::Vector3f red = color(*cube, "cube");
  EXPECT_GT(red.x(), 0.8f);
  EXPECT_LT(red.y(), 0.2f);
  EXPECT_GT((red - grip).norm(), 0.5f);
}

TEST(Assets, ObjectNamesAndJoints) {
  struct Expect {
    std::string rel;
    int dof;
    std::vector<std::string> links;
  };
  const std::vector<Expect> expect = {
      {"objects/table_metaworld.urdf", 0, {"table"}},
      {"objects/table_robosuite.urdf", 0, {"table"}},
      {"objects/cube.urdf", 0, {"cube"}},
      {"objects/drawer.urdf", 1, {"cabinet", "drawer", "drawer_handle"}},
      {"objects/kitchen_counter.urdf", 0, {"counter"}},
      {"objects/kitchen_burners.urdf", 4, {"stove", "knob1", "knob2", "knob3", "knob4"}},
      {"objects/kitchen_light.urdf", 1, {"light_base", "light_switch"}},
      {"objects/kitchen_slide_cabinet.urdf", 1, {"cabinet", "slide_door", "slide_handle"}},
      {"objects/kitchen_hinge_cabinet.urdf", 2, {"cabinet", "left_door", "right_door", "left_handle", "right_handle"}},
      {"objects/kitchen_microwave.urdf", 1, {"microwave", "micro_door", "micro_handle"}},
      {"objects/kitchen_kettle.urdf", 0, {"kettle"}},
  };
  for (const auto& e : expect) {
    auto m = load(e.rel);
    EXPECT_EQ(m->dofCount(), e.dof) << e.rel;
    expectLinks(*m, e.links);
  }

  auto drawer = load("objects/drawer.urdf");
  expectLimits(*drawer, {{"drawer_joint", 0, 0.16, 0}});
  const LinkModel& dj = linkByJoint(*drawer, "drawer_joint");
  EXPECT_EQ(dj.joint, JointType::Prismatic);
  EXPECT_TRUE(dj.axis.isApprox(Eigen::Vector3d(0, -1, 0)));
  EXPECT_NEAR(dj.damping, 2.0, 1e-9);
  const Eigen::Vector3d handle = modelZeroPose(*drawer, "drawer_handle").translation();
  EXPECT_NEAR(handle.x(), 0, 1e-9);
  EXPECT_LT(handle.y(), -0.1);  // in front of the cabinet's front face
  EXPECT_NEAR(handle.z(), 0.09, 1e-9);

  auto micro = load("objects/kitchen_microwave.urdf");
  expectLimits(*micro, {{"micro_door_joint", -2.094, 0, 0}});
  const LinkModel& door = linkByJoint(*micro, "micro_door_joint");
  EXPECT_LT(door.parent_to_joint.translation().x(), -0.2);  // hinge on the left
  EXPECT_TRUE(door.axis.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_GT(modelZeroPose(*micro, "micro_handle").translation().x(), 0);  // handle on the free edge

  auto burners = load("objects/kitchen_burners.urdf");
  expectLimits(*burners, {{"knob1_joint", -1.57, 0, 0}, {"knob2_joint", -1.57, 0, 0},
                          {"knob3_joint", -1.57, 0, 0}, {"knob4_joint", -1.57, 0, 0}});
  // As in the original: knob1 lower right, knob2 lower left, knob3 upper right, knob4 upper left,
  // as seen from the robot (-y, so right is +x)
  const Eigen::Vector3d k1 = modelZeroPose(*burners, "knob1").translation();
  const Eigen::Vector3d k2 = modelZeroPose(*burners, "knob2").translation();
  const Eigen::Vector3d k3 = modelZeroPose(*burners, "knob3").translation();
  const Eigen::Vector3d k4 = modelZeroPose(*burners, "knob4").translation();
  EXPECT_GT(k1.x(), k2.x());
  EXPECT_NEAR(k1.z(), k2.z(), 1e-9);
  EXPECT_NEAR(k1.x(), k3.x(), 1e-9);
  EXPECT_GT(k3.z(), k1.z());
  EXPECT_GT(k3.x(), k4.x());

  expectLimits(*load("objects/kitchen_light.urdf"), {{"light_joint", -0.7, 0, 0}});
  auto slide = load("objects/kitchen_slide_cabinet.urdf");
  expectLimits(*slide, {{"slide_door_joint", 0, 0.44, 0}});
  EXPECT_EQ(linkByJoint(*slide, "slide_door_joint").joint, JointType::Prismatic);
  expectLimits(*load("objects/kitchen_hinge_cabinet.urdf"),
               {{"left_door_joint", -1.57, 0, 0}, {"right_door_joint", 0, 1.57, 0}});

  auto cube = load("objects/cube.urdf", false);
  const LinkModel& c = cube->links[0];
  ASSERT_EQ(c.collisions.size(), 1u);
  EXPECT_TRUE(c.collisions[0].size.isApprox(Eigen::Vector3d::Constant(0.042)));
  EXPECT_NEAR(c.mass, 0.042 * 0.042 * 0.042 * 500, 1e-6);
}

// ------------------------------------------------------------------------------------------
// Forward kinematics at zero configuration

Eigen::Isometry3d worldZeroPose(const std::shared_ptr<BodyModel>& m, const std::string& link) {
  auto scene = std::make_shared<Scene>();
  BodySpec b;
  b.name = "robot";
  b.model = m;
  scene->bodies.push_back(b);
  World world(scene);
  return world.linkPose(0, m->linkIndex(link));
}

TEST(Assets, SawyerTcpForwardKinematics) {
  const double h = kPi / 2;
  // Published sawyer_description joint origins, then the hand, the gripper mount and the tcp.
  const Eigen::Isometry3d expected =
      origin(0, 0, 0.08, 0, 0, 0) * origin(0.081, 0.05, 0.237, -h, h, 0) * origin(0, -0.14, 0.1425, h, 0, 0) *
      origin(0, -0.042, 0.26, -h, 0, 0) * origin(0, -0.125, -0.1265, h, 0, 0) * origin(0, 0.031, 0.275, -h, 0, 0) *
      origin(0, -0.11, 0.1053, -h, -0.17453, kPi) * origin(0, 0, 0.0245, 0, 0, h) * origin(0, 0, 0.1034, 0, 0, 0);
  auto m = load("robots/sawyer.urdf");
  const Eigen::Isometry3d model = modelZeroPose(*m, "tcp");
  EXPECT_LT((model.translation() - expected.translation()).norm(), 1e-5) << model.translation().transpose();
  EXPECT_TRUE(model.linear().isApprox(expected.linear(), 1e-5));
  const Eigen::Isometry3d world = worldZeroPose(m, "tcp");
  EXPECT_LT((world.translation() - expected.translation()).norm(), 1e-5) << world.translation().transpose();
  EXPECT_TRUE(world.linear().isApprox(expected.linear(), 1e-5));
  // At zero the arm points along +x, with the approach axis along +x as well.
  EXPECT_GT(expected.translation().x(), 1.0);
  EXPECT_GT(expected.linear().col(2).x(), 0.99);
}

TEST(Assets, PandaTcpForwardKinematics) {
  const double h = kPi / 2;
  const Eigen::Isometry3d expected =
      origin(0, 0, 0.333, 0, 0, 0) * origin(0, 0, 0, -h, 0, 0) * origin(0, -0.316, 0, h, 0, 0) *
      origin(0.0825, 0, 0, h, 0, 0) * origin(-0.0825, 0.384, 0, -h, 0, 0) * origin(0, 0, 0, h, 0, 0) *
      origin(0.088, 0, 0, h, 0, 0) * origin(0, 0, 0.107, 0, 0, 0) * origin(0, 0, 0, 0, 0, -kPi / 4) *
      origin(0, 0, 0.1034, 0, 0, 0);
  // The Panda's well-known zero pose: flange at (0.088, 0, 0.926) pointing down.
  EXPECT_LT((expected.translation() - Eigen::Vector3d(0.088, 0, 0.926 - 0.1034)).norm(), 1e-9);
  auto m = load("robots/panda.urdf");
  const Eigen::Isometry3d model = modelZeroPose(*m, "tcp");
  EXPECT_LT((model.translation() - expected.translation()).norm(), 1e-5) << model.translation().transpose();
  EXPECT_TRUE(model.linear().isApprox(expected.linear(), 1e-5));
  const Eigen::Isometry3d world = worldZeroPose(m, "tcp");
  EXPECT_LT((world.translation() - expected.translation()).norm(), 1e-5) << world.translation().transpose();
  EXPECT_TRUE(world.linear().isApprox(expected.linear(), 1e-5));
  EXPECT_LT(expected.linear().col(2).z(), -0.99);
}

/// A rotation from a unit quaternion given as (w, x, y, z), MuJoCo's order.
Eigen::Isometry3d bodyPose(double x, double y, double z, double qw, double qx, double qy, double qz) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  return t;
}

TEST(Assets, JacoNamesLimitsMassesAndHand) {
  auto m = load("robots/jaco.urdf");
  EXPECT_EQ(m->links[0].name, "jaco_link0");
  expectLinks(*m, {"jaco_link0", "jaco_link1", "jaco_link2", "jaco_link3", "jaco_link4", "jaco_link5", "jaco_link6",
                   "jaco_link7", "hand", "thumb", "index", "pinky", "tcp"});
  // robosuite's Jaco: joint ranges (rad) and motor torque limits (N m).
  const double c = 6.28319;
  expectLimits(*m, {{"jaco_joint1", -c, c, 30.5},
                    {"jaco_joint2", 0.820305, 5.46288, 30.5},
                    {"jaco_joint3", -c, c, 30.5},
                    {"jaco_joint4", 0.523599, 5.75959, 30.5},
                    {"jaco_joint5", -c, c, 30.5},
                    {"jaco_joint6", 1.13446, 5.14872, 6.8},
                    {"jaco_joint7", -c, c, 6.8},
                    {"thumb_joint", 0, 1.51, 4},
                    {"index_joint", 0, 1.51, 2},
                    {"pinky_joint", 0, 1.51, 2}});
  EXPECT_NEAR(m->links[m->linkIndex("jaco_link2")].mass, 0.8447, 1e-9);
  EXPECT_NEAR(m->links[m->linkIndex("hand")].mass, 0.99, 1e-9);
  EXPECT_NEAR(totalMass(*m), 9.0914, 1e-3);
}

TEST(Assets, JacoTcpAtTheStartJoints) {
  // robosuite's jaco/robot.xml body chain (position, quaternion wxyz; each joint about its body's z),
  // right_hand turned pi about x, then the grip site 0.1775 along its z, at robosuite's init_qpos.
  const double q[7] = {3.192, 3.680, -0.000, 1.170, 0.050, 3.760, 3.142};
  const double h = 0.707107;
  const Eigen::Isometry3d bodies[7] = {
      bodyPose(0, 0, 0.15675, 0, 0, 1, 0),         bodyPose(0, 0.0016, -0.11875, 0, 0, -h, h),
      bodyPose(0, -0.205, 0, h, -h, 0, 0),         bodyPose(0, 0, -0.205, 0, 0, h, h),
      bodyPose(0, 0.2073, -0.0114, 0, 0, -h, h),   bodyPose(0, 0, -0.10375, 0, 0, h, h),
      bodyPose(0, 0.10375, 0, 0, 0, -h, h)};
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 7; ++k) expected = expected * bodies[k] * Eigen::AngleAxisd(q[k], Eigen::Vector3d::UnitZ());
  expected = expected * bodyPose(0, 0, 0, 0, 1, 0, 0) * bodyPose(0, 0, 0.1775, 1, 0, 0, 0);
  auto m = load("robots/jaco.urdf");
  auto scene = std::make_shared<Scene>();
  BodySpec b;
  b.name = "jaco";
  b.model = m;
  scene->bodies.push_back(b);
  World world(scene);
  for (int k = 0; k < 7; ++k) world.setJointPosition(0, m->linkIndex("jaco_link" + std::to_string(k + 1)), q[k]);
  const Eigen::Isometry3d tcp = world.linkPose(0, m->linkIndex("tcp"));
  EXPECT_LT((tcp.translation() - expected.translation()).norm(), 1e-5) << tcp.translation().transpose();
  EXPECT_TRUE(tcp.linear().isApprox(expected.linear(), 1e-5));
  // At the start the hand points down, 0.397 m in front of the base and 0.095 m above it.
  EXPECT_LT((tcp.translation() - Eigen::Vector3d(0.3973, -0.0184, 0.0953)).norm(), 1e-3);
  EXPECT_LT(tcp.linear().col(2).z(), -0.99);
}

// ------------------------------------------------------------------------------------------
// Physics

TEST(Assets, ObjectJointsStayPutUnderGravity) {
  const std::vector<std::string> articulated = {
      "objects/drawer.urdf",           "objects/kitchen_burners.urdf",       "objects/kitchen_light.urdf",
      "objects/kitchen_slide_cabinet.urdf", "objects/kitchen_hinge_cabinet.urdf", "objects/kitchen_microwave.urdf"};
  for (const auto& rel : articulated) {
    auto m = load(rel, true);
    for (const double fraction : {0.0, 0.5, 1.0}) {
      SCOPED_TRACE(rel + " at " + std::to_string(fraction) + " of the range");
      auto scene = std::make_shared<Scene>();
      BodySpec b;
      b.name = "object";
      b.model = m;
      scene->bodies.push_back(b);
      World world(scene);
      std::map<int, double> start;
      for (size_t i = 1; i < m->links.size(); ++i) {
        const LinkModel& l = m->links[i];
        if (!l.movable()) continue;
        ASSERT_TRUE(l.limited()) << l.joint_name;
        ASSERT_GT(l.damping, 0) << l.joint_name;
        ASSERT_GT(l.friction, 0) << l.joint_name;
        start[int(i)] = l.lower + fraction * (l.upper - l.lower);
        world.setJointPosition(0, int(i), start[int(i)]);
      }
      world.step(400);  // 1 s
      for (const auto& [link, q0] : start)
        EXPECT_NEAR(world.jointPosition(0, link), q0, 1e-3) << m->links[link].joint_name;
    }
  }
}

TEST(Assets, PushedObjectJointsComeToRest) {
  // Kicked from mid-range, doors and drawers move on and stop (damping and friction), knobs and
  // the light switch (light, high friction) barely move; none leaves its range.
  const std::set<std::string> free_moving = {"drawer_joint", "slide_door_joint", "left_door_joint", "right_door_joint",
                                             "micro_door_joint"};
  for (const std::string rel : {"objects/drawer.urdf", "objects/kitchen_burners.urdf", "objects/kitchen_light.urdf",
                                "objects/kitchen_slide_cabinet.urdf", "objects/kitchen_hinge_cabinet.urdf",
                                "objects/kitchen_microwave.urdf"}) {
    SCOPED_TRACE(rel);
    auto m = load(rel, true);
    auto scene = std::make_shared<Scene>();
    BodySpec b;
    b.name = "object";
    b.model = m;
    scene->bodies.push_back(b);
    World world(scene);
    std::map<int, double> mid;
    for (size_t i = 1; i < m->links.size(); ++i)
      if (m->links[i].movable()) {
        mid[int(i)] = 0.5 * (m->links[i].lower + m->links[i].upper);
        world.setJointPosition(0, int(i), mid[int(i)], 0.3);
      }
    world.step(400);
    for (const auto& [link, q0] : mid) {
      const LinkModel& l = m->links[link];
      const double q = world.jointPosition(0, link);
      EXPECT_LT(std::abs(world.jointVelocity(0, link)), 1e-3) << l.joint_name;
      EXPECT_GE(q, q0 - 1e-6) << l.joint_name;
      EXPECT_LE(q, l.upper + 1e-3) << l.joint_name;
      if (free_moving.count(l.joint_name)) {
        EXPECT_GT(q - q0, 1e-3) << l.joint_name;
      }
    }
  }
}

/// Drops `object` (floating) from `height` onto `support` (fixed) and returns its final base
/// height after 1.5 s.
double restingHeight(const std::string& support, const std::string& object, const Eigen::Vector3d& at) {
  auto scene = std::make_shared<Scene>();
  BodySpec s;
  s.name = "support";
  s.model = load(support, true);
  scene->bodies.push_back(s);
  BodySpec o;
  o.name = "object";
  o.model = load(object, false);
  o.pose.translation() = at;
  scene->bodies.push_back(o);
  World world(scene);
  world.step(600);
  return world.linkPose(1, 0).translation().z();
}

TEST(Assets, CubeAndKettleRestOnTheirSupports) {
  EXPECT_NEAR(restingHeight("objects/table_robosuite.urdf", "objects/cube.urdf", {0.1, -0.1, 0.05}), 0.021, 0.002);
  EXPECT_NEAR(restingHeight("objects/table_metaworld.urdf", "objects/cube.urdf", {0.0, 0.2, 0.05}), 0.021, 0.002);
  // On the stove's top (z 1.618 in its frame), at burner 2's place.
  EXPECT_NEAR(restingHeight("objects/kitchen_burners.urdf", "objects/kitchen_kettle.urdf", {-0.169, -0.40, 1.64}), 1.618,
              0.003);
}

TEST(Assets, GripperPinchesA4cmCube) {
  auto gripper = load("robots/gripper.urdf", true);
  auto cube = load("objects/cube.urdf", false);
  auto scene = std::make_shared<Scene>();
  BodySpec g;
  g.name = "gripper";
  g.model = gripper;
  // Pointing down: the approach axis (z) along world -z, the palm at 0.3 m.
  g.pose = Eigen::Translation3d(0, 0, 0.3) * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX());
  const int left = gripper->linkIndex("left_finger"), right = gripper->linkIndex("right_finger");
  g.actuators.push_back({left, 70, 0.2, 1.0});
  g.actuators.push_back({right, 70, 0.2, 1.0});
  scene->bodies.push_back(g);
  const Eigen::Vector3d tcp = g.pose * Eigen::Vector3d(0, 0, 0.1034);
  BodySpec c;
  c.name = "cube";
  c.model = cube;
  c.pose.translation() = tcp;
  scene->bodies.push_back(c);
  World world(scene);
  world.setJointPosition(0, left, 0.04);
  world.setJointPosition(0, right, 0.04);
  world.setActuatorTarget(0, 0, 0.04);
  world.setActuatorTarget(0, 1, 0.04);
  EXPECT_NEAR((world.linkPose(0, gripper->linkIndex("tcp")).translation() - tcp).norm(), 0, 1e-9);
  world.step(1);
  EXPECT_FALSE(world.inContact(0, -1, 1, -1));  // open: the cube is clear of the fingers
  world.setActuatorTarget(0, 0, 0.0);
  world.setActuatorTarget(0, 1, 0.0);
  world.step(600);  // 1.5 s, gravity on
  const double ql = world.jointPosition(0, left), qr = world.jointPosition(0, right);
  EXPECT_NEAR(ql + qr, 0.042, 0.004) << "pads should rest on the cube's faces";
  EXPECT_TRUE(world.inContact(0, left, 1, 0));
  EXPECT_TRUE(world.inContact(0, right, 1, 0));
  const Eigen::Vector3d held = world.linkPose(1, 0).translation();
  EXPECT_LT((held - tcp).norm(), 0.01) << "the cube slipped to " << held.transpose();
}

// ------------------------------------------------------------------------------------------
// Errors name the file

class BrokenUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("mb_assets_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string loadError(const std::string& path) {
    try {
      loadUrdf(path, true);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << path << " loaded without an error";
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(BrokenUrdf, MalformedXmlNamesTheFile) {
  const std::string path = write("broken.urdf", "<?xml version=\"1.0\"?>\n<robot name=\"x\">\n  <link name=\"a\">\n");
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST_F(BrokenUrdf, MissingMeshNamesTheFileAndTheMesh) {
  const std::string path = write("missing_mesh.urdf", R"(<?xml version="1.0"?>
<robot name="x">
  <link name="a">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="meshes/no_such_shell.obj"/></geometry></visual>
  </link>
</robot>
)");
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("no_such_shell.obj"), std::string::npos) << msg;
}

// A folder where the URDF or a mesh is expected is an error naming it, not "not found" or a parser's.
TEST_F(BrokenUrdf, FoldersWhereFilesAreExpectedAreNamed) {
  const std::string folder = (dir_ / "folder.urdf").string();
  std::filesystem::create_directories(folder);
  std::string msg = loadError(folder);
  EXPECT_NE(msg.find("URDF " + folder + ": is a folder, not a file"), std::string::npos) << msg;
  std::filesystem::create_directories(dir_ / "meshes" / "shell.obj");
  const std::string path = write("folder_mesh.urdf", R"(<?xml version="1.0"?>
<robot name="x">
  <link name="a">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="meshes/shell.obj"/></geometry></visual>
  </link>
</robot>
)");
  msg = loadError(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("mesh " + (dir_ / "meshes" / "shell.obj").string() + ": is a folder, not a file"), std::string::npos)
      << msg;
}

// TinyXML steps over a multi-byte character by its lead byte's length, past the end of a text cut
// off inside one (urdf_fuzz found the overread): such a file, or one with a NUL byte, is refused
// with the byte's offset before TinyXML reads it; well-formed UTF-8 still loads.
TEST_F(BrokenUrdf, MalformedUtf8NamesTheFileAndTheByte) {
  const std::string head = "<?xml version=\"1.0\"?>\n<robot name=\"x\">";
  const std::string body = R"(<link name="a"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link></robot>
)";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + "\xF0", "cut off by the end of the file at byte " + std::to_string(head.size())},
      {head + "\xC3(" + body, "a malformed UTF-8 character at byte " + std::to_string(head.size())},
      {head + "\xFF" + body, "cannot start a UTF-8 character at byte " + std::to_string(head.size())},
      {head + std::string(1, '\0') + body, "a NUL byte at byte " + std::to_string(head.size())},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = write("utf8_" + std::to_string(i) + ".urdf", cases[i].first);
    const std::string msg = loadError(path);
    EXPECT_NE(msg.find(path + ": invalid URDF: "), std::string::npos) << msg;
    EXPECT_NE(msg.find(cases[i].second), std::string::npos) << msg;
  }
  const BodyModel body_model = loadUrdf(write("utf8_ok.urdf", head + "<!-- gr\xC3\xBC\xC3\x9F" "e \xE2\x86\x92 -->" + body), true);
  EXPECT_EQ(body_model.name, "x");
}

TEST_F(BrokenUrdf, MissingFileNamesTheFile) {
  const std::string path = (dir_ / "absent.urdf").string();
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

}  // namespace
}  // namespace mb
