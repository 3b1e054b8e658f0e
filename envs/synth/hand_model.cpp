#include "envs/synth/hand_model.h"

#include <cmath>

namespace mb {

namespace {

Geometry capsuleAlongY(double length, double radius, const Eigen::Vector4f& rgba) {
  Geometry g;
  g.kind = Geometry::Kind::Cylinder;
  g.size = Eigen::Vector3d(radius, length, 0);
  // URDF cylinders run along local z; turn it onto +y and center it on the phalanx.
  g.origin = Eigen::Translation3d(0, length / 2, 0) * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX());
  g.rgba = rgba;
  return g;
}

Geometry sphere(const Eigen::Vector3d& at, double radius, const Eigen::Vector4f& rgba) {
  Geometry g;
  g.kind = Geometry::Kind::Sphere;
  g.size = Eigen::Vector3d(radius, 0, 0);
  g.origin = Eigen::Isometry3d(Eigen::Translation3d(at));
  g.rgba = rgba;
  return g;
}

struct Digit {
  const char* name;
  Eigen::Vector3d base;   ///< in the palm frame (m)
  double yaw;             ///< direction of the digit in the palm plane (rad about +z, 0 = +y)
  double lengths[3];      ///< phalanx lengths (m)
  double radius;          ///< proximal radius (m)
  double max_flex[3];     ///< flexion at curl 1 (rad)
};

// Adult hand proportions (phalanx lengths of an average adult hand).
const Digit kDigits[5] = {
    {"thumb", {0.035, 0.025, -0.008}, -0.9, {0.040, 0.032, 0.027}, 0.010, {0.5, 0.6, 0.7}},
    {"index", {0.028, 0.090, 0}, -0.05, {0.045, 0.025, 0.020}, 0.0095, {1.3, 1.4, 0.9}},
    {"middle", {0.009, 0.093, 0}, 0.0, {0.050, 0.030, 0.022}, 0.0095, {1.3, 1.4, 0.9}},
    {"ring", {-0.010, 0.090, 0}, 0.05, {0.047, 0.028, 0.021}, 0.009, {1.3, 1.4, 0.9}},
    {"pinky", {-0.028, 0.083, 0}, 0.12, {0.036, 0.021, 0.019}, 0.008, {1.3, 1.4, 0.9}},
};

}  // namespace

HandModel makeHand(const Eigen::Vector4f& rgba) {
  HandModel hand;
  auto body = std::make_shared<BodyModel>();
  body->name = "hand";
  body->source = "envs/synth/hand_model.cpp";
  body->fixed_base = false;
  LinkModel palm;
  palm.name = "palm";
  palm.joint = JointType::Floating;
  palm.mass = 0.4;
  palm.com = Eigen::Vector3d(0, 0.045, 0);
  palm.inertia = Eigen::Vector3d(3e-4, 2.6e-4, 5e-4);
  Geometry box;
  box.kind = Geometry::Kind::Box;
  box.size = Eigen::Vector3d(0.08, 0.095, 0.025);
  box.origin = Eigen::Isometry3d(Eigen::Translation3d(0, 0.0475, 0));
  box.rgba = rgba;
  palm.visuals.push_back(box);
  palm.visuals.push_back(sphere({0, 0, 0}, 0.022, rgba));  // wrist
  body->links.push_back(palm);
  hand.keypoints = {{"wrist", 0, {0, 0, 0}},
                    {"palm_center", 0, {0, 0.045, 0}},
                    {"palm_back", 0, {0, 0.045, 0.0125}},
                    {"palm_front", 0, {0, 0.045, -0.0125}},
                    {"palm_index_side", 0, {0.04, 0.07, 0}},
                    {"palm_pinky_side", 0, {-0.04, 0.07, 0}},
                    {"palm_thumb_side", 0, {0.04, 0.02, 0}}};
  for (const Digit& d : kDigits) {
    int parent = 0;
    for (int p = 0; p < 3; ++p) {
      LinkModel l;
      l.name = std::string(d.name) + std::to_string(p);
      l.parent = parent;
      l.joint = JointType::Revolute;
      l.joint_name = l.name + "_joint";
      if (p == 0)
        l.parent_to_joint = Eigen::Translation3d(d.base) * Eigen::AngleAxisd(d.yaw, Eigen::Vector3d::UnitZ());
      else
        l.parent_to_joint = Eigen::Isometry3d(Eigen::Translation3d(0, d.lengths[p - 1], 0));
      l.axis = -Eigen::Vector3d::UnitX();  // positive flexion curls towards the palm (-z)
      l.lower = 0;
      l.upper = d.max_flex[p];
      l.mass = 0.01;
      l.com = Eigen::Vector3d(0, d.lengths[p] / 2, 0);
      l.inertia = Eigen::Vector3d(2e-6, 5e-7, 2e-6);
      const double r = d.radius * (1.0 - 0.12 * p);
      l.visuals.push_back(capsuleAlongY(d.lengths[p], r, rgba));
      l.visuals.push_back(sphere({0, d.lengths[p], 0}, r, rgba));
      const int index = static_cast<int>(body->links.size());
      static const char* kJoint[3][2] = {{"mcp", "cmc"}, {"pip", "mcp"}, {"dip", "ip"}};
      const bool thumb = std::string(d.name) == "thumb";
      hand.keypoints.push_back({std::string(d.name) + "_" + kJoint[p][thumb ? 1 : 0], index, {0, 0, 0}});
      if (p == 2) hand.keypoints.push_back({std::string(d.name) + "_tip", index, {0, d.lengths[p], 0}});
      body->links.push_back(l);
      hand.joints.push_back(index);
      parent = index;
    }
  }
  hand.body = body;
  return hand;
}

std::vector<double> HandModel::curlAngles(double curl) const {
  std::vector<double> q;
  for (int link : joints) q.push_back(curl * body->links[link].upper);
  return q;
}

}  // namespace mb
