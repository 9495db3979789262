#pragma once
/// \file
/// A clump's exact integrator state given with its record (Clump::body_state, a restart from a
/// run file), checked against the state both backends derive from the record, with the same rule
/// and messages for both. Host only.

#include <string>

#include "touchdown/scene.hpp"

namespace touchdown::dem_setup {

/// The integrators' state of `clump`: `derived` (what the set-up made of the record's pose and
/// motion) when the record carries no body_state, else its body_state once checked: finite, a
/// unit quaternion, and equal to `derived` within rounding. The tolerances are 1e-9 of the
/// clump's scales (`length_scale`: its bounding radius about the centre, m; `largest_moment`:
/// its largest principal moment, kg m^2), six orders above the set-up's rounding (~1e-16
/// relative) and far below any state a different pose or motion would give. Throws
/// InvalidSceneError naming `key`.body_state.<field>.
ClumpBodyState take_clump_body_state(const ClumpBodyState& derived, const Clump& clump,
                                     double length_scale, double largest_moment,
                                     const std::string& key);

}  // namespace touchdown::dem_setup
