#include "envs/tasks/metaworld/button_press_topdown.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

namespace mb {

namespace {
const TaskRegistration kRegistration("metaworld/button-press-topdown",
                                     [] { return std::make_unique<ButtonPressTopdownTask>(); });
constexpr double kCapTop = 0.308;     ///< cap top above the box frame at q = 0 (m), assets/objects/button_box.urdf
constexpr double kTravel = 0.06;      ///< button travel (m)
constexpr double kFingertip = 0.011;  ///< fingertips below the tcp (m)
}  // namespace

ButtonPressTopdownTask::ButtonPressTopdownTask() : MetaWorldTask("metaworld/button-press-topdown", 125) {
  box_ = addAssetBody(*building_, "button_box", "objects/button_box.urdf", poseXYZYaw(0, 0.85, 0), true, 1.0);
  button_link_ = building_->bodies[box_].model->linkIndex("button");
  hand_init_ = Eigen::Vector3d(0, 0.4, 0.2);  // Meta-World's hand_init for this task
  info_.cameras = {"corner"};
  finalizeMetaWorld({metaWorldCorner("corner")});
}

Eigen::Vector3d ButtonPressTopdownTask::capTop() const {
  return world_->linkPose(box_, 0) * Eigen::Vector3d(0, 0, kCapTop + world_->jointPosition(box_, button_link_));
}

void ButtonPressTopdownTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // Meta-World's obj_low/high (-0.1, 0.8) .. (0.1, 0.9) for the box; the button starts up.
  const Eigen::Vector3d p = sampleUniform(rng, {-0.1, 0.8, 0.0}, {0.1, 0.9, 0.0});
  world_->setBasePose(box_, poseXYZYaw(p.x(), p.y(), p.z()));
  world_->setJointPosition(box_, button_link_, 0.0);
  pressed_top_ = p + Eigen::Vector3d(0, 0, kCapTop - kTravel);
}

bool ButtonPressTopdownTask::successPredicate() const { return capTop().z() - pressed_top_.z() <= 0.024; }

Eigen::VectorXd ButtonPressTopdownTask::objectState() const {
  Eigen::VectorXd s(7);
  s << capTop(), world_->jointPosition(box_, button_link_), pressed_top_;
  return s;
}

Eigen::VectorXd ButtonPressTopdownTask::expertAction() {
  // Meta-World's policy (gain 25, gripper closed): above the button, then down onto it. Here the
  // two blend: the hover over the cap falls smoothly as the hand lines up above it, down to a
  // waypoint 3 cm below the end of travel, so the press saturates until the button stops.
  const Eigen::Vector3d h = hand();
  const Eigen::Vector3d c = capTop();
  const double lateral = (h.head<2>() - c.head<2>()).norm();
  const double press = pressed_top_.z() + kFingertip - 0.03;
  const double hover = c.z() + kFingertip + 0.04 - press;
  return expertMove({c.x(), c.y(), press + funnelHeight(lateral, hover, 0.01, 0.04)}, 25, kGripClose);
}

}  // namespace mb
