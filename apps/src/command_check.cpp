// touchdown check: validate a scene and print what it resolves to.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "command_structure.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "touchdown/backend.hpp"
#include "touchdown/contact/parallel_bond.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/run_driver.hpp"
#include "touchdown/io/scene_file.hpp"
#include "touchdown/reference_cpu/cpu_dem_memory.hpp"

namespace touchdown::cli {

namespace {

std::string describe_probe(const io::SceneFile& f, const io::Probe& p) {
  if (p.kind == io::Probe::Kind::wall_force) {
    return fmt::format("{} (force on {})", p.name, f.scene.planes[p.plane].name);
  }
  const char* what[] = {"position", "velocity", "angular velocity", "force"};
  return fmt::format("{} ({} of particle {})", p.name, what[static_cast<int>(p.quantity)],
                     p.particle);
}

/// The stable step of the bonded network, from its highest frequency: velocity Verlet is stable
/// for omega dt < 2 (stable_time_step.hpp). One bond between spheres i, j has
/// omega^2 = K / m*, K = max(k_n A, 2.5 k_s A) (the axial spring, or the shear spring with the
/// spheres' rotation; docs/theory/bonds.md, "Time step", the estimate the blow-up diagnosis
/// uses); for the network, Gershgorin's theorem on M^-1/2 K M^-1/2 bounds the highest
/// frequency by omega^2 <= max_i sum_{bonds of i} K (1/m_i + 1/sqrt(m_i m_j)). For one bond of
/// two equal spheres this is the pair's 2 sqrt(m*/K); a sphere with Z such bonds gets at most
/// sqrt(Z) times the pair's frequency, so the bound is conservative (docs/theory/bonds.md's
/// sqrt(Z/2) is an estimate of the typical mode).
struct BondStableStep {
  double step = std::numeric_limits<double>::infinity();  ///< s
  std::size_t bonds = 0;                                   ///< intact bonds at the start
  int most_bonds_per_sphere = 0;
};

BondStableStep bond_stable_step(const Scene& s, const std::vector<BondSnapshot>& bonds) {
  BondStableStep out;
  const std::size_t n = s.particles.size();
  std::vector<double> frequency_bound(n, 0.0);  // sum_b K (1/m_i + 1/sqrt(m_i m_j)), 1/s^2
  std::vector<int> count(n, 0);
  auto mass_of = [&](std::size_t i) {
    const double r = s.particles.radius[i];
    return s.materials[s.particles.material[i]].density * 4.0 / 3.0 * M_PI * r * r * r;
  };
  for (const BondSnapshot& b : bonds) {
    if (!b.intact) continue;
    const auto i = static_cast<std::size_t>(b.particle_i);
    const auto j = static_cast<std::size_t>(b.particle_j);
    if (i >= n || j >= n) continue;
    const ParallelBondProperties p = make_parallel_bond_properties(
        s.bonds.settings, s.particles.radius[i], s.particles.radius[j],
        s.materials[s.particles.material[i]], s.materials[s.particles.material[j]]);
    const double stiffness = std::max(p.normal_stiffness_per_area * p.area,
                                      2.5 * p.shear_stiffness_per_area * p.area);
    const double mi = mass_of(i);
    const double mj = mass_of(j);
    const double cross_term = 1.0 / std::sqrt(mi * mj);
    frequency_bound[i] += stiffness * (1.0 / mi + cross_term);
    frequency_bound[j] += stiffness * (1.0 / mj + cross_term);
    ++count[i];
    ++count[j];
    ++out.bonds;
  }
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    largest = std::max(largest, frequency_bound[i]);
    out.most_bonds_per_sphere = std::max(out.most_bonds_per_sphere, count[i]);
  }
  if (largest > 0.0) out.step = 2.0 / std::sqrt(largest);
  return out;
}

void print_scene(const io::SceneFile& f, const std::string& backend_memory,
                 const BondStableStep& bond_step) {
  const Scene& s = f.scene;
  std::string materials;
  for (const Material& m : s.materials) materials += (materials.empty() ? "" : ", ") + m.name;
  fmt::print("  materials        {}: {}\n", s.materials.size(), materials);
  if (s.particles.size() > 0) {
    const auto [rmin, rmax] =
        std::minmax_element(s.particles.radius.begin(), s.particles.radius.end());
    double mass = 0.0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const double r = s.particles.radius[i];
      mass += s.materials[s.particles.material[i]].density * 4.0 / 3.0 * M_PI * r * r * r;
    }
    fmt::print("  particles        {} (radius {:g} to {:g} m, total mass {:.4g} kg)\n",
               s.particles.size(), *rmin, *rmax, mass);
  } else {
    fmt::print("  particles        none\n");
  }
  std::string planes;
  for (const Plane& p : s.planes) planes += (planes.empty() ? "" : ", ") + p.name;
  fmt::print("  planes           {}{}{}\n", s.planes.size(), planes.empty() ? "" : ": ", planes);
  if (s.periodic_box.any()) {
    std::string axes;
    for (int a = 0; a < 3; ++a) {
      if (s.periodic_box.periodic[a]) axes += "xyz"[a];
    }
    fmt::print("  periodic         along {} in [{:g}, {:g}] x [{:g}, {:g}] x [{:g}, {:g}] m\n",
               axes, s.periodic_box.lower.x, s.periodic_box.upper.x, s.periodic_box.lower.y,
               s.periodic_box.upper.y, s.periodic_box.lower.z, s.periodic_box.upper.z);
  }
  fmt::print("  gravity          ({:g}, {:g}, {:g}) m/s^2\n", s.gravity.x, s.gravity.y,
             s.gravity.z);
  const double rayleigh = f.time_step.rayleigh_time_step;
  if (std::isfinite(rayleigh)) {
    fmt::print("  stable step      {:.4g} s (Rayleigh step of the smallest particle)\n", rayleigh);
  }
  if (bond_step.bonds > 0) {
    fmt::print("  bond step        {:.4g} s{} (bonded network: 2 / sqrt(max_i sum_b K (1/m_i + "
               "1/sqrt(m_i m_j))), K = max(k_n A, 2.5 k_s A); {} bonds, up to {} per sphere)\n",
               bond_step.step,
               std::isfinite(rayleigh)
                   ? fmt::format(" = {:.3g} of the Rayleigh step", bond_step.step / rayleigh)
                   : std::string(),
               bond_step.bonds, bond_step.most_bonds_per_sphere);
  }
  std::string ratios;
  if (std::isfinite(rayleigh)) {
    ratios = fmt::format("{:.3g} of the Rayleigh step", s.time.step / rayleigh);
  }
  if (bond_step.bonds > 0) {
    ratios += fmt::format("{}{:.3g} of the bond step", ratios.empty() ? "" : ", ",
                          s.time.step / bond_step.step);
  }
  fmt::print("  chosen step      {:.4g} s{}\n", s.time.step,
             ratios.empty() ? std::string() : " (" + ratios + ")");
  if (bond_step.bonds > 0 && s.time.step > bond_step.step) {
    fmt::print("  warning          the chosen step is above the bond step, a conservative bound: "
               "stability is not guaranteed (step_fraction_of_rayleigh 0.1 is safe for beds)\n");
  }
  fmt::print("  end time         {:g} s = {} steps\n", s.time.end_time, io::total_steps(s));
  const io::MemoryEstimate m = io::estimate_memory(f, bond_step.bonds);
  fmt::print(
      "  output           a frame every {:g} s ({} frames), a history row every {:g} s "
      "({} rows)\n",
      f.output.frame_interval, m.frames, f.output.history_interval, m.history_rows);
  for (const io::Probe& p : f.output.probes) {
    fmt::print("  probe            {}\n", describe_probe(f, p));
  }
  fmt::print("  memory estimate  CPU backend {}; run file about {} ({} per frame)\n",
             backend_memory, format_bytes(m.output_bytes), format_bytes(m.frame_bytes));
  for (const std::string& note : f.notes) fmt::print("  note             {}\n", note);
}

/// The CPU reference's own account of its arrays once created for the scene (the neighbour
/// list included); it also runs the backend's own checks of the scene, and gives the bond step.
std::string measure_backend_memory(const io::SceneFile& f, BondStableStep& bond_step) {
  const std::unique_ptr<Backend> backend = make_backend(BackendKind::cpu, f.scene, {});
  // The backend's bonds include those made by create_at_start.
  if (f.scene.bonds.any()) bond_step = bond_stable_step(f.scene, backend->read_bonds());
  const auto bytes = static_cast<double>(cpu_dem_memory_usage(*backend).total_bytes());
  const std::size_t n = f.scene.particles.size();
  return fmt::format("{} measured{}", format_bytes(bytes),
                     n > 0 ? fmt::format(" ({:.0f} B per particle)", bytes / static_cast<double>(n))
                           : std::string());
}

}  // namespace

int command_check(const std::string& scene) {
  io::SceneFile f;
  try {
    f = io::load_scene_file(scene);
  } catch (const InvalidSceneError& e) {
    fmt::print(stderr, "touchdown: invalid scene: {}\n", e.what());
    return exit_invalid_scene;
  }
  if (f.structure && f.scene.particles.size() == 0) return command_check_structure(scene, f);
  std::string backend_memory;
  BondStableStep bond_step;
  try {
    backend_memory = measure_backend_memory(f, bond_step);
  } catch (const InvalidSceneError& e) {
    fmt::print(stderr, "touchdown: invalid scene: {}: {}\n", scene, e.what());
    return exit_invalid_scene;
  }
  fmt::print("{}: valid (schema_version {})\n", scene, io::scene_schema_version);
  print_scene(f, backend_memory, bond_step);
  if (f.structure) print_structure(f);
  return exit_success;
}

}  // namespace touchdown::cli
