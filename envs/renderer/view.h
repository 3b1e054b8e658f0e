#pragma once
// The three views of the benchmark and how an image is asked for.

#include <array>
#include <string>

namespace mb {

/// `full` draws everything; `no-robot` hides links whose role is Robot (end effectors stay).
enum class View { Full, NoRobot };

/// Parses "full" or "no-robot"; throws std::invalid_argument naming the bad value otherwise.
View parseView(const std::string& name);
std::string viewName(View view);

/// The lights of an RGB image: a key and a fill directional light fixed in the world frame, plus
/// ambient. The defaults are the benchmark's tasks' lighting; the synthetic clips vary them.
struct Lighting {
  std::array<float, 3> key_direction{0.35f, 0.25f, 1.0f};    ///< towards the key light, world frame (any length)
  std::array<float, 3> fill_direction{-0.6f, -0.7f, 0.45f};  ///< towards the fill light, world frame
  std::array<float, 3> key{0.60f, 0.60f, 0.60f};             ///< key diffuse RGB intensity, 0..1
  std::array<float, 3> fill{0.30f, 0.30f, 0.30f};            ///< fill diffuse RGB intensity, 0..1
  std::array<float, 3> ambient{0.30f, 0.30f, 0.30f};         ///< ambient RGB intensity, 0..1
  std::array<float, 3> background{0.6f, 0.6f, 0.6f};         ///< clear color where nothing is drawn, 0..1
};

/// What to draw: the view, whether to draw the red end-effector marker, and the image size.
struct RenderOptions {
  View view = View::Full;
  bool marker = false;
  int width = 224, height = 224;
  /// Marker disk radius (pixels) at 224 x 224; scaled with the image height.
  double marker_radius_224 = 5.0;
  /// Lights and background of RGB images (depth and segmentation ignore them).
  Lighting lighting;
};

}  // namespace mb
