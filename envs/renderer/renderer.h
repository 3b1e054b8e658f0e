#pragma once
// Offscreen OpenGL rendering of a World through OSMesa (llvmpipe): RGB, depth and segmentation.
// Rendering reads the World; it never changes the physics.
//
// Every visual of every link is drawn at World::linkPose(body, link) * Geometry::origin with
// fixed-function OpenGL (RenderOptions::lighting: two directional lights fixed in the world frame plus ambient; material
// color Geometry::rgba, alpha ignored). The same World state gives bit-identical images, whatever
// LP_NUM_THREADS is. Closed surfaces (boxes, spheres, cylinders, and meshes that are closed and
// wound counter-clockwise seen from outside) are drawn with back faces culled, so a camera inside
// one sees through it; open meshes show from both sides. View::NoRobot hides links whose
// BodySpec::role is LinkRole::Robot in all three kinds of image.
//
// Threads: each Renderer owns one OSMesa context, made current for the duration of each call and
// released afterwards. Distinct Renderers may render concurrently in different threads; one
// Renderer may be used by different threads one after another, but not concurrently.

#include "envs/physics/world.h"
#include "envs/renderer/camera.h"
#include "envs/renderer/view.h"

#include <opencv2/core.hpp>
#include <memory>
#include <vector>

namespace mb {

class Renderer {
 public:
  /// Creates this renderer's own OSMesa context and compiles one display list per visual of
  /// `scene` (done once). Throws std::runtime_error if OSMesa cannot create a context, and
  /// std::invalid_argument for a null scene or a BodySpec whose roles do not match its links.
  explicit Renderer(std::shared_ptr<const Scene> scene);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// RGB image (CV_8UC3, RGB channel order, row 0 at the top), options.width x options.height
  /// (any positive size; std::invalid_argument otherwise, or if `world` was not built from this
  /// renderer's Scene). `markers` are world points (m) drawn as red disks when options.marker is
  /// set: filled (255, 0, 0), not anti-aliased, centered on the pixel containing
  /// Camera::project(point), radius round(marker_radius_224 * height / 224) px (at least 1);
  /// points behind the camera are skipped. The first call of a renderer compiles llvmpipe
  /// shaders (tens of ms); later calls reuse them.
  cv::Mat rgb(const World& world, const Camera& camera, const RenderOptions& options,
              const std::vector<Eigen::Vector3d>& markers = {});
  /// Depth along the view axis in meters (CV_32FC1), from the 24-bit depth buffer, linearized;
  /// background is exactly Camera::far.
  cv::Mat depth(const World& world, const Camera& camera, const RenderOptions& options);
  /// Segmentation (CV_32SC2): per pixel (body index in the Scene, link index in its BodyModel),
  /// (-1, -1) for background. Exact: drawn unlit in flat colors R,G = body + 1 and B,A = link + 1
  /// (16 bits each, little-endian), then decoded.
  cv::Mat segmentation(const World& world, const Camera& camera, const RenderOptions& options);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mb
