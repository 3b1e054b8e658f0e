#include "envs/renderer/camera.h"

#include <cmath>
#include <stdexcept>

namespace mb {

Eigen::Isometry3d Camera::view() const {
  const Eigen::Vector3d forward_raw = target - eye;
  if (!(forward_raw.norm() > 0))
    throw std::invalid_argument("camera '" + name + "': eye and target coincide");
  const Eigen::Vector3d forward = forward_raw.normalized();  // camera -z, world frame
  Eigen::Vector3d side = forward.cross(up);                   // camera +x, world frame
  if (side.norm() < 1e-9 * std::max(1.0, up.norm())) {
    // `up` is parallel to the viewing direction (or zero): any perpendicular will do; pick the
    // world axis least aligned with the view so the result is still well defined.
    const Eigen::Vector3d alt = std::abs(forward.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    side = forward.cross(alt);
  }
  side.normalize();
  const Eigen::Vector3d cam_up = side.cross(forward);        // camera +y, world frame

  Eigen::Matrix3d r;  // rows: camera axes expressed in the world frame
  r.row(0) = side.transpose();
  r.row(1) = cam_up.transpose();
  r.row(2) = -forward.transpose();
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = r;
  x.translation() = -r * eye;
  return x;
}

Eigen::Matrix4d Camera::projection(int width, int height) const {
  if (width < 1 || height < 1)
    throw std::invalid_argument("camera '" + name + "': image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is not positive");
  const double f = 1.0 / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  const double aspect = static_cast<double>(width) / height;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far + near) / (near - far);
  p(2, 3) = 2.0 * far * near / (near - far);
  p(3, 2) = -1.0;
  return p;
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& world_point, int width, int height) const {
  const Eigen::Vector3d c = view() * world_point;  // camera frame (m)
  const double depth = -c.z();
  const double f = 1.0 / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  const double aspect = static_cast<double>(width) / height;
  const double ndc_x = f / aspect * c.x() / depth;
  const double ndc_y = f * c.y() / depth;
  return Eigen::Vector3d(0.5 * (ndc_x + 1.0) * width, 0.5 * (1.0 - ndc_y) * height, depth);
}

}  // namespace mb
