#pragma once
// The three views of the benchmark and how an image is asked for.

#include <string>

namespace mb {

/// `full` draws everything; `no-robot` hides links whose role is Robot (end effectors stay).
enum class View { Full, NoRobot };

/// Parses "full" or "no-robot"; throws std::invalid_argument naming the bad value otherwise.
View parseView(const std::string& name);
std::string viewName(View view);

/// What to draw: the view, whether to draw the red end-effector marker, and the image size.
struct RenderOptions {
  View view = View::Full;
  bool marker = false;
  int width = 224, height = 224;
  /// Marker disk radius (pixels) at 224 x 224; scaled with the image height.
  double marker_radius_224 = 5.0;
};

}  // namespace mb
