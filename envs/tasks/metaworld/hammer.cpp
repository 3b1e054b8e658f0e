#include "envs/tasks/metaworld/hammer.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

#include <algorithm>
#include <cmath>

namespace mb {

namespace {
const TaskRegistration kRegistration("metaworld/hammer", [] { return std::make_unique<HammerTask>(); });
const Eigen::Vector3d kFace(0.16, 0.072, 0);      ///< striking face in the hammer frame (m), assets/objects/hammer.urdf
const Eigen::Vector3d kNailHead(0, -0.014, 0);    ///< nail head's front face in the nail frame (m)
/// Grasp point on the handle (hammer frame, m): 4.5 cm short of the centre of mass (x 0.145), so
/// that the head's weight turns the hammer in the fingers little; the fingers stay clear of the
/// head (its discs begin at x 0.122).
const Eigen::Vector3d kGrip(0.10, 0, 0);
const Eigen::Vector3d kBox(0.24, 0.85, 0);        ///< nail box position (m, world), Meta-World's
constexpr double kHandleRadius = 0.02;            ///< m
constexpr double kRestZ = 0.028;                  ///< handle centre of the hammer lying on the table (m)
constexpr double kStandoff = 0.05;                ///< the face lines up this far in front of the nail (m)
}  // namespace

HammerTask::HammerTask() : MetaWorldTask("metaworld/hammer", 125, downward(true)) {
  // Fingers along y (Meta-World's direction), across the handle. Friction 2 on the hammer, as
  // Meta-World's finger pads have.
  hammer_ = addAssetBody(*building_, "hammer", "objects/hammer.urdf", poseXYZYaw(0, 0.5, kRestZ), false, 2.0);
  box_ = addAssetBody(*building_, "nail_box", "objects/nail_box.urdf", poseXYZYaw(kBox.x(), kBox.y(), kBox.z()), true,
                      1.0);
  nail_link_ = building_->bodies[box_].model->linkIndex("nail");
  hand_init_ = Eigen::Vector3d(0, 0.4, 0.2);  // Meta-World's hand_init for this task
  info_.cameras = {"corner3"};
  finalizeMetaWorld({metaWorldCorner3("corner3")});
}

Eigen::Vector3d HammerTask::face() const { return world_->linkPose(hammer_, 0) * kFace; }

Eigen::Vector3d HammerTask::nailHead() const { return world_->linkPose(box_, nail_link_) * kNailHead; }

void HammerTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // Meta-World's obj_low/high (-0.1, 0.4) .. (0.1, 0.5) for the hammer, lying along x; the nail out.
  const Eigen::Vector3d p = sampleUniform(rng, {-0.1, 0.4, 0.0}, {0.1, 0.5, 0.0});
  // Lying on the table: the striking discs (radius 0.038) and the handle's end (0.02) touch it.
  Eigen::Isometry3d pose = poseXYZYaw(p.x(), p.y(), kRestZ);
  pose.rotate(Eigen::AngleAxisd(-std::atan2(0.018, 0.3), Eigen::Vector3d::UnitY()));
  world_->setBasePose(hammer_, pose);
  world_->setJointPosition(box_, nail_link_, 0.0);
}

bool HammerTask::successPredicate() const { return world_->jointPosition(box_, nail_link_) > 0.09; }

Eigen::VectorXd HammerTask::objectState() const {
  Eigen::VectorXd s(10);
  s << world_->linkPose(hammer_, 0).translation(), face(), world_->jointPosition(box_, nail_link_), nailHead();
  return s;
}

Eigen::VectorXd HammerTask::expertAction() {
  // Meta-World's policy (gain 10): down to the handle, grasp, lift the head to the nail's height
  // and push it in along +y. Here (gain 25): over the grasp point and down onto it in one move
  // (the hover falls as the hand lines up), the gripper closing gradually over the last 2 cm; once
  // closed on it, the hand moves so that the striking face goes to 5 cm in front of the nail head,
  // and the push along +y grows as the face lines up with the nail, to 1 cm past the driven-in
  // position. The face is measured, so a hammer sagging in the grip is corrected for.
  const Eigen::Vector3d h = hand();
  const Eigen::Vector3d grip = world_->linkPose(hammer_, 0) * kGrip;
  const double opening = robot().gripperOpening(*world_);
  if (holding(opening, 2 * kHandleRadius, 0.01, (h - grip).norm(), 0.03)) {
    const Eigen::Vector3d f = face();
    const Eigen::Vector3d nail = nailHead();
    const double align = std::hypot(f.x() - nail.x(), f.z() - nail.z());
    const double push = 1 - smoothstep(0.01, 0.025, align);
    const double driven_y = nail.y() + 0.1 - world_->jointPosition(box_, nail_link_) + 0.01;
    const double y = (nail.y() - kStandoff) + push * (driven_y - (nail.y() - kStandoff));
    return expertMove(h + (Eigen::Vector3d(nail.x(), y, nail.z()) - f), 25, kGripClose);
  }
  const double lateral = (h.head<2>() - grip.head<2>()).norm();
  const double from_grasp = std::max(0.0, h.z() - grip.z()) + 2 * std::max(0.0, lateral - 0.01);
  const double g = 1 - 2 * smoothstep(0.003, 0.02, from_grasp);
  return expertMove(grip + Eigen::Vector3d(0, 0, funnelHeight(lateral, 0.06, 0.01, 0.04)), 25, g);
}

}  // namespace mb
