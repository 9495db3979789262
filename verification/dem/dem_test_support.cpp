#include "dem_test_support.hpp"

#include <cmath>
#include <stdexcept>

#include "touchdown/cpu_dem_backend.hpp"

namespace touchdown::verification {

double HertzImpact::max_overlap() const {
  return std::pow(15.0 * effective_mass * approach_speed * approach_speed /
                      (16.0 * effective_modulus * std::sqrt(effective_radius)),
                  0.4);
}

double HertzImpact::max_force() const {
  return (4.0 / 3.0) * effective_modulus * std::sqrt(effective_radius) *
         std::pow(max_overlap(), 1.5);
}

double hertz_contact_time_factor() {
  return 0.8 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
}

double HertzImpact::contact_time() const {
  return hertz_contact_time_factor() * max_overlap() / approach_speed;
}

Material make_material(double youngs_modulus, double poisson_ratio, double density,
                       double restitution, double friction, NormalForceModel model) {
  Material m;
  m.name = "test";
  m.youngs_modulus = youngs_modulus;
  m.poisson_ratio = poisson_ratio;
  m.density = density;
  m.restitution = restitution;
  m.friction = friction;
  m.normal_force_model = model;
  return m;
}

double sphere_mass(double radius, double density) {
  return density * (4.0 / 3.0) * M_PI * radius * radius * radius;
}

Scene head_on_scene(const Material& material, double radius, double relative_speed,
                    double time_step) {
  Scene scene;
  scene.materials.push_back(material);
  scene.particles.add({-radius, 0.0, 0.0}, radius, 0, {0.5 * relative_speed, 0.0, 0.0});
  scene.particles.add({radius, 0.0, 0.0}, radius, 0, {-0.5 * relative_speed, 0.0, 0.0});
  scene.time.step = time_step;
  return scene;
}

Scene plane_impact_scene(const Material& sphere_material, const Material& plane_material,
                         double radius, double speed, double time_step, double gap) {
  Scene scene;
  scene.materials.push_back(sphere_material);
  scene.materials.push_back(plane_material);
  scene.particles.add({0.0, 0.0, radius + gap}, radius, 0, {0.0, 0.0, -speed});
  Plane floor;
  floor.name = "floor";
  floor.point = {0.0, 0.0, 0.0};
  floor.normal = {0.0, 0.0, 1.0};
  floor.material = 1;
  scene.planes.push_back(floor);
  scene.time.step = time_step;
  return scene;
}

namespace {

struct Sample {
  double overlap;
  double force;
};

/// Peak of the parabola through (k-1, k, k+1).
double refined_peak(double before, double at, double after) {
  const double curvature = before - 2.0 * at + after;
  if (curvature >= 0.0) return at;
  return at - (after - before) * (after - before) / (8.0 * curvature);
}

template <class SampleFunction, class SpeedFunction>
ImpactMeasurement run_impact(const Scene& scene, const BackendOptions& options,
                             SampleFunction sample, SpeedFunction rebound_speed) {
  auto backend = make_cpu_dem_backend(scene, options);
  const double dt = scene.time.step;
  // The spheres may start apart: the contact begins at the interpolated zero crossing of the
  // overlap (exact in free flight, where the motion is linear).
  Sample previous = sample(backend->read_particles());
  std::vector<Sample> samples;
  double contact_start = previous.overlap >= 0.0 ? 0.0 : -1.0;
  if (contact_start == 0.0) samples.push_back({0.0, 0.0});
  ImpactMeasurement m;
  // Far more steps than any contact here needs; the loop ends at separation.
  for (std::int64_t step = 1; step < 10'000'000; ++step) {
    backend->advance(1);
    const ParticleSnapshot s = backend->read_particles();
    const Sample now = sample(s);
    if (contact_start < 0.0) {
      if (now.overlap > 0.0) {
        contact_start =
            dt * (static_cast<double>(step - 1) + previous.overlap / (previous.overlap - now.overlap));
        samples.push_back(previous);
        samples.push_back(now);
      }
      previous = now;
      continue;
    }
    if (now.overlap <= 0.0) {
      const double before = samples.back().overlap;
      m.contact_time =
          dt * (static_cast<double>(step - 1) + before / (before - now.overlap)) - contact_start;
      m.contact_steps = static_cast<std::int64_t>(samples.size());
      m.rebound_speed = rebound_speed(s);
      m.final_state = s;
      break;
    }
    samples.push_back(now);
  }
  if (m.contact_steps == 0) throw std::runtime_error("impact did not end");
  std::size_t k_overlap = 0;
  std::size_t k_force = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (samples[k].overlap > samples[k_overlap].overlap) k_overlap = k;
    if (samples[k].force > samples[k_force].force) k_force = k;
  }
  const auto at = [&](std::size_t k, bool overlap) {
    if (k >= samples.size()) return 0.0;  // the first sample after separation
    return overlap ? samples[k].overlap : samples[k].force;
  };
  m.max_overlap_sampled = samples[k_overlap].overlap;
  m.max_force_sampled = samples[k_force].force;
  m.max_overlap = k_overlap == 0 ? m.max_overlap_sampled
                                 : refined_peak(at(k_overlap - 1, true), at(k_overlap, true),
                                                at(k_overlap + 1, true));
  m.max_force = k_force == 0 ? m.max_force_sampled
                             : refined_peak(at(k_force - 1, false), at(k_force, false),
                                            at(k_force + 1, false));
  return m;
}

}  // namespace

ImpactMeasurement run_head_on_impact(const Scene& scene, const BackendOptions& options) {
  const double radius = scene.particles.radius[0];
  return run_impact(
      scene, options,
      [radius](const ParticleSnapshot& s) {
        return Sample{2.0 * radius - (s.particles.position[1].x - s.particles.position[0].x),
                      std::fabs(s.force[1].x)};
      },
      [](const ParticleSnapshot& s) {
        return s.particles.velocity[1].x - s.particles.velocity[0].x;
      });
}

ImpactMeasurement run_plane_impact(const Scene& scene, const BackendOptions& options) {
  const double radius = scene.particles.radius[0];
  return run_impact(
      scene, options,
      [radius](const ParticleSnapshot& s) {
        return Sample{radius - s.particles.position[0].z, s.force[0].z};
      },
      [](const ParticleSnapshot& s) { return s.particles.velocity[0].z; });
}

double damped_hertz_restitution_reference(double input_restitution, bool clipped,
                                          double step) {
  const double log_e = std::log(input_restitution);
  const double beta = input_restitution >= 1.0 ? 0.0 : log_e / std::sqrt(log_e * log_e + M_PI * M_PI);
  // gamma_n / m* = 2 sqrt(5/6) |beta| sqrt(S_n / m*), S_n = (3/2) y^(1/2) in these units.
  const double c = 2.0 * std::sqrt(5.0 / 6.0) * std::fabs(beta) * std::sqrt(1.5);
  const auto acceleration = [&](double y, double v) {
    if (y <= 0.0) return 0.0;
    double f = std::pow(y, 1.5) + c * std::pow(y, 0.25) * v;
    if (clipped && f < 0.0) f = 0.0;
    return -f;
  };
  double y = 0.0;
  double v = 1.0;
  const double h = step;
  for (int k = 0; k < 100'000'000; ++k) {
    const double a1 = acceleration(y, v);
    const double y2 = y + 0.5 * h * v, v2 = v + 0.5 * h * a1;
    const double a2 = acceleration(y2, v2);
    const double y3 = y + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
    const double a3 = acceleration(y3, v3);
    const double y4 = y + h * v3, v4 = v + h * a3;
    const double a4 = acceleration(y4, v4);
    const double y_next = y + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
    const double v_next = v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    // The force vanishes at y = 0 in both variants, so the speed at the first step past the
    // crossing is the rebound speed (error O(h) times the vanishing force, measured < 1e-7).
    if (k > 0 && y_next <= 0.0) return -v_next;
    y = y_next;
    v = v_next;
  }
  throw std::runtime_error("damped Hertz reference: no separation");
}

double convergence_order(const std::vector<double>& steps_per_contact,
                         const std::vector<double>& errors) {
  const std::size_t n = errors.size();
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = std::log(steps_per_contact[k]);
    const double y = std::log(std::fabs(errors[k]));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double nn = static_cast<double>(n);
  return -(nn * sxy - sx * sy) / (nn * sxx - sx * sx);
}

Scene walled_settling_bed(const Material& material, double time_step) {
  Scene scene;
  scene.materials.push_back(material);
  SplitMix random(12345);
  const double spacing = 0.0135;
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) {
        const double radius = 0.004 + 0.002 * random.uniform();
        const Vec3 position{0.0165 + spacing * i + 0.001 * (random.uniform() - 0.5),
                            0.0165 + spacing * j + 0.001 * (random.uniform() - 0.5),
                            0.008 + spacing * k};
        const Vec3 velocity{0.1 * (random.uniform() - 0.5), 0.1 * (random.uniform() - 0.5), 0.0};
        scene.particles.add(position, radius, 0, velocity);
      }
    }
  }
  const double side = 0.06;
  const auto add_plane = [&](const char* name, Vec3 point, Vec3 normal) {
    Plane p;
    p.name = name;
    p.point = point;
    p.normal = normal;
    scene.planes.push_back(p);
  };
  add_plane("floor", {0, 0, 0}, {0, 0, 1});
  add_plane("x-", {0, 0, 0}, {1, 0, 0});
  add_plane("x+", {side, 0, 0}, {-1, 0, 0});
  add_plane("y-", {0, 0, 0}, {0, 1, 0});
  add_plane("y+", {0, side, 0}, {0, -1, 0});
  scene.gravity = {0.0, 0.0, -9.81};
  scene.time.step = time_step;
  return scene;
}

}  // namespace touchdown::verification
