#include "envs/renderer/view.h"

#include <stdexcept>

namespace mb {

View parseView(const std::string& name) {
  if (name == "full") return View::Full;
  if (name == "no-robot") return View::NoRobot;
  throw std::invalid_argument("unknown view '" + name + "' (valid views: full, no-robot)");
}

std::string viewName(View view) {
  switch (view) {
    case View::Full: return "full";
    case View::NoRobot: return "no-robot";
  }
  throw std::invalid_argument("invalid View value " + std::to_string(static_cast<int>(view)));
}

}  // namespace mb
