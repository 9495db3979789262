#include "touchdown/regolith/bed_file.hpp"

#include <fmt/format.h>

#include "touchdown/io/run_file.hpp"

namespace touchdown::regolith {

std::string describe_bed(const GeneratedBed& bed, const BedSpec& spec) {
  const BedStatistics& s = bed.statistics;
  // The lattice's text is unchanged (earlier files stay byte-identical); other placements say so.
  const std::string placement =
      spec.placement == BedPlacement::lattice
          ? std::string()
          : fmt::format("# placement {}, solid fraction {}, gap {} r_max\n", to_string(spec.placement),
                        spec.placement_solid_fraction, spec.placement_gap);
  return placement + fmt::format(
      "# touchdown regolith bed (gravity deposition)\n"
      "# seed {}, radii {} .. {} m, region [{}, {}] x [{}, {}] x [{}, {}] m, gravity [{}, {}, {}]\n"
      "# particle material '{}': E {} Pa, nu {}, density {} kg/m3, e {}, mu {}\n"
      "# {} spheres, settled after {:.4g} s ({} steps, step {:.4g} s), KE/(M g d) {:.3g}, "
      "wall time {:.1f} s\n"
      "# porosity {:.4f} (core z {:.4g} .. {:.4g} m), bulk density {:.1f} kg/m3, bed height "
      "{:.4f} m,\n"
      "# coordination {:.3f} (core {:.3f}), rattlers {:.3f}; {} grains ({} clumps)\n",
      spec.seed, spec.sizes.min_radius, spec.sizes.max_radius, spec.region.lower.x,
      spec.region.upper.x, spec.region.lower.y, spec.region.upper.y, spec.region.lower.z,
      spec.region.upper.z, spec.gravity.x, spec.gravity.y, spec.gravity.z,
      spec.particle_material.name, spec.particle_material.youngs_modulus,
      spec.particle_material.poisson_ratio, spec.particle_material.density,
      spec.particle_material.restitution, spec.particle_material.friction, s.particle_count,
      bed.settling_time, bed.steps, bed.scene.time.step, bed.final_kinetic_ratio, bed.wall_seconds,
      s.porosity, s.core_lower, s.core_upper, s.bulk_density, s.bed_height, s.coordination_number,
      s.core_coordination_number, s.rattler_fraction, s.grain_count, bed.scene.clumps.bodies.size());
}

std::filesystem::path save_bed(const GeneratedBed& bed, const BedSpec& spec,
                               const std::filesystem::path& directory, const std::string& stem) {
  const io::RunPaths paths = io::run_paths(directory, stem);
  io::RunMetadata metadata;
  metadata.scene_file = "(touchdown_make_bed)";
  metadata.scene_text = describe_bed(bed, spec);
  metadata.backend = spec.backend == BackendKind::cpu ? "cpu" : "cuda";
  metadata.precision = "double";
  metadata.threads = spec.options.threads;
  metadata.time_step = bed.scene.time.step;
  metadata.end_time = bed.settling_time;
  for (const Material& m : bed.scene.materials) metadata.material_names.push_back(m.name);
  for (const Plane& p : bed.scene.planes) metadata.plane_names.push_back(p.name);
  io::FrameFields fields;
  fields.velocity = false;
  fields.angular_velocity = false;
  fields.force = false;
  io::RunWriter writer(paths, metadata, fields, {});
  ParticleSnapshot snapshot;
  snapshot.particles = bed.scene.particles;
  snapshot.force.assign(bed.scene.particles.size(), Vec3{});
  snapshot.torque.assign(bed.scene.particles.size(), Vec3{});
  // A clump bed keeps its clumps (the frame's clumps group: templates, the settled records at
  // rest, the member map), so that from_run gives them back as clumps, not as loose members.
  writer.write_frame(bed.settling_time, bed.steps, snapshot, {}, {}, bed.scene.clumps);
  writer.close("completed", "settled bed");
  return paths.hdf5;
}

}  // namespace touchdown::regolith
