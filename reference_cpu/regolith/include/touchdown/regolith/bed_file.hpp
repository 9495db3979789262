#pragma once
/// \file
/// Saving a generated bed for reuse by scene files: a run file (io/, format "touchdown-run") with
/// one frame holding the settled particles, which a scene loads with
/// `particles: - from_run: {file: BED.h5}` (materials are matched by name). A clump bed's frame
/// keeps its clumps (templates, the settled records at rest, the member map), which from_run
/// restores as clumps.

#include <filesystem>
#include <string>

#include "touchdown/regolith/bed_generator.hpp"

namespace touchdown::regolith {

/// Writes DIRECTORY/STEM.h5 (+ .xdmf and an empty history CSV) and returns the .h5 path. The
/// metadata's scene text is a YAML comment block with the spec and the measured statistics.
std::filesystem::path save_bed(const GeneratedBed& bed, const BedSpec& spec,
                               const std::filesystem::path& directory, const std::string& stem);

/// The YAML comment block save_bed() records (seed, sizes, region, statistics, timing).
std::string describe_bed(const GeneratedBed& bed, const BedSpec& spec);

}  // namespace touchdown::regolith
