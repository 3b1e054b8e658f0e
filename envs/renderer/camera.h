#pragma once
// A named pinhole camera fixed in the world frame.

#include <Eigen/Geometry>
#include <string>

namespace mb {

struct Camera {
  std::string name;
  Eigen::Vector3d eye{1, 1, 1};      ///< camera position, world frame (m)
  Eigen::Vector3d target{0, 0, 0};   ///< point looked at, world frame (m)
  Eigen::Vector3d up{0, 0, 1};       ///< approximate up direction, world frame
  double fovy_deg = 45;              ///< vertical field of view (degrees)
  double near = 0.02, far = 10;      ///< clip planes (m)

  /// World-to-camera transform (OpenGL convention: camera looks along -z, y up).
  /// Throws std::invalid_argument if eye == target. If `up` is parallel to the viewing direction
  /// another world axis is used in its place.
  Eigen::Isometry3d view() const;
  /// OpenGL projection matrix (camera frame -> clip coordinates) for an image of width x height
  /// pixels: vertical field of view fovy_deg, aspect width / height, depth range [near, far] (m)
  /// mapped to NDC z in [-1, 1]. Throws std::invalid_argument if a size is not positive.
  Eigen::Matrix4d projection(int width, int height) const;
  /// Pixel coordinates (x right, y down, origin at the top-left corner) of a world point in an
  /// image of width x height; z of the result is the depth along the view axis (m), negative if
  /// the point is behind the camera. Coordinates are continuous: pixel column i covers
  /// [i, i + 1), so its center is at i + 0.5 (the same mapping the renderer rasterizes with).
  Eigen::Vector3d project(const Eigen::Vector3d& world_point, int width, int height) const;
};

}  // namespace mb
