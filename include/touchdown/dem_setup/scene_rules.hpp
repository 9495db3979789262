#pragma once
/// \file
/// Scene rules that every DEM backend applies with the same messages, so that the backends accept
/// the same scenes: the elastic-plastic rolling law's pairs, and the rigid clumps (templates,
/// bodies, and their members as the particles say). Host only; both throw InvalidSceneError
/// naming the key.

#include <vector>

#include "touchdown/scene.hpp"

namespace touchdown::dem_setup {

/// The elastic-plastic rolling law keeps a torque per contact, which the sphere-sphere and
/// sphere-plane contacts store: a mesh or capsule pair with rolling friction under it is refused.
/// `used_by_particles[m]`: material m is some particle's.
void validate_rolling_models(const Scene& scene, const std::vector<bool>& used_by_particles);

/// Clumps (docs/theory/dem.md, "Clumps"): no periodic axes or bonds with them; templates and
/// bodies well formed; the members where the pose puts them and moving rigidly with it.
/// Normalises each body's orientation. Call after the particles' own checks.
void validate_clumps(Scene& scene);

}  // namespace touchdown::dem_setup
