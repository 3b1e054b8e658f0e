#pragma once
// Small bodies built in code for physics tests.

#include "envs/physics/body_model.h"

#include <memory>

namespace mb::testing {

/// A fixed-base arm of `links` revolute links (alternating z and y axes, 0.2 m apart), boxes as
/// geometry, 1 kg each.
inline std::shared_ptr<BodyModel> makeArm(int links = 3) {
  auto m = std::make_shared<BodyModel>();
  m->name = "arm";
  m->source = "test";
  m->fixed_base = true;
  LinkModel base;
  base.name = "base";
  m->links.push_back(base);
  for (int i = 0; i < links; ++i) {
    LinkModel l;
    l.name = "l" + std::to_string(i);
    l.parent = i;
    l.joint = JointType::Revolute;
    l.parent_to_joint = Eigen::Translation3d(0, 0, i == 0 ? 0.1 : 0.2) * Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d::UnitX());
    l.axis = (i % 2 == 0) ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    l.lower = -2.5;
    l.upper = 2.5;
    l.effort = 50;
    l.mass = 1.0;
    l.com = Eigen::Vector3d(0.01, 0, 0.1);
    l.inertia = Eigen::Vector3d(0.004, 0.004, 0.001);
    Geometry g;
    g.kind = Geometry::Kind::Box;
    g.size = Eigen::Vector3d(0.04, 0.04, 0.18);
    g.origin = Eigen::Translation3d(0, 0, 0.1) * Eigen::Isometry3d::Identity();
    l.collisions.push_back(g);
    l.visuals.push_back(g);
    m->links.push_back(l);
  }
  return m;
}

/// A floating 5 cm cube of 0.1 kg.
inline std::shared_ptr<BodyModel> makeCube() {
  auto m = std::make_shared<BodyModel>();
  m->name = "cube";
  m->source = "test";
  m->fixed_base = false;
  LinkModel l;
  l.name = "cube";
  l.joint = JointType::Floating;
  l.mass = 0.1;
  l.inertia = Eigen::Vector3d::Constant(0.1 * 0.05 * 0.05 / 6);
  Geometry g;
  g.kind = Geometry::Kind::Box;
  g.size = Eigen::Vector3d::Constant(0.05);
  l.collisions.push_back(g);
  l.visuals.push_back(g);
  m->links.push_back(l);
  return m;
}

/// A static floor slab whose top is at z = 0.
inline std::shared_ptr<BodyModel> makeFloor() {
  auto m = std::make_shared<BodyModel>();
  m->name = "floor";
  m->source = "test";
  m->fixed_base = true;
  LinkModel l;
  l.name = "floor";
  Geometry g;
  g.kind = Geometry::Kind::Box;
  g.size = Eigen::Vector3d(2, 2, 0.1);
  g.origin = Eigen::Translation3d(0, 0, -0.05) * Eigen::Isometry3d::Identity();
  l.collisions.push_back(g);
  l.visuals.push_back(g);
  m->links.push_back(l);
  return m;
}

}  // namespace mb::testing
