#pragma once
// A floating articulated right hand built from primitives, with 27 named keypoints: the actor of
// the synthetic egocentric clips. Palm frame: origin at the wrist, +y towards the middle finger,
// +z out of the back of the hand, +x towards the thumb (meters).

#include "envs/physics/body_model.h"

#include <memory>
#include <string>
#include <vector>

namespace mb {

/// A point fixed to one link of the hand.
struct HandKeypoint {
  std::string name;
  int link = 0;                                     ///< BodyModel link index
  Eigen::Vector3d offset = Eigen::Vector3d::Zero(); ///< in the link frame (m)
};

/// The hand's model and its keypoints.
struct HandModel {
  std::shared_ptr<BodyModel> body;      ///< floating base = palm; 15 revolute flexion joints
  std::vector<HandKeypoint> keypoints;  ///< 27 points: wrist, palm, and four per digit
  /// Flexion joint angles (rad) for a grip closure `curl` in [0, 1], in BodyModel joint order.
  std::vector<double> curlAngles(double curl) const;
  /// Link indices of the movable joints, in BodyModel order.
  std::vector<int> joints;
};

/// Builds the hand with skin color `rgba`.
HandModel makeHand(const Eigen::Vector4f& rgba);

}  // namespace mb
