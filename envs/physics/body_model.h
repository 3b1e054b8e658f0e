#pragma once
// Static description of one articulated body (the "model"): links, joints, inertia and geometry,
// as read from a URDF file. Nothing here changes during simulation.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace mb {

/// Geometry of one visual or collision element, posed in its link frame (meters).
struct Geometry {
  enum class Kind { Box, Sphere, Cylinder, Mesh };
  Kind kind = Kind::Box;
  /// Box: full extents (m). Sphere: x = radius (m). Cylinder: x = radius, y = length along local z (m).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// Mesh only: vertices in the mesh's own frame (m, after the URDF scale), and triangles.
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;  ///< per vertex, unit length (mesh only)
  std::vector<Eigen::Vector3i> triangles;
  std::string mesh_file;                 ///< mesh only: the file it came from
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< element pose in the link frame
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};              ///< visual color, components in [0, 1]
  /// Procedural surface pattern the renderer draws over `rgba` in RGB images (Plain: none).
  enum class Pattern { Plain, Checker, Stripes, Speckle };
  Pattern pattern = Pattern::Plain;
  double pattern_period = 0.05;  ///< pattern repeat length (m), along the element frame's axes
};

enum class JointType { Fixed, Revolute, Prismatic, Floating };

/// One link and the joint that connects it to its parent (none for the base link).
struct LinkModel {
  std::string name;
  int parent = -1;                      ///< index into BodyModel::links; -1 for the base
  JointType joint = JointType::Fixed;   ///< joint to the parent (Fixed or Floating for the base)
  std::string joint_name;
  /// Joint frame (= this link's frame at zero joint position) in the parent link frame.
  Eigen::Isometry3d parent_to_joint = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit joint axis in this link frame
  double lower = 0, upper = 0;          ///< joint limits (rad or m); lower > upper means unlimited
  double effort = 0;                    ///< maximum joint effort (N m or N)
  double velocity = 0;                  ///< maximum joint speed (rad/s or m/s)
  double damping = 0;                   ///< viscous damping (N m s/rad or N s/m)
  double friction = 0;                  ///< dry friction (N m or N)
  double mass = 0;                      ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       ///< center of mass in the link frame (m)
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();   ///< principal moments about the COM along link axes (kg m^2)
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;

  bool movable() const { return joint == JointType::Revolute || joint == JointType::Prismatic; }
  bool limited() const { return movable() && lower <= upper; }
};

/// An articulated body: links[0] is the base; every other link's parent precedes it.
struct BodyModel {
  std::string name;
  std::string source;                   ///< file the model was read from
  bool fixed_base = true;
  std::vector<LinkModel> links;

  /// Index of the link called `name`; throws std::runtime_error naming the body if absent.
  int linkIndex(const std::string& name) const;
  /// Number of movable (revolute or prismatic) joints.
  int dofCount() const;
};

}  // namespace mb
