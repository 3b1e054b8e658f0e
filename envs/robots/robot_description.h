#pragma once
// What a robot is, as data: the URDF of its arm and hand, and the small description file that
// names the hand's parts (format: docs/robots.md). Nothing about a robot's joint count or its
// fingers is a constant of the code.

#include <string>
#include <utility>
#include <vector>

namespace mb {

/// One actuated finger joint of a hand: its link and the joint values (m or rad) of the open and
/// closed hand. open < closed is allowed (a finger that closes towards its upper limit).
struct FingerDescription {
  std::string link;   ///< BodyModel link name of the finger (its joint is the one above it)
  double open = 0;    ///< joint value with the hand fully open
  double closed = 0;  ///< joint value with the hand fully closed
};

/// A robot description file, parsed. The arm is the chain of movable joints from the URDF's base
/// link to `grasp_frame`; every finger gets one position servo after the arm's, in this order.
struct RobotDescription {
  std::string file;         ///< the description file it was read from (for error messages)
  std::string urdf;         ///< absolute path of the URDF
  std::string grasp_frame;  ///< link whose frame is the grasp frame (z axis out of the hand)
  std::string hand_root;    ///< this link and every link below it form the end effector
  std::vector<FingerDescription> fingers;  ///< actuated fingers, in servo and action order
  /// The hand's gap (m) between its opposed pads at the grasp frame as a function of its opening
  /// (Robot::gripperOpening, joint units): (opening, gap) pairs, openings increasing, linear between
  /// them. Empty when the opening is the gap itself (the two-finger gripper).
  std::vector<std::pair<double, double>> gap;
};

/// Reads a description file (YAML: urdf, grasp_frame, hand.root, hand.fingers[{link, open,
/// closed}], optionally hand.gap[[opening, gap], ...]); the urdf path is relative to the file's folder unless absolute. Throws
/// std::runtime_error naming the file and the problem for a missing file, bad YAML, a missing or
/// mistyped key, a finger whose open and closed values are equal, or a gap table with fewer than
/// two rows or openings not increasing. `fingers` may be empty.
RobotDescription loadRobotDescription(const std::string& path);

}  // namespace mb
