#include "envs/physics/sim_state.h"

#include <stdexcept>

namespace mb {

uint64_t fnv1a(const void* data, size_t size, uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::vector<double> SimState::flatten() const {
  std::vector<double> v{time};
  for (const auto& b : bodies) {
    v.insert(v.end(), b.base_position.data(), b.base_position.data() + 3);
    v.insert(v.end(), b.base_orientation.coeffs().data(), b.base_orientation.coeffs().data() + 4);
    v.insert(v.end(), b.base_linear_velocity.data(), b.base_linear_velocity.data() + 3);
    v.insert(v.end(), b.base_angular_velocity.data(), b.base_angular_velocity.data() + 3);
    v.insert(v.end(), b.q.begin(), b.q.end());
    v.insert(v.end(), b.qdot.begin(), b.qdot.end());
    v.insert(v.end(), b.targets.begin(), b.targets.end());
  }
  return v;
}

SimState SimState::unflatten(const std::vector<double>& values, const SimState& shape) {
  SimState s = shape;
  size_t i = 0;
  auto take = [&](double* dst, size_t n) {
    if (i + n > values.size()) throw std::runtime_error("state vector too short for this scene");
    for (size_t k = 0; k < n; ++k) dst[k] = values[i++];
  };
  take(&s.time, 1);
  for (auto& b : s.bodies) {
    take(b.base_position.data(), 3);
    take(b.base_orientation.coeffs().data(), 4);
    take(b.base_linear_velocity.data(), 3);
    take(b.base_angular_velocity.data(), 3);
    take(b.q.data(), b.q.size());
    take(b.qdot.data(), b.qdot.size());
    take(b.targets.data(), b.targets.size());
  }
  if (i != values.size()) throw std::runtime_error("state vector too long for this scene");
  return s;
}

uint64_t SimState::hash() const {
  const std::vector<double> v = flatten();
  return fnv1a(v.data(), v.size() * sizeof(double));
}

}  // namespace mb
