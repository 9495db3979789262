/// Why session 7's CUDA deposition of the 2.0-dimer bed on the Eq. 6 domain stopped at the 25 %
/// overlap guard at t = 1.48 s (docs/validation.md, T10): a narrow column of the same deposition
/// (the bed generator's lattice, touchdown_earth_drop's soil: R = 45 mm +- 10 %, E = 48.8 MPa,
/// nu 0.3, 1370 kg/m^3, mu 0.44, e 0.35, dimers of member spacing 2.0 radii, Earth gravity, the
/// step 0.2 of the Rayleigh step) run with the guard opened (max_overlap_fraction 1) on the CPU
/// reference and on the CUDA backend under test (the host emulation, or the device with the
/// _gpu binary), printing the largest overlap / radius seen so far, the fastest grain and the
/// state's difference between the two backends. Not a test: it prints a table.
///
/// The lattice's cells (2.2 r_max B, B = 2 for this dimer) hold a solid fraction of about 0.07,
/// so the column before the fall is about 8 times the bed's depth: its last layers hit the pile
/// at about sqrt(2 g 7 depth). Two depths (0.8 m, the CPU runs' bed, and 1.94 m, the Eq. 6 bed)
/// tell the fall height's effect apart; the backends' agreement tells a backend fault apart.
///
/// Usage: backend_clump_deposition_study [--depth D] [--side S] [--time T] [--seed N]
///                                       [--reference-only]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "backend_targets.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/regolith/bed_generator.hpp"

namespace touchdown::backend_tests {
namespace {

Material soil() {
  Material m;
  m.name = "regolith (Table 1)";
  m.youngs_modulus = 48.8e6;
  m.poisson_ratio = 0.3;
  m.density = 1370.0;
  m.restitution = 0.35;
  m.friction = 0.44;
  return m;
}

double fastest(const Backend& b) {
  double v = 0.0;
  for (const Vec3& u : b.read_particles().particles.velocity) v = std::max(v, norm(u));
  return v;
}

double state_difference(const Backend& a, const Backend& b) {
  const ParticleSnapshot pa = a.read_particles(), pb = b.read_particles();
  double worst = 0.0;
  for (std::size_t i = 0; i < pa.particles.size(); ++i) {
    worst = std::max(worst, norm(pa.particles.position[i] - pb.particles.position[i]));
  }
  return worst;
}

int run(int argc, char** argv) {
  double depth = 1.94, side = 0.66, duration = 2.0;
  std::uint64_t seed = 1;
  bool reference_only = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const auto value = [&]() {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return std::strtod(argv[++k], nullptr);
    };
    if (a == "--depth") {
      depth = value();
    } else if (a == "--side") {
      side = value();
    } else if (a == "--time") {
      duration = value();
    } else if (a == "--seed") {
      seed = static_cast<std::uint64_t>(value());
    } else if (a == "--reference-only") {
      reference_only = true;
    } else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  regolith::BedSpec spec;
  spec.particle_material = soil();
  spec.wall_material = soil();
  spec.sizes = {0.9 * 0.045, 1.1 * 0.045};
  spec.region = regolith::BedRegion{{-0.5 * side, -0.5 * side, -depth}, {0.5 * side, 0.5 * side, 0.0}};
  spec.gravity = {0.0, 0.0, -9.81};
  spec.seed = seed;
  spec.time_step_fraction = 0.2;
  ClumpTemplate dimer;
  dimer.name = "dimer";
  dimer.member_offsets = {{-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};  // member spacing 2.0 radii
  dimer.member_radii = {1.0, 1.0};
  spec.clump_shape = dimer;
  Scene scene = regolith::deposition_scene(spec);
  scene.safety.max_overlap_fraction = 1.0;  // opened: the peak is what is measured
  double top = -1e30;
  for (const Vec3& x : scene.particles.position) top = std::max(top, x.z);
  std::printf("column %.3f x %.3f m, bed depth %.2f m: %zu dimers (%zu spheres), lattice top %.2f m "
              "above the floor; dt %.4e s; free-fall speed from the top %.1f m/s\n",
              side, side, depth, scene.clumps.bodies.size(), scene.particles.size(), top + depth,
              scene.time.step, std::sqrt(2.0 * 9.81 * (top + depth)));
  BackendOptions options;
  options.threads = 1;
  const auto reference = make_cpu_dem_backend(scene, options);
  std::unique_ptr<Backend> tested;
  Target target = targets_of_this_build()[0];  // double
  if (!reference_only) {
    if (const std::string reason = skip_reason(target); !reason.empty()) {
      std::printf("no %s: %s\n", target.name.c_str(), reason.c_str());
    } else {
      tested = make_target(target, scene);
    }
  }
  const double dt = scene.time.step;
  const auto steps = static_cast<std::int64_t>(std::ceil(duration / dt));
  const std::int64_t chunk = 2;  // an impact lasts several steps at 0.2 of the Rayleigh step
  const std::int64_t report = static_cast<std::int64_t>(std::ceil(0.1 / dt));
  double peak_r = 0.0, peak_t = 0.0, peak_time = 0.0, crossed = -1.0;
  std::printf("%8s %12s %12s %10s %12s %12s %14s\n", "t (s)", "peak ref", "peak tested",
              "t of peak", "overlap now", "fastest m/s", "max |dx| (m)");
  for (std::int64_t done = 0; done < steps; done += chunk) {
    reference->advance(chunk);
    const double o = reference->contact_statistics().max_overlap_fraction;
    if (o > peak_r) {
      peak_r = o;
      peak_time = static_cast<double>(done + chunk) * dt;
    }
    if (crossed < 0.0 && o > 0.25) crossed = static_cast<double>(done + chunk) * dt;
    if (tested) {
      tested->advance(chunk);
      peak_t = std::max(peak_t, tested->contact_statistics().max_overlap_fraction);
    }
    if ((done + chunk) % report < chunk || done + chunk >= steps) {
      std::printf("%8.3f %12.4f %12.4f %10.3f %12.4f %12.2f %14.3e\n",
                  static_cast<double>(done + chunk) * dt, peak_r, tested ? peak_t : NAN, peak_time,
                  o, fastest(*reference), tested ? state_difference(*reference, *tested) : NAN);
      std::fflush(stdout);
    }
  }
  std::printf("peak overlap / radius: reference %.4f at t = %.3f s%s\n", peak_r, peak_time,
              crossed >= 0.0 ? "" : " (never above the 0.25 guard)");
  if (crossed >= 0.0) std::printf("first above the 0.25 guard at t = %.3f s\n", crossed);
  return 0;
}

}  // namespace
}  // namespace touchdown::backend_tests

int main(int argc, char** argv) { return touchdown::backend_tests::run(argc, argv); }
