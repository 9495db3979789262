/// \file
/// touchdown_make_bed: generates a regolith bed by gravity deposition, prints its statistics and
/// timing, and saves it as a run file that scene files load with `particles: - from_run`.
///
///   touchdown_make_bed --width 0.6 --depth 0.4 --radius 0.02 0.025 --out beds --name small
///   touchdown_make_bed --lander-mass 1000 --landing-speed 4 --footprint 4.9
///       --radius 0.045 0.045 --backend cuda --out beds --name paper   # the paper's bed (GPU)

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "touchdown/errors.hpp"
#include "touchdown/regolith/bed_fabric.hpp"
#include "touchdown/regolith/bed_file.hpp"
#include "touchdown/regolith/bed_generator.hpp"
#include "touchdown/regolith/domain_size.hpp"

int main(int argc, char** argv) {
  using namespace touchdown;
  CLI::App app{"Generate a regolith bed by gravity deposition"};
  std::vector<double> radii{0.045, 0.045};
  double width = 0.0, depth = 0.0;
  regolith::DomainSizing sizing;
  std::string out_dir = "beds", name = "bed", backend_name = "cpu";
  regolith::BedSpec spec;
  spec.particle_material.name = "regolith";
  spec.particle_material.youngs_modulus = 48.8e6;  // paper, Table 1
  spec.particle_material.poisson_ratio = 0.3;
  spec.particle_material.density = 1370.0;
  spec.particle_material.restitution = 0.35;
  spec.particle_material.friction = 0.44;
  double gravity = 1.63;
  std::int64_t count = 0;
  int threads = 0;

  app.add_option("--radius", radii, "min and max radius, m (uniform)")->expected(2);
  app.add_option("--width", width, "square box side, m (or use the Eq. 6 options)");
  app.add_option("--depth", depth, "bed depth, m");
  app.add_option("--lander-mass", sizing.lander_mass, "Eq. 6: lander mass M, kg");
  app.add_option("--landing-speed", sizing.landing_speed, "Eq. 6: landing speed v, m/s");
  app.add_option("--footprint", sizing.footprint_width, "Eq. 6: footprint width, m");
  app.add_option("--alpha", sizing.alpha, "Eq. 6: coefficient alpha (0.42-0.8)");
  app.add_option("--gravity", gravity, "gravity, m/s^2 (downwards)");
  app.add_option("--seed", spec.seed, "random seed");
  app.add_option("--count", count, "number of spheres (default: fill at the assumed fraction)");
  app.add_option("--solid-fraction", spec.assumed_solid_fraction, "assumed solid fraction");
  app.add_option("--youngs-modulus", spec.particle_material.youngs_modulus, "Pa");
  app.add_option("--poisson-ratio", spec.particle_material.poisson_ratio, "");
  app.add_option("--density", spec.particle_material.density, "sphere density, kg/m^3");
  app.add_option("--restitution", spec.particle_material.restitution, "");
  app.add_option("--friction", spec.particle_material.friction, "");
  app.add_option("--step-fraction", spec.time_step_fraction, "time step / Rayleigh step");
  app.add_option("--tolerance", spec.kinetic_energy_tolerance, "settled: KE < this x M g d_max");
  app.add_option("--max-time", spec.max_settling_time, "give up after this simulated time, s");
  app.add_option("--backend", backend_name, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
  app.add_option("--threads", threads, "CPU threads (0: all)");
  app.add_option("--out", out_dir, "output folder");
  app.add_option("--name", name, "output file stem");
  std::string placement = "lattice";
  app.add_option("--placement", placement,
                 "lattice (default; settles into vertical columns) or random (random sequential "
                 "addition; docs/verification/soil_calibration.md section 12)")
      ->check(CLI::IsMember({"lattice", "random"}));
  app.add_option("--placement-fraction", spec.placement_solid_fraction,
                 "random placement: bounding-sphere solid fraction of the placement column");
  CLI11_PARSE(app, argc, argv);

  try {
    spec.placement = regolith::parse_bed_placement(placement, "--placement");
    spec.wall_material = spec.particle_material;
    spec.sizes = {radii[0], radii[1]};
    spec.gravity = {0.0, 0.0, -gravity};
    spec.backend = backend_name == "cuda" ? BackendKind::cuda : BackendKind::cpu;
    spec.options.threads = threads;
    if (count > 0) spec.particle_count = count;
    if (sizing.lander_mass > 0.0) {
      sizing.gravity = gravity;
      spec.region = regolith::bed_region_from_eq6(sizing);
      fmt::print("Eq. 6: H = {:.4g} m, D = {:.4g} m, box {:.4g} x {:.4g} x {:.4g} m\n",
                 regolith::equivalent_drop_height(sizing), regolith::influence_depth(sizing),
                 spec.region.upper.x - spec.region.lower.x, spec.region.upper.y - spec.region.lower.y,
                 spec.region.upper.z - spec.region.lower.z);
    } else {
      if (!(width > 0.0 && depth > 0.0)) {
        throw InvalidSceneError("give --width and --depth, or the Eq. 6 options (--lander-mass ...)");
      }
      spec.region = regolith::BedRegion{{0.0, 0.0, -depth}, {width, width, 0.0}};
    }
    const regolith::GeneratedBed bed = regolith::generate_bed(spec);
    fmt::print("{}", regolith::describe_bed(bed, spec));
    const regolith::BedFabric f = regolith::measure_fabric(bed.scene);
    fmt::print("fabric: {} contacts, within {:g} deg of vertical {:.4f} (isotropic {:.4f}, smooth "
               "{:.4f}), F_zz {:.4f}, a_c {:.3f}, column excess {:.2f}\n",
               f.contacts, f.cone_degrees, f.vertical_fraction, f.isotropic_vertical_fraction,
               f.smooth_vertical_fraction, f.fabric_zz, f.vertical_anisotropy, f.column_excess);
    const auto path = regolith::save_bed(bed, spec, out_dir, name);
    fmt::print("saved {}\n", path.string());
    return 0;
  } catch (const InvalidSceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
