#pragma once
// Offscreen OpenGL rendering of a World through OSMesa (llvmpipe): RGB, depth and segmentation.
// Rendering reads the World; it never changes the physics.

#include "envs/physics/world.h"
#include "envs/renderer/camera.h"
#include "envs/renderer/view.h"

#include <opencv2/core.hpp>
#include <memory>
#include <vector>

namespace mb {

class Renderer {
 public:
  /// Creates an OSMesa context for the calling thread's use; geometry of `scene` is uploaded once.
  /// Throws std::runtime_error if OSMesa cannot create a context.
  explicit Renderer(std::shared_ptr<const Scene> scene);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// RGB image (CV_8UC3, RGB channel order, row 0 at the top). `markers` are world points (m)
  /// drawn as red disks when options.marker is set.
  cv::Mat rgb(const World& world, const Camera& camera, const RenderOptions& options,
              const std::vector<Eigen::Vector3d>& markers = {});
  /// Depth along the view axis in meters (CV_32FC1); background is Camera::far.
  cv::Mat depth(const World& world, const Camera& camera, const RenderOptions& options);
  /// Segmentation (CV_32SC2): per pixel (body index, link index), (-1, -1) for background.
  cv::Mat segmentation(const World& world, const Camera& camera, const RenderOptions& options);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mb
