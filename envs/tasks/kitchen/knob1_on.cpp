#include "envs/tasks/kitchen/knob1_on.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/registry.h"

#include <algorithm>

namespace mb {

namespace {
const TaskRegistration kRegistration("kitchen/knob1-on", [] { return std::make_unique<Knob1OnTask>(); });
}  // namespace

Knob1OnTask::Knob1OnTask() : KitchenTask("kitchen/knob1-on", "left_cap2", "burners", "knob1", -1.57) {}

Eigen::Isometry3d Knob1OnTask::cage(double angle) const {
  // At angle 0 the knob frame has the world axes and the fin stands along z: approach +y, the
  // fingers open along x (across the fin), the tcp x axis down; the whole cage turns with the knob.
  Eigen::Matrix3d r;
  r.col(0) = -Eigen::Vector3d::UnitZ();
  r.col(1) = -Eigen::Vector3d::UnitX();
  r.col(2) = Eigen::Vector3d::UnitY();
  const Eigen::Isometry3d knob = jointFrame(interest_, angle);
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  g.linear() = knob.linear() * r;
  g.translation() = knob * Eigen::Vector3d(0, -kDepth, kUp);
  return g;
}

Eigen::VectorXd Knob1OnTask::ikSeed() {
  Eigen::VectorXd q(7);
  q << -1.389, 0.251, 1.673, -2.192, -2.710, 2.427, 0.791;
  return q;
}

Eigen::VectorXd Knob1OnTask::expertAction() {
  const double angle = interest_.value(*world_);
  const Eigen::Isometry3d now = cage(angle);
  const Eigen::Vector3d hand = tcp().translation();
  const Eigen::Vector3d in = now.linear().col(2);
  // Come in along the cage's axis onto the fin; once there, the target turns the cage towards the
  // goal, kLead ahead of the knob and less within kBand of the goal, fading in over the last
  // 2.5 cm. A knob pushed past either end of its range (where Bullet no longer holds it) is turned
  // back the same way.
  const double turn = 1 - smoothstep(kTurnNear, kTurnFar, (hand - now.translation()).norm());
  const double ahead = kLead * std::clamp((goal_ - angle) / kBand, -1.0, 1.0);
  Eigen::Isometry3d target = cage(angle + turn * ahead);
  target.translation() += approachPoint(hand, now.translation(), in, kStandoff, kAligned, kFunnel) - now.translation();
  Eigen::VectorXd a = expertMove(target, 0.0, ikSeed(), kGain);
  // The fingers stand wide open while the pads are in front of the fin and close to the cage's
  // width as they come over it; each servoes to its opening (m) like the arm's joints.
  const double out = (now.translation() - hand).dot(in);
  const double finger = kFinger + (kOpen - kFinger) * smoothstep(kShutNear, kShutFar, out);
  const Eigen::VectorXd q = proprio();
  Eigen::VectorXd goal = q;
  goal.tail<2>().setConstant(finger);
  a.tail<2>() = controller_->stepTowards(q, goal).tail<2>().cwiseMax(-1.0).cwiseMin(1.0);
  return a;
}

}  // namespace mb
