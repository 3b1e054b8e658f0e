#include "envs/tasks/robosuite/door.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

#include <cmath>

namespace mb {

namespace {
// robosuite/jaco-door (DoorTask(RoboSuiteRobot::Jaco)) is not registered: its expert is below the
// rule's 98 % (docs/robosuite.md).
const TaskRegistration kPanda("robosuite/panda-door", [] { return std::make_unique<DoorTask>(RoboSuiteRobot::Panda); });

// robosuite's door table: 0.8 x 0.3 x 0.05, its top centre at (-0.2, -0.35, 0.8).
const Eigen::Vector3d kTableOffset(-0.2, -0.35, 0.8);

Camera doorAgentView() {
  // robosuite's Door camera override: pos (0.5986, 0, 1.5904), looking along (-0.778, 0, -0.628)
  // (38.9 degrees down); fovy MuJoCo's 45 degrees.
  return roboSuiteAgentView(Eigen::Vector3d(0.5986, 0.0, 1.5904), Eigen::Vector3d(-0.778, 0.0, -0.628), 0.9);
}
}  // namespace

DoorTask::Grasp DoorTask::jacoGrasp() {
  Grasp g;  // on the base, as the Panda (the lever, 11 cm out, gave 43/50: docs/robosuite.md)
  // The open hand is 12 cm wide and splays its fingertips: it comes in half closed (an 8.4 cm
  // gap), and so holds while the gap is below the base's 5 cm + 0.8 cm.
  g.approach_grip = -0.6;
  g.hold_slack = 0.008;
  // Its weaker servos lag further behind their targets: at the Panda's gain 0.6 it bounced about
  // the handle.
  g.approach_gain = 0.4;
  // Its fingertips lead the tcp: it closes nearer the grasp point (1.5 to 0.4 cm, not 2.5 to 1).
  g.close_band = Eigen::Vector2d(0.004, 0.015);
  return g;
}

DoorTask::DoorTask(RoboSuiteRobot robot)
    : RoboSuiteTask("robosuite/" + roboSuiteRobotName(robot) + "-door", 80, RoboSuiteArena::Empty, {armAtTable(robot)}) {
  addAssetBody(*building_, "table", "objects/table_robosuite_door.urdf",
               poseXYZYaw(kTableOffset.x(), kTableOffset.y(), kTableOffset.z()), true, 1.0);
  const Eigen::Isometry3d nominal = poseXYZYaw(kTableOffset.x() + 0.08, kTableOffset.y(), 1.1, -M_PI / 2);
  frame_ = addAssetBody(*building_, "door_frame", "objects/door_frame.urdf", nominal, true, 1.0);
  door_ = addAssetBody(*building_, "door", "objects/door_robosuite.urdf", nominal, true, 1.0);
  BodySpec& door = building_->bodies[door_];
  hinge_link_ = door.model->linkIndex("door");
  latch_link_ = door.model->linkIndex("latch");
  // robosuite's latch spring (stiffness 1 N m/rad towards 0) as a servo to 0 limited to 1 N m.
  door.actuators.push_back({latch_link_, 1.0, 0.2, 1.0});
  if (robot == RoboSuiteRobot::Jaco) grasp_ = jacoGrasp();
  info_.cameras = {"agentview"};
  finalizeRoboSuite({doorAgentView()});
}

void DoorTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // robosuite's placement: x in [0.07, 0.09], y in [-0.01, 0.01] from the table offset, yaw in
  // [-pi/2 - 0.25, -pi/2], root at the door's centre height 1.1.
  const Eigen::Vector3d p = kTableOffset + sampleUniform(rng, {0.07, -0.01, 0}, {0.09, 0.01, 0});
  const double yaw = sampleUniform(rng, -M_PI / 2 - 0.25, -M_PI / 2);
  const Eigen::Isometry3d pose = poseXYZYaw(p.x(), p.y(), 1.1, yaw);
  world_->setBasePose(frame_, pose);
  world_->setBasePose(door_, pose);
}

bool DoorTask::successPredicate() const { return hinge() > 0.3; }

Eigen::Vector3d DoorTask::graspPoint() const { return latchFrame() * grasp_.point; }

Eigen::Matrix3d DoorTask::graspRotation() const {
  const Eigen::Matrix3d l = latchFrame().linear();
  Eigen::Matrix3d r;
  r.col(2) = l.col(1);   // approach: into the door along the handle axis
  r.col(1) = l.col(2);  // fingers close across the axis, along the latch's z
  r.col(0) = r.col(1).cross(r.col(2));
  return r;
}

Eigen::VectorXd DoorTask::objectState() const {
  const Eigen::Matrix3d l = latchFrame().linear();
  Eigen::VectorXd s(11);
  s.head<3>() = graspPoint();
  s.segment<3>(3) = -l.col(1);
  s[6] = hinge();
  s[7] = latch();
  s.segment<3>(8) = graspPoint() - tcp().translation();
  return s;
}

Eigen::VectorXd DoorTask::expertAction() {
  const Eigen::Isometry3d t = tcp();
  const Eigen::Vector3d g = graspPoint();
  const Eigen::Matrix3d l = latchFrame().linear();
  const Eigen::Vector3d out = -l.col(1);  // the handle axis, out towards the robot
  const double opening = gripperGap();
  // Orientation error towards the grasp orientation (axis-angle, world).
  const Eigen::AngleAxisd err(graspRotation() * t.linear().transpose());
  const Eigen::Vector3d turn_to_grasp = err.angle() * err.axis();
  const double to_grasp = (t.translation() - g).norm();
  // Held while the fingers are closed on the base, the tcp within 6 cm of the grasp point (it may
  // slide out along the base as the door is pulled).
  if (holding(opening, grasp_.width, grasp_.hold_slack, to_grasp, 0.06)) {
    // Turn the handle up (about its axis, the hand rolling with it: the way the wrist's last joint
    // has room for) towards -1.4 rad, and pull out along the door's normal once the latch is free.
    const double free = smoothstep(0.9, 1.2, -latch());
    const Eigen::Vector3d roll = out * std::max(0.0, 1.4 + latch());
    // The pull fades out as the door nears 0.37 rad (its stop is at 0.4), so that the hand holds
    // it open instead of tearing off the handle.
    // The target keeps the tcp where it is along the handle axis (a hand that slid out along it
    // does not push the door back) and only pulls it onto the axis.
    const double along = (t.translation() - g).dot(out);
    const Eigen::Vector3d pull = g + out * (along + 0.12 * free * (1 - smoothstep(0.3, 0.37, hinge())));
    Eigen::VectorXd a = expertMove(pull, turn_to_grasp + roll, 0.6, kGripClose, 0.35);
    a.segment<3>(3) = saturate<Eigen::Vector3d>(a.segment<3>(3), 1.0, 0.2);
    return a;
  }
  // Line up on the handle axis 8 cm out, then slide in along it; the gripper closes as the tcp
  // comes from 2.5 to 1 cm of the grasp point (a band wider than the 5 mm an action's noise moves it).
  const Eigen::Vector3d target = approachPoint(t.translation(), g, -out, 0.08, 0.005, 0.03);
  const double from_grasp = (t.translation() - g).norm();
  const double grip = 1 - (1 - grasp_.approach_grip) * smoothstep(grasp_.close_band[0], grasp_.close_band[1], from_grasp);
  return expertMove(target, turn_to_grasp, grasp_.approach_gain, grip, 0.6);
}

}  // namespace mb
