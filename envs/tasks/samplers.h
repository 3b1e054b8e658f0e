#pragma once
// Seeded samplers of initial placements.

#include <Eigen/Core>
#include <cmath>
#include <random>

namespace mb {

/// A point drawn uniformly from the box [low, high] (componentwise; low == high fixes a component).
/// Uses only the generator's raw output, so values are identical on every platform.
inline Eigen::Vector3d sampleUniform(std::mt19937_64& rng, const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) {
    const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
    p[i] = low[i] + u * (high[i] - low[i]);
  }
  return p;
}

/// A scalar drawn uniformly from [low, high].
inline double sampleUniform(std::mt19937_64& rng, double low, double high) {
  const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  return low + u * (high - low);
}

/// A standard normal value (Box-Muller over two draws from (0, 1)). Uses only the generator's raw
/// output, so values are identical on every platform (std::normal_distribution is not).
inline double sampleNormal(std::mt19937_64& rng) {
  const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  const double u2 = (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace mb
