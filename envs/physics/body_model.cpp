#include "envs/physics/body_model.h"

#include <stdexcept>

namespace mb {

int BodyModel::linkIndex(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link_name) return static_cast<int>(i);
  throw std::runtime_error(source + ": body '" + name + "' has no link named '" + link_name + "'");
}

int BodyModel::dofCount() const {
  int n = 0;
  for (const auto& l : links) n += l.movable() ? 1 : 0;
  return n;
}

}  // namespace mb
