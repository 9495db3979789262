#pragma once
/// \file
/// Each particle's share of the bed's mass, for the absorbing planes' bulk density: a free
/// sphere's own mass, a clump member's part of its clump's, M r_k^3 / sum r^3, so that a clump
/// counts once. One implementation for both backends (the CPU reference's clump bodies and the
/// CUDA backend's host copy of them), so both start from bitwise the same boundary. Host only.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace touchdown::dem_setup {

/// `masses` per particle (a clump member holds its clump's mass M or its own sphere's: it is
/// replaced), `radius` per particle; `bodies` any range of clump bodies with members `first`,
/// `count` (the member particles first .. first + count - 1) and `mass` (M).
template <class Bodies>
std::vector<double> clump_mass_shares(const std::vector<double>& masses,
                                      const std::vector<double>& radius, const Bodies& bodies) {
  std::vector<double> out = masses;
  for (const auto& body : bodies) {
    double sum = 0.0;
    for (std::int32_t k = 0; k < body.count; ++k) {
      const double r = radius[static_cast<std::size_t>(body.first + k)];
      sum += r * r * r;
    }
    for (std::int32_t k = 0; k < body.count; ++k) {
      const auto i = static_cast<std::size_t>(body.first + k);
      out[i] = body.mass * (radius[i] * radius[i] * radius[i] / sum);
    }
  }
  return out;
}

}  // namespace touchdown::dem_setup
