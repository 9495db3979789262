// touchdown_earth_drop: the paper's Table 2 Earth drop (Ji & Liang 2021, Sec. 3) on a bonded
// regolith bed, through the CPU reference; docs/validation.md is the report.
//
// Chain: one bed under the whole lander (regolith::generate_bed, gravity deposition in a box),
// every touching or nearly touching pair made a parallel bond with the paper's Table 1 strengths,
// the box's floor and four sides made Lysmer absorbing planes, then the lander
// (rigid_with_buffers: the paper's Fig. 4 multibody system with the two-stage honeycomb; or
// --fidelity flexible: the same bodies with the FEM dishes, cabin skin and strut beams riding on
// them, the dishes' contact meshes following their shells, as the paper's own simulation; or
// rigid) dropped on it through coupling::LanderLanding. Prints and writes: per-leg soil force, footpad
// penetration (the lowest point of each dish below where it first touched the soil), centre-of-mass
// descent, buffer strokes and forces, the energy ledger and its closure. The three readings of
// "the load on one leg" (docs/validation.md, "What is measured"): the soil's force on the footpad
// (leg{k}_fz), the primary strut's axial force (buffer_force{k}, the honeycomb's) and the force the
// leg puts on the cabin at its hinge and secondary-strut corners (cabin_fz{k} vertical, cabin_f{k}
// magnitude; lander::leg_force_on_cabin), the last two only where the lander has legs (not
// --fidelity rigid: those columns are not written).
//
// The same driver runs the lunar 4-0 landing with --mass 1000 --speed 4 --gravity 1.63.
//
// --backend cuda runs the soil (deposition and landing) on the CUDA backend, the lander on the
// host, as `touchdown run --backend cuda` does; the default is the CPU reference. The bond-law
// options (--bond-modulus, --bond-poisson-ratio, --bond-radius-multiplier) give the candidate
// readings of the paper's garbled Eq. 2 (docs/validation.md, "Readings of the bond law") through
// the existing ParallelBondSettings; unset, the bonds take the soil's E and nu (the default).
//
// The soil calibrated against TJ-1 (docs/validation.md, "Session 5"): --no-bonds [--rigid-walls]
// --rolling-friction MU_R gives the spheres rolling resistance (constant directional torque,
// Material::rolling_friction) sphere-sphere and sphere-wall (the box is of the soil's own
// material); the lander-soil pair keeps the paper's Table 3 values (mu_s = 0.3, e_s = 0.1) with
// no rolling resistance unless --pad-rolling-friction says otherwise. The bed is deposited without
// rolling resistance (a constant-torque model has no static rest state) and it is switched on for
// the landing; the bed cache is therefore shared with the bonded runs. A pad that reaches the
// floor stops the run with a diagnosis (exit code 4, summary written up to then).
//
// --grain dimer|tetra [--member-spacing S] makes the soil of rigid multi-sphere clumps (the
// options and meaning of touchdown_triaxial: member spheres of the drawn radius, centres S radii
// apart; dimer aspect (S + 2) / 2, tetra a regular tetrahedron of edge S), deposited by the bed
// generator (BedSpec::clump_shape). Clumps run without bonds (--no-bonds). --level removes whole clumps; the bed cache of a clump bed
// holds the clumps' poses under its own file tag and key (grain and spacing), so it is never read
// as a sphere bed or as another grain's.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "touchdown/backend.hpp"
#include "touchdown/clump_pose.hpp"
#include "touchdown/contact/pair_properties.hpp"
#include "touchdown/coupling/lander_landing.hpp"
#include "touchdown/dem_setup/absorbing_setup.hpp"
#include "touchdown/dem_setup/clump_mass_shares.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/lander/lander_model.hpp"
#include "touchdown/lander/leg_loads.hpp"
#include "touchdown/regolith/bed_generator.hpp"
#include "touchdown/regolith/bed_statistics.hpp"
#include "touchdown/regolith/bond_creation.hpp"
#include "touchdown/reference_cpu/clump_mass_properties.hpp"
#include "touchdown/stable_time_step.hpp"

namespace {

using namespace touchdown;

struct Options {
  // The drop (paper Table 2).
  double mass = 3000.0;
  double speed = 6.2;
  double gravity = 9.81;
  std::string fidelity = "rigid_with_buffers";
  /// Flexible level only (lander::LanderDescription): Rayleigh damping of the FEM structures,
  /// C = mass_damping M + stiffness_damping K (the paper's Eq. 7 has a C but gives no values:
  /// default none), and the soil-shell exchange (implicit by default, as LanderLanding's).
  double structure_mass_damping = 0.0;       ///< 1/s
  double structure_stiffness_damping = 0.0;  ///< s
  bool structure_explicit_exchange = false;
  /// The struts (upper and lower cylinders, secondary struts) touch the soil as capsule chains
  /// (lander.strut_contacts, default on); off: only the footpads do, the model of the session-3 runs.
  bool strut_contacts = true;
  // The soil (paper Table 1; nu is our choice, the paper gives none).
  double radius = 0.045;
  double radius_spread = 0.1;  ///< radii uniform in [(1 - s) R, (1 + s) R]
  double sphere_density = 1370.0;
  double youngs_modulus = 48.8e6;
  double poisson_ratio = 0.3;
  double friction = 0.44;
  double restitution = 0.35;
  double tensile_strength = 1.2e6;
  double shear_strength = 0.3e6;
  double gap_tolerance = 0.02;  ///< bond creation: gap <= this x mean radius
  /// Rolling resistance of the soil (constant directional torque; Material::rolling_friction),
  /// on the soil material and so on the sphere-sphere and sphere-wall pairs; 0 (default) is off,
  /// the runs before session 5 bitwise. Switched on after the deposition (see make_bed).
  double rolling_friction = 0.0;
  /// Rolling resistance of the lander-soil pair (pads, struts): 0 by default, the paper's
  /// Table 3 pair has none (without this override the pair would take the mean, mu_r / 2).
  double pad_rolling_friction = 0.0;
  /// The soil's rolling law: constant_torque (the default; both backends) or elastic_plastic
  /// (Material::rolling_model; both backends).
  std::string rolling_model = "constant_torque";
  bool bonds = true;
  bool absorbing = true;
  /// Which box planes absorb (with `absorbing`): all (floor and four sides), floor, or sides.
  std::string absorbing_planes = "all";
  /// The absorbing faces' law (docs/theory/boundaries.md): dashpot (default, the runs before
  /// session 9 bitwise) or spring_dashpot (R_b per face: the distance from the bed's top centre).
  std::string absorbing_model = "dashpot";
  /// Grain shape (as touchdown_triaxial): sphere (default), dimer or tetra clumps of the drawn
  /// radius, member centres member_spacing radii apart.
  std::string grain = "sphere";
  double member_spacing = 1.0;
  /// The deposition's placement (regolith::BedPlacement): lattice (default; its beds settle into
  /// vertical columns) or random (soil_calibration.md section 12).
  std::string placement = "lattice";
  // The domain: one bed under the whole lander.
  double margin = 0.5;  ///< m of bed beyond the footpad rims on every side
  double depth = 0.8;   ///< m
  std::uint64_t seed = 1;
  double settle_fraction = 0.2;  ///< deposition step / Rayleigh step (unbonded)
  double settle_tolerance = 1e-6;
  std::string bed_cache;
  // The landing.
  double step_fraction = 0.05;  ///< landing step / Rayleigh step
  double duration = 0.25;       ///< s after the release
  double max_overlap = 0.25;
  /// Stroke of the first (50 kN) honeycomb stage, m; the second (90 kN) takes the rest of the
  /// 200 mm. The paper gives only the total; physics.md's 100 + 100 mm is an estimate.
  double stage1_stroke = 0.100;
  /// Strike the bed off level before bonding: remove every sphere whose top is above the lowest
  /// of the four pads' highest local sphere tops (a prepared test bed is screeded flat; the
  /// deposited surface varies by tens of mm across the bed, so the pads would touch at different
  /// times).
  bool level = false;
  /// Bond law (docs/theory/bonds.md): unset, each bond takes the soil's E and nu, k_n = E / (r_i +
  /// r_j), k_s = k_n / (2 (1 + nu)). A bond modulus E_b gives k_n = E_b / (r_i + r_j); a bond
  /// Poisson ratio nu_b gives k_s / k_n = 1 / (2 (1 + nu_b)), i.e. k_n / k_s = xi = 2 (1 + nu_b).
  double bond_modulus = 0.0;        ///< Pa; 0: the soil's E
  double bond_poisson_ratio = -2.0;  ///< < -1: the soil's nu
  double bond_radius_multiplier = 1.0;  ///< paper: the mean of the two radii
  /// Keep the damped Hertz-Mindlin contact of overlapping bonded pairs beside the bond (PFC's
  /// parallel bond with its linear contact; bonds.contact_in_parallel). Off: the bond replaces it.
  bool bond_contact_in_parallel = false;
  std::string backend = "cpu";
  std::string precision = "double";
  int threads = 1;
  std::string csv;
  std::string summary;
};

Material soil_material(const Options& o, const char* name) {
  Material m;
  m.name = name;
  m.youngs_modulus = o.youngs_modulus;
  m.poisson_ratio = o.poisson_ratio;
  m.density = o.sphere_density;
  m.restitution = o.restitution;
  m.friction = o.friction;
  return m;
}

Material steel_material() {
  Material m;
  m.name = "lander steel (Table 3)";
  m.youngs_modulus = 207.0e9;
  m.poisson_ratio = 0.3;
  m.density = 7860.0;
  m.restitution = 0.1;
  m.friction = 0.3;
  return m;
}

/// Sets the soil material's rolling law (Material::rolling_model).
void set_rolling_model(Material& material, const std::string& name) {
  if (name == "elastic_plastic") {
    material.rolling_model = RollingModel::elastic_plastic;
  } else if (name == "constant_torque") {
    material.rolling_model = RollingModel::constant_torque;
  } else {
    throw InvalidSceneError("--rolling-model " + name + ": constant_torque or elastic_plastic");
  }
}

lander::LanderFidelity parse_fidelity(const std::string& name) {
  if (name == "rigid") return lander::LanderFidelity::rigid;
  if (name == "rigid_with_buffers") return lander::LanderFidelity::rigid_with_buffers;
  if (name == "flexible") return lander::LanderFidelity::flexible;
  throw InvalidSceneError("--fidelity " + name + ": rigid, rigid_with_buffers or flexible");
}

/// The clump template of --grain (regolith::grain_template, the triaxial and oedometer tools'
/// shapes); none for spheres.
std::optional<ClumpTemplate> grain_shape(const Options& o) {
  return regolith::grain_template(o.grain, o.member_spacing);
}

/// The scene's particles rebuilt from its clumps' poses (append_clump), at rest: the landing
/// starts from the same members whether the bed came from the deposition or the cache.
void rebuild_members(Scene& scene, const std::vector<Clump>& bodies) {
  scene.particles = ParticleArrays{};
  scene.clumps.bodies.clear();
  for (const Clump& in : bodies) {
    Clump c;
    c.template_index = in.template_index;
    c.scale = in.scale;
    c.position = in.position;
    c.orientation = normalised(in.orientation);
    append_clump(scene, c, 0);
  }
}

/// The settled bed (particles, box planes, materials soil and wall) and where it came from.
struct Bed {
  Scene scene;
  regolith::BedStatistics statistics;
  double side = 0.0;
  double wall_seconds = 0.0;
  double settling_time = 0.0;
  bool from_cache = false;
};

// A bed cache is a small binary file: the spec it was made with (checked on reading) and the
// settled positions and radii. It lets the time-step and model variants reuse one deposition.
constexpr std::uint64_t cache_magic = 0x314445424e574454ULL;  // "TDWNBED1"
// A clump bed's cache: its own tag, so that neither is read as the other; the key adds the grain
// and the member spacing, and each record is one clump's pose (position, orientation w x y z,
// scale), the members rebuilt from it (rebuild_members).
constexpr std::uint64_t clump_cache_magic = 0x314c43424e574454ULL;  // "TDWNBCL1"

std::array<double, 9> cache_key(const Options& o, double side) {
  // Slot 6: the seed, or -(seed + 1) for a random placement, so that lattice caches keep their
  // key and neither placement's bed is read as the other's.
  const double seed = static_cast<double>(o.seed);
  return {o.radius, o.radius_spread, side, o.depth, o.sphere_density, o.gravity,
          o.placement == "random" ? -(seed + 1.0) : seed, o.youngs_modulus, o.settle_fraction};
}

std::array<double, 11> clump_cache_key(const Options& o, double side) {
  const std::array<double, 9> base = cache_key(o, side);
  std::array<double, 11> key{};
  std::copy(base.begin(), base.end(), key.begin());
  key[9] = o.grain == "dimer" ? 2.0 : 4.0;  // members per clump
  key[10] = o.member_spacing;
  return key;
}

/// Reads a clump bed's cache after its tag; a key of another bed is an error naming it.
void read_clump_cache(std::ifstream& in, const Options& o, double side, std::vector<Clump>& bodies) {
  std::array<double, 11> key{};
  std::uint64_t count = 0;
  in.read(reinterpret_cast<char*>(key.data()), sizeof key);
  in.read(reinterpret_cast<char*>(&count), sizeof count);
  if (!in) throw InvalidSceneError("--bed-cache " + o.bed_cache + ": truncated");
  if (key != clump_cache_key(o, side)) {
    throw InvalidSceneError(fmt::format(
        "--bed-cache {}: a clump bed of {} members per clump at member spacing {} or made with "
        "another radius, spread, size, density, gravity, seed, placement, E or settling step; this run asks "
        "for --grain {} --member-spacing {}",
        o.bed_cache, key[9], key[10], o.grain, o.member_spacing));
  }
  std::vector<double> data(8 * count);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size() * sizeof(double)));
  if (!in) throw InvalidSceneError("--bed-cache " + o.bed_cache + ": truncated");
  for (std::uint64_t i = 0; i < count; ++i) {
    const double* d = &data[8 * i];
    Clump c;
    c.position = {d[0], d[1], d[2]};
    c.orientation = {d[3], d[4], d[5], d[6]};
    c.scale = d[7];
    bodies.push_back(c);
  }
}

void write_clump_cache(const Options& o, double side, const std::vector<Clump>& bodies) {
  std::ofstream out(o.bed_cache, std::ios::binary);
  const std::uint64_t count = bodies.size();
  const std::array<double, 11> key = clump_cache_key(o, side);
  out.write(reinterpret_cast<const char*>(&clump_cache_magic), sizeof clump_cache_magic);
  out.write(reinterpret_cast<const char*>(key.data()), sizeof key);
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (const Clump& c : bodies) {
    const std::array<double, 8> row{c.position.x,    c.position.y,    c.position.z,
                                    c.orientation.w, c.orientation.x, c.orientation.y,
                                    c.orientation.z, c.scale};
    out.write(reinterpret_cast<const char*>(row.data()), sizeof row);
  }
}

/// Reads the cache (false: no file). A sphere run reads only a sphere bed's cache, a clump run
/// only a clump bed's of its grain and spacing; anything else is an error naming the difference.
bool read_cache(const Options& o, double side, ParticleArrays& particles, std::vector<Clump>& bodies) {
  std::ifstream in(o.bed_cache, std::ios::binary);
  if (!in) return false;
  std::uint64_t magic = 0, count = 0;
  in.read(reinterpret_cast<char*>(&magic), sizeof magic);
  const bool clumps = o.grain != "sphere";
  if (in && magic == clump_cache_magic && !clumps) {
    throw InvalidSceneError("--bed-cache " + o.bed_cache + ": a clump bed's cache; this run asks for "
                            "--grain sphere (give another --bed-cache)");
  }
  if (in && magic == cache_magic && clumps) {
    throw InvalidSceneError("--bed-cache " + o.bed_cache + ": a sphere bed's cache; this run asks for "
                            "--grain " + o.grain + " (give another --bed-cache)");
  }
  if (in && magic == clump_cache_magic) {
    read_clump_cache(in, o, side, bodies);
    return true;
  }
  std::array<double, 9> key{};
  in.read(reinterpret_cast<char*>(key.data()), sizeof key);
  in.read(reinterpret_cast<char*>(&count), sizeof count);
  if (!in || magic != cache_magic) throw InvalidSceneError("--bed-cache " + o.bed_cache + ": not a bed cache");
  if (key != cache_key(o, side)) {
    throw InvalidSceneError("--bed-cache " + o.bed_cache +
                            ": made with another radius, spread, size, density, gravity, seed, "
                            "placement, E or settling step");
  }
  std::vector<double> data(4 * count);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size() * sizeof(double)));
  if (!in) throw InvalidSceneError("--bed-cache " + o.bed_cache + ": truncated");
  for (std::uint64_t i = 0; i < count; ++i) {
    particles.add({data[4 * i], data[4 * i + 1], data[4 * i + 2]}, data[4 * i + 3], 0);
  }
  return true;
}

void write_cache(const Options& o, double side, const ParticleArrays& particles) {
  std::ofstream out(o.bed_cache, std::ios::binary);
  const std::uint64_t count = particles.size();
  const std::array<double, 9> key = cache_key(o, side);
  out.write(reinterpret_cast<const char*>(&cache_magic), sizeof cache_magic);
  out.write(reinterpret_cast<const char*>(key.data()), sizeof key);
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const std::array<double, 4> row{particles.position[i].x, particles.position[i].y,
                                    particles.position[i].z, particles.radius[i]};
    out.write(reinterpret_cast<const char*>(row.data()), sizeof row);
  }
}

Bed make_bed(const Options& o, double side) {
  regolith::BedSpec spec;
  spec.particle_material = soil_material(o, "regolith (Table 1)");
  spec.wall_material = soil_material(o, "bed walls (regolith)");
  spec.sizes = {(1.0 - o.radius_spread) * o.radius, (1.0 + o.radius_spread) * o.radius};
  spec.region = regolith::BedRegion{{-0.5 * side, -0.5 * side, -o.depth}, {0.5 * side, 0.5 * side, 0.0}};
  spec.gravity = {0.0, 0.0, -o.gravity};
  spec.seed = o.seed;
  spec.time_step_fraction = o.settle_fraction;
  spec.kinetic_energy_tolerance = o.settle_tolerance;
  spec.max_settling_time = 10.0;
  spec.options.threads = o.threads;
  spec.backend = o.backend == "cuda" ? BackendKind::cuda : BackendKind::cpu;
  spec.options.precision = o.precision == "mixed" ? Precision::mixed : Precision::double_precision;
  spec.clump_shape = grain_shape(o);
  spec.placement = regolith::parse_bed_placement(o.placement, "--placement");
  Bed bed;
  bed.side = side;
  if (!o.bed_cache.empty()) {
    Scene scene = regolith::deposition_scene(spec);  // materials, planes (and the clump template)
    ParticleArrays cached;
    std::vector<Clump> cached_clumps;
    if (read_cache(o, side, cached, cached_clumps)) {
      if (spec.clump_shape) {
        rebuild_members(scene, cached_clumps);
      } else {
        scene.particles = cached;
      }
      bed.scene = scene;
      bed.statistics = regolith::measure_bed(scene.particles, scene.materials,
                                             regolith::BedFrame{-o.depth, side * side});
      bed.from_cache = true;
      return bed;
    }
  }
  const regolith::GeneratedBed generated = regolith::generate_bed(spec);
  bed.scene = generated.scene;
  bed.statistics = generated.statistics;
  bed.wall_seconds = generated.wall_seconds;
  bed.settling_time = generated.settling_time;
  if (spec.clump_shape) {
    const std::vector<Clump> settled = bed.scene.clumps.bodies;
    rebuild_members(bed.scene, settled);
    bed.statistics = regolith::measure_bed(bed.scene.particles, bed.scene.materials,
                                           regolith::BedFrame{-o.depth, side * side});
    if (!o.bed_cache.empty()) write_clump_cache(o, side, settled);
    return bed;
  }
  if (!o.bed_cache.empty()) write_cache(o, side, bed.scene.particles);
  return bed;
}

/// The absorbing planes of an unbonded soil as the backends set them up (the shared host set-up,
/// wave speeds from the contacts at t = 0), for the report; the particles' masses as the
/// backends take them (a clump's union mass shared among its members as r_k^3). Empty for a
/// bonded soil (its estimate needs the backend's bond set-up) or a rigid box.
std::vector<dem_setup::AbsorbingFace> unbonded_absorbing_faces(const Scene& soil, const Options& o) {
  if (!o.absorbing || o.bonds) return {};
  const ParticleArrays& p = soil.particles;
  std::vector<double> masses(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    masses[i] = soil.materials[static_cast<std::size_t>(p.material[i])].density * (4.0 / 3.0) * M_PI *
                p.radius[i] * p.radius[i] * p.radius[i];
  }
  if (!soil.clumps.empty()) {
    const ClumpMassProperties unit =
        clump_mass_properties(soil.clumps.templates[0], soil.clumps.integration_columns);
    struct ClumpSpan {
      std::int32_t first = 0;
      std::int32_t count = 0;
      double mass = 0.0;
    };
    std::vector<ClumpSpan> spans;
    for (const Clump& c : soil.clumps.bodies) {
      const std::size_t members =
          soil.clumps.templates[static_cast<std::size_t>(c.template_index)].member_radii.size();
      const double mass =
          soil.materials[static_cast<std::size_t>(p.material[static_cast<std::size_t>(c.first_particle)])]
              .density *
          unit.volume * c.scale * c.scale * c.scale;
      spans.push_back({static_cast<std::int32_t>(c.first_particle), static_cast<std::int32_t>(members), mass});
    }
    masses = dem_setup::clump_mass_shares(masses, p.radius, spans);  // the backends' own shares
  }
  return dem_setup::make_absorbing_setup(soil, masses, make_pair_property_table(soil),
                                         [] { return std::vector<SpringBranch>{}; })
      .faces;
}

/// How far the particles next to a box plane at t = 0 (gap at most 0.1 of their radius, the
/// absorbing planes' capture rule) moved out of the bed (against the plane's normal) by the end:
/// an absorbing face has no static stiffness beyond its t = 0 reaction, so a sustained load makes
/// it creep (docs/theory/boundaries.md); a rigid face shows only its contacts' extra overlap.
bool is_absorbing(const Scene& soil, int plane) {
  const std::vector<int>& a = soil.absorbing_boundary.planes;
  return std::find(a.begin(), a.end(), plane) != a.end();
}

struct FaceMotion {
  int plane = -1;
  std::int64_t particles = 0;
  double mean_outward = 0.0;  ///< m
  double max_outward = 0.0;   ///< m
};

std::vector<FaceMotion> box_face_motion(const Scene& start, const ParticleArrays& now) {
  std::vector<FaceMotion> out;
  if (now.size() != start.particles.size()) return out;
  for (std::size_t k = 0; k < start.planes.size() && k < 5; ++k) {  // floor and four sides
    const Plane& plane = start.planes[k];
    FaceMotion f;
    f.plane = static_cast<int>(k);
    double sum = 0.0;
    f.max_outward = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < now.size(); ++i) {
      const Vec3 x = start.particles.position[i];
      const double r = start.particles.radius[i];
      if (dot(x - plane.point, plane.normal) - r > 0.1 * r) continue;
      const double outward = -dot(now.position[i] - x, plane.normal);
      sum += outward;
      f.max_outward = std::max(f.max_outward, outward);
      ++f.particles;
    }
    if (f.particles == 0) continue;
    f.mean_outward = sum / static_cast<double>(f.particles);
    out.push_back(f);
  }
  return out;
}

/// Highest sphere top within `radius` (horizontally) of (x, y).
double local_top(const ParticleArrays& p, double x, double y, double radius) {
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.position[i].x - x, dy = p.position[i].y - y;
    if (dx * dx + dy * dy <= radius * radius) top = std::max(top, p.position[i].z + p.radius[i]);
  }
  return top;
}

/// Each particle's clump (-1: a free sphere).
std::vector<std::int64_t> clump_owners(const Scene& scene) {
  std::vector<std::int64_t> owner(scene.particles.size(), -1);
  for (std::size_t c = 0; c < scene.clumps.bodies.size(); ++c) {
    const Clump& body = scene.clumps.bodies[c];
    const std::size_t members =
        scene.clumps.templates[static_cast<std::size_t>(body.template_index)].member_radii.size();
    for (std::size_t k = 0; k < members; ++k) {
      owner[static_cast<std::size_t>(body.first_particle) + k] = static_cast<std::int64_t>(c);
    }
  }
  return owner;
}

/// Largest particle-particle overlap over the smaller radius (touching pairs from the cell grid;
/// the members of one clump, which overlap by design and never touch, left out).
double largest_overlap_ratio(const ParticleArrays& p, const std::vector<std::int64_t>& owner) {
  double worst = 0.0;
  for (const Bond& pair : regolith::find_bondable_pairs(p, 0.0)) {
    const auto i = static_cast<std::size_t>(pair.particle_i), j = static_cast<std::size_t>(pair.particle_j);
    if (owner[i] >= 0 && owner[i] == owner[j]) continue;
    const double overlap = p.radius[i] + p.radius[j] - norm(p.position[j] - p.position[i]);
    worst = std::max(worst, overlap / std::min(p.radius[i], p.radius[j]));
  }
  return worst;
}

/// Lowest point of leg `leg`'s footpad: at the flexible level the deformed dish (structure k is
/// leg k's dish, LanderLanding), else the rigid dish's mesh on its body.
double lowest_pad_point(const coupling::LanderLanding& landing, int leg) {
  double low = std::numeric_limits<double>::infinity();
  if (landing.structure_count() > 0) {
    for (const Vec3& x : landing.structure_node_positions(static_cast<std::size_t>(leg))) low = std::min(low, x.z);
    return low;
  }
  const lander::LanderModel& model = landing.lander();
  const auto& mesh = model.meshes[static_cast<std::size_t>(model.legs[static_cast<std::size_t>(leg)].footpad_mesh)];
  for (const Vec3& v : mesh.body_vertices) {
    low = std::min(low, landing.simulation().bodies().world_point(mesh.body, v).z);
  }
  return low;
}

int run(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  if (o.backend != "cpu" && o.backend != "cuda") throw InvalidSceneError("--backend " + o.backend + ": cpu or cuda");
  if (o.precision != "double" && o.precision != "mixed") {
    throw InvalidSceneError("--precision " + o.precision + ": double or mixed");
  }
  if (o.precision == "mixed" && o.backend != "cuda") {
    throw InvalidSceneError("--precision mixed needs --backend cuda (the CPU reference is double only)");
  }
  if (o.rolling_model != "constant_torque" && o.rolling_model != "elastic_plastic") {
    throw InvalidSceneError("--rolling-model " + o.rolling_model + ": constant_torque or elastic_plastic");
  }
  if (!(o.rolling_friction >= 0.0 && std::isfinite(o.rolling_friction))) {
    throw InvalidSceneError(fmt::format("--rolling-friction {} must be a finite number >= 0 (0: off)", o.rolling_friction));
  }
  if (!(o.pad_rolling_friction >= 0.0 && std::isfinite(o.pad_rolling_friction))) {
    throw InvalidSceneError(
        fmt::format("--pad-rolling-friction {} must be a finite number >= 0 (0: off, the paper's pair)", o.pad_rolling_friction));
  }
  if (!(o.duration > 0.0 && std::isfinite(o.duration))) {
    throw InvalidSceneError(fmt::format("--duration {} must be > 0 s", o.duration));
  }
  if (!(o.step_fraction > 0.0 && o.step_fraction <= 0.5)) {
    throw InvalidSceneError(fmt::format("--step-fraction {} must be in (0, 0.5] of the Rayleigh step", o.step_fraction));
  }
  if (!(o.radius > 0.0 && std::isfinite(o.radius))) {
    throw InvalidSceneError(fmt::format("--radius {} must be > 0 m", o.radius));
  }
  if (!(o.depth > 0.0 && std::isfinite(o.depth)) || !(o.margin >= 0.0 && std::isfinite(o.margin))) {
    throw InvalidSceneError(fmt::format("--depth {} must be > 0 m and --margin {} >= 0 m", o.depth, o.margin));
  }
  if (o.bond_modulus < 0.0 || !std::isfinite(o.bond_modulus)) {
    throw InvalidSceneError(fmt::format("--bond-modulus {} must be > 0 (or 0: the soil's E)", o.bond_modulus));
  }
  if (o.bond_poisson_ratio >= -1.0 && !(o.bond_poisson_ratio > -1.0 && o.bond_poisson_ratio < 0.5)) {
    throw InvalidSceneError(fmt::format("--bond-poisson-ratio {} must be in (-1, 0.5)", o.bond_poisson_ratio));
  }
  (void)grain_shape(o);  // an unknown --grain is refused before the deposition
  if (o.grain != "sphere" && o.bonds) {
    throw InvalidSceneError("--grain " + o.grain + ": clumps run without parallel bonds; add --no-bonds");
  }
  if (o.grain != "sphere" && !(o.member_spacing >= 0.05 && o.member_spacing <= 2.0)) {
    throw InvalidSceneError(fmt::format("--member-spacing {} must be in [0.05, 2] radii (as touchdown_triaxial)",
                                        o.member_spacing));
  }
  lander::LanderDescription d;
  d.total_mass = o.mass;
  d.fidelity = parse_fidelity(o.fidelity);
  const bool flexible = d.fidelity == lander::LanderFidelity::flexible;
  if (!(o.structure_mass_damping >= 0.0 && std::isfinite(o.structure_mass_damping)) ||
      !(o.structure_stiffness_damping >= 0.0 && std::isfinite(o.structure_stiffness_damping))) {
    throw InvalidSceneError(fmt::format("--structure-mass-damping {} / --structure-stiffness-damping {}: must be >= 0",
                                        o.structure_mass_damping, o.structure_stiffness_damping));
  }
  if (!flexible && (o.structure_mass_damping > 0.0 || o.structure_stiffness_damping > 0.0 ||
                    o.structure_explicit_exchange)) {
    throw InvalidSceneError("--structure-mass-damping, --structure-stiffness-damping and --explicit-exchange "
                            "act on the FEM structures: they need --fidelity flexible");
  }
  d.structure_damping.mass_damping = o.structure_mass_damping;
  d.structure_damping.stiffness_damping = o.structure_stiffness_damping;
  d.structure_implicit_exchange = !o.structure_explicit_exchange;
  d.strut_contacts = o.strut_contacts;
  if (!(o.stage1_stroke > 0.0 && o.stage1_stroke <= 0.200)) {
    throw InvalidSceneError(fmt::format("--stage1-stroke {} must be in (0, 0.2] m", o.stage1_stroke));
  }
  d.buffer.stages = {{50.0e3, o.stage1_stroke}};
  if (o.stage1_stroke < 0.200) d.buffer.stages.push_back({90.0e3, 0.200 - o.stage1_stroke});
  const double footprint = 2.0 * (d.footpad_joint_radius + 0.5 * d.footpad_diameter);
  const double side = footprint + 2.0 * o.margin;

  const Bed bed = make_bed(o, side);
  const double bed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const regolith::BedStatistics& st = bed.statistics;
  std::printf("bed: %lld spheres of R = %.1f mm +- %.0f %%, %.3f x %.3f x %.2f m (margin %.2f m beyond "
              "the pad rims), sphere density %.0f kg/m^3; porosity %.3f, bulk density %.0f kg/m^3, "
              "Z %.2f (core %.2f), rattlers %.1f %%; %s (%.1f s wall%s)\n",
              static_cast<long long>(st.particle_count), 1e3 * o.radius, 100.0 * o.radius_spread,
              side, side, o.depth, o.margin, o.sphere_density, st.porosity, st.bulk_density,
              st.coordination_number, st.core_coordination_number, 100.0 * st.rattler_fraction,
              bed.from_cache ? "from the cache" : "deposited", bed_seconds,
              bed.from_cache ? "" : fmt::format(", {:.2f} s simulated", bed.settling_time).c_str());
  if (!bed.scene.clumps.empty()) {
    std::printf("grains: %zu %s clumps of %zu member spheres (member spacing %g radii); the sphere count, "
                "porosity and Z above count members (a clump's own overlaps as solid twice and as contacts)\n",
                bed.scene.clumps.bodies.size(), o.grain.c_str(),
                bed.scene.clumps.templates[0].member_radii.size(), o.member_spacing);
  }

  const auto pad_xy = [&d](int k) {  // pad centres: legs at azimuths k x 90 degrees
    const double angle = 0.5 * M_PI * k;
    return Vec3{d.footpad_joint_radius * std::cos(angle), d.footpad_joint_radius * std::sin(angle), 0.0};
  };
  Scene levelled = bed.scene;
  regolith::BedStatistics levelled_stats = st;
  if (o.level) {
    double cut = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
      cut = std::min(cut, local_top(bed.scene.particles, pad_xy(k).x, pad_xy(k).y, 0.5 * d.footpad_diameter));
    }
    ParticleArrays kept;
    if (!bed.scene.clumps.empty()) {
      // Whole clumps: one with any member's top above the cut goes.
      const std::vector<std::int64_t> owner = clump_owners(bed.scene);
      std::vector<bool> goes(bed.scene.clumps.bodies.size(), false);
      for (std::size_t i = 0; i < bed.scene.particles.size(); ++i) {
        if (bed.scene.particles.position[i].z + bed.scene.particles.radius[i] > cut) {
          goes[static_cast<std::size_t>(owner[i])] = true;
        }
      }
      std::vector<Clump> staying;
      for (std::size_t c = 0; c < goes.size(); ++c) {
        if (!goes[c]) staying.push_back(bed.scene.clumps.bodies[c]);
      }
      rebuild_members(levelled, staying);
      kept = levelled.particles;
      std::printf("levelled: %zu clumps (%zu member spheres) with a member above z = %.4f m removed\n",
                  goes.size() - staying.size(), bed.scene.particles.size() - kept.size(), cut);
    } else {
      for (std::size_t i = 0; i < bed.scene.particles.size(); ++i) {
        if (bed.scene.particles.position[i].z + bed.scene.particles.radius[i] <= cut) {
          kept.add(bed.scene.particles.position[i], bed.scene.particles.radius[i], 0);
        }
      }
      std::printf("levelled: %zu spheres above z = %.4f m removed\n", bed.scene.particles.size() - kept.size(), cut);
      levelled.particles = kept;
    }
    levelled_stats = regolith::measure_bed(kept, levelled.materials, regolith::BedFrame{-o.depth, side * side});
  }
  // A clump bed measured by grains (a clump one grain, its union's volume, no contacts between its
  // own members); the member-based statistics above are kept for the older summaries' keys.
  std::optional<regolith::BedStatistics> grain_stats;
  if (!levelled.clumps.empty()) {
    grain_stats = regolith::measure_bed(levelled.particles, levelled.materials,
                                        regolith::BedFrame{-o.depth, side * side}, levelled.clumps);
    std::printf("by grains: %lld grains, porosity %.4f, bulk density %.1f kg/m^3, Z %.3f (core %.3f), "
                "rattlers %.1f %%\n",
                static_cast<long long>(grain_stats->grain_count), grain_stats->porosity,
                grain_stats->bulk_density, grain_stats->coordination_number,
                grain_stats->core_coordination_number, 100.0 * grain_stats->rattler_fraction);
  }

  // The landing scene: the settled bed, steel pads (material 2) with the Table 3 lander-soil pair.
  Scene soil = levelled;
  // The soil's rolling resistance is switched on here, after the deposition (the bed was
  // deposited and cached without it): the soil (0) and the box walls (1, the soil's own material).
  soil.materials[0].rolling_friction = o.rolling_friction;
  soil.materials[1].rolling_friction = o.rolling_friction;
  set_rolling_model(soil.materials[0], o.rolling_model);
  set_rolling_model(soil.materials[1], o.rolling_model);
  soil.materials.push_back(steel_material());
  MaterialPairOverride lander_soil;
  lander_soil.material_a = 0;
  lander_soil.material_b = 2;
  lander_soil.friction = 0.3;
  lander_soil.restitution = 0.1;
  lander_soil.rolling_friction = o.pad_rolling_friction;  // Table 3 gives none
  soil.pair_overrides.push_back(lander_soil);
  soil.gravity = {0.0, 0.0, -o.gravity};
  soil.safety.max_overlap_fraction = o.max_overlap;
  if (o.bonds) {
    soil.bonds.settings.tensile_strength = o.tensile_strength;
    soil.bonds.settings.shear_strength = o.shear_strength;
    soil.bonds.settings.radius_multiplier = o.bond_radius_multiplier;  // paper: 1, the mean radius
    soil.bonds.settings.contact_in_parallel = o.bond_contact_in_parallel;
    if (o.bond_modulus > 0.0) soil.bonds.settings.youngs_modulus = o.bond_modulus;
    if (o.bond_poisson_ratio >= -1.0) soil.bonds.settings.poisson_ratio = o.bond_poisson_ratio;
    soil.bonds.settings.creation_gap_tolerance = o.gap_tolerance;
    soil.bonds.create_at_start = true;
  }
  if (o.absorbing) {
    // Wave speeds and density unset: the backends estimate them (Voigt) from the bonds, or for an
    // unbonded bed from its Hertz-Mindlin contacts at t = 0 (docs/theory/boundaries.md).
    if (o.absorbing_planes == "floor") {
      soil.absorbing_boundary.planes = {0};
    } else if (o.absorbing_planes == "sides") {
      soil.absorbing_boundary.planes = {1, 2, 3, 4};
    } else {
      soil.absorbing_boundary.planes = {0, 1, 2, 3, 4};  // floor and the four sides
    }
    if (o.absorbing_model == "spring_dashpot") {
      // The viscoelastic face: the wave source is taken at the bed's top centre (the pads land
      // around it), so R_b is the bed's depth for the floor and the half-width for each side.
      Vec3 lo, hi;
      dem_setup::bounding_box(soil.particles, lo, hi);
      soil.absorbing_boundary.model = LysmerBoundary::Model::spring_dashpot;
      soil.absorbing_boundary.source_point = Vec3{0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y), hi.z};
    }
  }
  soil.time.step = o.step_fraction * rayleigh_time_step(soil);
  const std::vector<dem_setup::AbsorbingFace> absorbing_faces = unbonded_absorbing_faces(soil, o);
  for (const dem_setup::AbsorbingFace& f : absorbing_faces) {
    std::printf("absorbing plane %d (\"%s\"): %lld boundary particles over %.3f m^2, rho %.1f kg/m^3, "
                "c_p %.2f m/s, c_s %.2f m/s (Voigt, from the contacts at t = 0)\n",
                f.plane, soil.planes[static_cast<std::size_t>(f.plane)].name.c_str(),
                static_cast<long long>(f.particles), f.covered_area, f.bulk_density, f.p_wave_speed,
                f.s_wave_speed);
    if (f.normal_stiffness_per_area > 0.0) {
      std::printf("  spring-dashpot: R_b %.3f m, K_n %.4e Pa/m, K_s %.4e Pa/m (alpha_N %.3f, "
                  "alpha_T %.3f)\n",
                  f.source_distance, f.normal_stiffness_per_area, f.shear_stiffness_per_area,
                  soil.absorbing_boundary.normal_spring_coefficient,
                  soil.absorbing_boundary.tangential_spring_coefficient);
    }
  }

  // The lander: lowest pad point 5 mm above the highest sphere under any pad (legs at azimuths
  // k x 90 degrees, pads centred below the ankle joints), released so that it arrives there at
  // the paper's speed.
  std::array<Vec3, 4> pad_centre{};
  double top = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const double angle = 0.5 * M_PI * k;
    pad_centre[static_cast<std::size_t>(k)] = {d.footpad_joint_radius * std::cos(angle),
                                               d.footpad_joint_radius * std::sin(angle), 0.0};
    top = std::max(top, local_top(soil.particles, pad_centre[static_cast<std::size_t>(k)].x,
                                  pad_centre[static_cast<std::size_t>(k)].y, 0.5 * d.footpad_diameter));
  }
  const double gap = 0.005;
  d.clearance = top + gap;
  const double release_speed = std::sqrt(o.speed * o.speed - 2.0 * o.gravity * gap);
  d.velocity = {0.0, 0.0, -release_speed};
  const lander::LanderModel model = lander::build_lander_model(d);

  BackendOptions options;
  options.threads = o.threads;
  options.precision = o.precision == "mixed" ? Precision::mixed : Precision::double_precision;
  const BackendKind kind = o.backend == "cuda" ? BackendKind::cuda : BackendKind::cpu;
  coupling::LanderLanding landing(soil, model, 2, kind, options);
  const EnergyReport e_start = landing.simulation().soil().energies();
  const coupling::CoupledEnergy ce0 = landing.simulation().energy();
  const double lander_e0 = ce0.bodies.mechanical();  // potential relative to z = 0
  const double lander_ke0 = ce0.bodies.kinetic();
  std::printf("lander %s (%zu FEM structures%s), %.0f kg (legs %.1f %%), %.2f m/s at the surface, "
              "g = %.2f; bonds %lld; absorbing planes %s; dt = %.4e s (%.3f of the Rayleigh step), %.3f s\n",
              o.fidelity.c_str(), landing.structure_count(),
              flexible ? fmt::format(", {} exchange, Rayleigh damping {:g} 1/s M + {:g} s K",
                                     o.structure_explicit_exchange ? "explicit" : "implicit",
                                     o.structure_mass_damping, o.structure_stiffness_damping).c_str()
                       : "",
              o.mass, 100.0 * model.mass.leg_fraction(), o.speed, o.gravity,
              static_cast<long long>(landing.simulation().soil().read_bonds().size()),
              !o.absorbing                     ? "none (rigid box)"
              : o.absorbing_planes == "floor" ? "floor (rigid sides)"
              : o.absorbing_planes == "sides" ? "4 sides (rigid floor)"
                                              : "floor + 4 sides",
              soil.time.step, o.step_fraction,
              o.duration);

  // The legs' buffer and cabin readings exist where the lander has jointed legs; the rigid
  // lander's CSV has no such columns (no nan columns in the output).
  const bool legs_jointed = lander::has_leg_joints(model);
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    csv << "time,leg0_fz,leg1_fz,leg2_fz,leg3_fz,total_fz,cabin_vz,com_descent,pen0,pen1,pen2,pen3,"
           "stroke0,stroke1,stroke2,stroke3,buffer_force0,buffer_crush_work,broken_bonds,closure,strut_fz_total,"
           "soil_bonded,rolling_friction"
        << (legs_jointed ? ",buffer_force1,buffer_force2,buffer_force3,cabin_fz0,cabin_fz1,cabin_fz2,cabin_fz3,"
                           "cabin_f0,cabin_f1,cabin_f2,cabin_f3"
                         : "")
        << "\n";
  }
  std::array<double, 4> contact_height{};
  std::array<bool, 4> touched{};
  std::array<double, 4> max_pen{}, pen{};
  std::array<double, 4> peak_fz{}, peak_buffer_force{}, peak_strut{};
  // The leg's force on the cabin (hinge reaction + secondary struts), every step; nan without legs
  // (kept in memory only).
  const double not_applicable = std::numeric_limits<double>::quiet_NaN();
  std::array<Vec3, 4> cabin_force{};
  std::array<double, 4> buffer_force{}, peak_cabin_force{}, peak_cabin_fz{};
  double peak_cabin_any = 0.0, time_of_peak_cabin = 0.0;
  double max_descent = 0.0, time_of_max_descent = 0.0, time_of_peak = 0.0, peak_leg = 0.0;
  double rest_time = -1.0;
  double max_overlap_seen = 0.0;  // sampled at the 20 report times
  // The box faces' particles' outward motion, largest over the 20 report times (a spring-dashpot
  // face gives back its sink once the load is gone, so the end alone does not show it), and the
  // spring-dashpot faces' stored energy at its largest sample.
  std::vector<FaceMotion> face_motion_peak;
  double boundary_elastic_peak = 0.0, time_of_boundary_elastic_peak = 0.0;
  // The paper's ledger (LanderLanding: E0 + W_frame = E1 + E2 + E3 + E4): its closure against the
  // soil side, and the FEM structures' largest strain energy (0 below the flexible level).
  double max_ledger_closure = 0.0, peak_structure_strain = 0.0, time_of_peak_structure_strain = 0.0;
  const auto steps = static_cast<std::int64_t>(std::ceil(o.duration / soil.time.step));
  const std::int64_t report = std::max<std::int64_t>(1, steps / 20);
  const int buffer_count = o.fidelity == "rigid" ? 0 : 4;
  // A pad within one largest sphere diameter of the floor is pressing on the last layer: the soil
  // has not carried the lander on this bed (the old unbonded runs punched through small patches).
  // The run stops there with a diagnosis (exit code 4) instead of landing on the box floor.
  const double floor_guard = -o.depth + 2.0 * (1.0 + o.radius_spread) * o.radius;
  const std::vector<std::int64_t> owner = clump_owners(soil);  // for the sampled overlap
  std::string stop_reason;
  int stop_code = 0;
  std::int64_t steps_done = 0;
  for (std::int64_t n = 1; n <= steps; ++n) {
    const coupling::LandingSample& s = landing.advance(1);
    steps_done = n;
    bool finite = std::isfinite(s.impact_depth) && std::isfinite(s.cabin_velocity.z);
    for (std::size_t k = 0; k < 4; ++k) finite = finite && std::isfinite(norm(s.leg_force[k]));
    if (!finite) {
      stop_reason = fmt::format("non-finite landing sample at t = {:.5f} s (leg force, COM descent or cabin "
                                "velocity): the coupled run blew up", s.time);
      stop_code = 3;
      break;
    }
    for (std::size_t k = 0; k < 4; ++k) {
      const double low = lowest_pad_point(landing, static_cast<int>(k));
      if (low < floor_guard && stop_code == 0) {
        stop_reason = fmt::format("punch-through: leg {}'s footpad reached z = {:.4f} m at t = {:.5f} s, within one "
                                  "largest sphere diameter of the box floor (z = {:.3f} m; bed {:.3f} m deep): the "
                                  "soil does not carry the lander on this bed",
                                  k, low, s.time, -o.depth, o.depth);
        stop_code = 4;
      }
      if (!touched[k] && norm(s.leg_force[k]) > 0.0) {
        touched[k] = true;
        contact_height[k] = low;
      }
      pen[k] = touched[k] ? contact_height[k] - low : 0.0;
      max_pen[k] = std::max(max_pen[k], pen[k]);
      peak_fz[k] = std::max(peak_fz[k], s.leg_force[k].z);
      peak_strut[k] = std::max(peak_strut[k], norm(s.strut_force[k]));
      if (norm(s.leg_force[k]) > peak_leg) {
        peak_leg = norm(s.leg_force[k]);
        time_of_peak = s.time;
      }
      // The landing's sample carries both readings (lander::primary_strut_axial_force and
      // lander::leg_force_on_cabin, nan at the rigid level).
      if (buffer_count > 0) {
        buffer_force[k] = s.buffer_force[k];
        peak_buffer_force[k] = std::max(peak_buffer_force[k], buffer_force[k]);
      } else {
        buffer_force[k] = not_applicable;
      }
      if (legs_jointed) {
        cabin_force[k] = s.cabin_force[k];
        peak_cabin_force[k] = std::max(peak_cabin_force[k], norm(cabin_force[k]));
        peak_cabin_fz[k] = std::max(peak_cabin_fz[k], cabin_force[k].z);
        if (norm(cabin_force[k]) > peak_cabin_any) {
          peak_cabin_any = norm(cabin_force[k]);
          time_of_peak_cabin = s.time;
        }
      } else {
        cabin_force[k] = {not_applicable, not_applicable, not_applicable};
      }
    }
    max_ledger_closure = std::max(max_ledger_closure, std::fabs(s.energies.closure_error()));
    if (s.energies.structure_strain > peak_structure_strain) {
      peak_structure_strain = s.energies.structure_strain;
      time_of_peak_structure_strain = s.time;
    }
    if (s.impact_depth > max_descent) {
      max_descent = s.impact_depth;
      time_of_max_descent = s.time;
    }
    if (rest_time < 0.0 && landing.summary().first_contact_time >= 0.0 && s.cabin_velocity.z >= 0.0) {
      rest_time = s.time;  // the cabin's downward motion ends: the landing time
    }
    if (csv && (n % 4 == 0 || n == steps)) {
      const coupling::CoupledEnergy ce = landing.simulation().energy();
      csv << fmt::format("{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},"
                         "{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{},{:.3e},{:.6e},{},{:g}",
                         s.time, s.leg_force[0].z, s.leg_force[1].z, s.leg_force[2].z, s.leg_force[3].z,
                         s.total_force.z, s.cabin_velocity.z, s.impact_depth, pen[0], pen[1], pen[2],
                         pen[3], s.buffer_stroke[0], s.buffer_stroke[1], s.buffer_stroke[2],
                         s.buffer_stroke[3],
                         buffer_count > 0 ? buffer_force[0] : 0.0,  // 0 at rigid, as before
                         ce.bodies.buffer_crush_work, ce.soil.broken_bonds, s.closure_error,
                         s.total_strut_force.z, o.bonds ? 1 : 0, o.rolling_friction);
      if (legs_jointed) {
        csv << fmt::format(",{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}",
                           buffer_force[1], buffer_force[2], buffer_force[3], cabin_force[0].z,
                           cabin_force[1].z, cabin_force[2].z, cabin_force[3].z, norm(cabin_force[0]),
                           norm(cabin_force[1]), norm(cabin_force[2]), norm(cabin_force[3]));
      }
      csv << '\n';
    }
    if (stop_code != 0) break;
    if (n % report == 0) {
      const ParticleSnapshot sampled = landing.simulation().soil().read_particles();
      max_overlap_seen = std::max(max_overlap_seen, largest_overlap_ratio(sampled.particles, owner));
      const std::vector<FaceMotion> now_motion = box_face_motion(soil, sampled.particles);
      if (face_motion_peak.empty()) face_motion_peak = now_motion;
      for (std::size_t k = 0; k < now_motion.size() && k < face_motion_peak.size(); ++k) {
        face_motion_peak[k].mean_outward = std::max(face_motion_peak[k].mean_outward, now_motion[k].mean_outward);
        face_motion_peak[k].max_outward = std::max(face_motion_peak[k].max_outward, now_motion[k].max_outward);
      }
      const double stored = landing.simulation().soil().energies().boundary_elastic;
      if (stored > boundary_elastic_peak) {
        boundary_elastic_peak = stored;
        time_of_boundary_elastic_peak = s.time;
      }
      std::printf("t = %.4f s: leg F_z %6.1f %6.1f %6.1f %6.1f kN, cabin v_z %+.3f m/s, COM descent "
                  "%.4f m, pad penetration %.4f %.4f %.4f %.4f m, strokes %.4f %.4f %.4f %.4f m, "
                  "closure %.2e\n",
                  s.time, 1e-3 * s.leg_force[0].z, 1e-3 * s.leg_force[1].z, 1e-3 * s.leg_force[2].z,
                  1e-3 * s.leg_force[3].z, s.cabin_velocity.z, s.impact_depth, pen[0], pen[1],
                  pen[2], pen[3], s.buffer_stroke[0], s.buffer_stroke[1], s.buffer_stroke[2],
                  s.buffer_stroke[3], s.closure_error);
      std::fflush(stdout);
    }
  }

  if (stop_code != 0) std::fprintf(stderr, "%s\n", stop_reason.c_str());
  const std::vector<FaceMotion> face_motion =
      box_face_motion(soil, landing.simulation().soil().read_particles().particles);
  for (const FaceMotion& f : face_motion) {
    std::printf("box plane %d (\"%s\", %s): its %lld particles at t = 0 moved out of the bed by %.2f mm "
                "on average, %.2f mm at most\n",
                f.plane, soil.planes[static_cast<std::size_t>(f.plane)].name.c_str(),
                is_absorbing(soil, f.plane) ? "absorbing" : "rigid", static_cast<long long>(f.particles),
                1e3 * f.mean_outward, 1e3 * f.max_outward);
  }
  const coupling::LandingSummary& sum = landing.summary();
  const coupling::LandingSample& last = landing.last();
  const coupling::CoupledEnergy ce = landing.simulation().energy();
  const EnergyReport& es = ce.soil;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double max_pen_all = *std::max_element(max_pen.begin(), max_pen.end());
  const double mean_max_pen = (max_pen[0] + max_pen[1] + max_pen[2] + max_pen[3]) / 4.0;
  const double final_pen = (pen[0] + pen[1] + pen[2] + pen[3]) / 4.0;
  const double crush = ce.bodies.buffer_crush_work;
  const double soil_dissipated = es.dissipated() - e_start.dissipated();
  const double soil_mech_gain = es.mechanical() - e_start.mechanical();
  const double lander_e_end = ce.bodies.mechanical();
  std::string text;
  text += fmt::format("backend: {}\nprecision: {}\n", landing.simulation().soil().name(), o.precision);
  text += fmt::format("bond_modulus_Pa: {:.6g}\nbond_poisson_ratio: {:.4f}\nbond_radius_multiplier: {:.3f}\n",
                      o.bond_modulus > 0.0 ? o.bond_modulus : o.youngs_modulus,
                      o.bond_poisson_ratio >= -1.0 ? o.bond_poisson_ratio : o.poisson_ratio,
                      o.bond_radius_multiplier);
  text += fmt::format("bond_contact_in_parallel: {}\n", o.bond_contact_in_parallel);
  // The soil as run: bonded or not, its rolling resistance (switched on after the deposition,
  // which always ran without it) and the lander-soil pair's.
  text += fmt::format("soil: {}\nrolling_friction: {:g}\nrolling_model: {}\ndeposition_rolling_friction: 0\n"
                      "pad_rolling_friction: {:g}\n",
                      o.bonds ? "bonded" : "unbonded", o.rolling_friction, o.rolling_model, o.pad_rolling_friction);
  text += fmt::format("levelled: {}\n", o.level);
  // The grain; for clumps the count of clumps and the solid fraction of their unions (the
  // members' porosity below counts a clump's overlaps twice), and the bed measured by grains
  // (grain_*: regolith::measure_bed with the clumps; porosity, bulk_density and coordination
  // below keep their meaning of the earlier summaries: the member spheres, a clump's own member
  // pairs counted as contacts).
  text += fmt::format("grain: {}\nplacement: {}\n", o.grain, o.placement);
  if (!soil.clumps.empty()) {
    const ClumpMassProperties unit = clump_mass_properties(soil.clumps.templates[0], soil.clumps.integration_columns);
    double union_volume = 0.0, member_volume = 0.0;
    for (const Clump& c : soil.clumps.bodies) union_volume += unit.volume * c.scale * c.scale * c.scale;
    for (double r : soil.particles.radius) member_volume += (4.0 / 3.0) * M_PI * r * r * r;
    const double union_share = union_volume / member_volume;
    text += fmt::format("member_spacing: {:g}\nclumps: {}\nclump_union_porosity: {:.4f}\n"
                        "clump_union_bulk_density: {:.1f}\n",
                        o.member_spacing, soil.clumps.bodies.size(),
                        1.0 - (1.0 - levelled_stats.porosity) * union_share,
                        levelled_stats.bulk_density * union_share);
    if (grain_stats) {
      text += fmt::format("grains: {}\ngrain_porosity: {:.4f}\ngrain_bulk_density: {:.1f}\n"
                          "grain_coordination: {:.3f}\ngrain_core_coordination: {:.3f}\n"
                          "grain_rattler_fraction: {:.4f}\n",
                          grain_stats->grain_count, grain_stats->porosity, grain_stats->bulk_density,
                          grain_stats->coordination_number, grain_stats->core_coordination_number,
                          grain_stats->rattler_fraction);
    }
  }
  text += fmt::format("particles: {}\nradius_mm: {:.1f}\nradius_spread: {:.2f}\nsphere_density: {:.0f}\n",
                      levelled_stats.particle_count, 1e3 * o.radius, o.radius_spread, o.sphere_density);
  text += fmt::format("bed_side_m: {:.3f}\nbed_depth_m: {:.3f}\nmargin_m: {:.3f}\nporosity: {:.4f}\n"
                      "bulk_density: {:.1f}\ncoordination: {:.3f}\n",
                      side, o.depth, o.margin, levelled_stats.porosity, levelled_stats.bulk_density,
                      levelled_stats.coordination_number);
  text += fmt::format("stage1_stroke_m: {:.3f}\n", o.stage1_stroke);
  text += fmt::format("structures: {}\nstructure_mass_damping_per_s: {:g}\nstructure_stiffness_damping_s: {:g}\n"
                      "structure_exchange: {}\nthreads: {}\n",
                      landing.structure_count(), o.structure_mass_damping, o.structure_stiffness_damping,
                      flexible ? (o.structure_explicit_exchange ? "explicit" : "implicit") : "none", o.threads);
  text += fmt::format("bonds: {}\nabsorbing: {}\nfidelity: {}\ntime_step_s: {:.5e}\nstep_fraction: {:.4f}\n",
                      landing.simulation().soil().read_bonds().size(), o.absorbing, o.fidelity,
                      soil.time.step, o.step_fraction);
  if (o.absorbing) text += fmt::format("absorbing_planes: {}\n", o.absorbing_planes);
  if (o.absorbing && o.absorbing_model != "dashpot") {
    std::string rb, kn;
    for (const dem_setup::AbsorbingFace& f : absorbing_faces) {
      rb += fmt::format("{}{:.4f}", rb.empty() ? "" : ", ", f.source_distance);
      kn += fmt::format("{}{:.5e}", kn.empty() ? "" : ", ", f.normal_stiffness_per_area);
    }
    text += fmt::format("absorbing_model: {}\nabsorbing_source_distance_m: [{}]\n"
                        "absorbing_normal_stiffness_per_area_Pa_m: [{}]\n",
                        o.absorbing_model, rb, kn);
  }
  if (!absorbing_faces.empty()) {
    // The absorbing planes' estimate for an unbonded soil, in the order of absorbing_plane_names.
    std::string names, cp, cs;
    for (const dem_setup::AbsorbingFace& f : absorbing_faces) {
      names += fmt::format("{}{}", names.empty() ? "" : ", ", soil.planes[static_cast<std::size_t>(f.plane)].name);
      cp += fmt::format("{}{:.3f}", cp.empty() ? "" : ", ", f.p_wave_speed);
      cs += fmt::format("{}{:.3f}", cs.empty() ? "" : ", ", f.s_wave_speed);
    }
    text += fmt::format("absorbing_plane_names: [{}]\nabsorbing_wave_speeds_from: contacts\n"
                        "absorbing_bulk_density: {:.1f}\n"
                        "absorbing_p_wave_speed_m_s: [{}]\nabsorbing_s_wave_speed_m_s: [{}]\n",
                        names, absorbing_faces[0].bulk_density, cp, cs);
  }
  text += fmt::format("first_contact_s: {:.5f}\npeak_leg_force_kN: {:.3f}\npeak_leg_force_time_s: {:.5f}\n"
                      "peak_leg_fz_kN: [{:.3f}, {:.3f}, {:.3f}, {:.3f}]\npeak_total_force_kN: {:.3f}\n",
                      sum.first_contact_time, 1e-3 * peak_leg, time_of_peak, 1e-3 * peak_fz[0],
                      1e-3 * peak_fz[1], 1e-3 * peak_fz[2], 1e-3 * peak_fz[3], 1e-3 * sum.peak_total_force);
  text += fmt::format("strut_contacts: {}\npeak_strut_force_kN: [{:.3f}, {:.3f}, {:.3f}, {:.3f}]\n"
                      "peak_total_strut_force_kN: {:.3f}\nmax_strut_contact_count: {}\n",
                      o.strut_contacts, 1e-3 * peak_strut[0], 1e-3 * peak_strut[1], 1e-3 * peak_strut[2],
                      1e-3 * peak_strut[3], 1e-3 * sum.peak_total_strut_force, sum.max_strut_contacts);
  text += fmt::format("peak_buffer_force_kN: [{:.3f}, {:.3f}, {:.3f}, {:.3f}]\n", 1e-3 * peak_buffer_force[0],
                      1e-3 * peak_buffer_force[1], 1e-3 * peak_buffer_force[2], 1e-3 * peak_buffer_force[3]);
  // The leg's force on the cabin (every step; its 5 ms moving average is analyse_drop.py's, from
  // the CSV's cabin_fz columns like the pad force's).
  if (legs_jointed) {
    text += fmt::format("leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody{})\n"
                        "peak_leg_cabin_force_kN: [{:.3f}, {:.3f}, {:.3f}, {:.3f}]\n"
                        "peak_leg_cabin_fz_kN: [{:.3f}, {:.3f}, {:.3f}, {:.3f}]\n"
                        "peak_leg_cabin_force_max_kN: {:.3f}\npeak_leg_cabin_force_time_s: {:.5f}\n",
                        flexible ? "; the FEM structures ride on the bodies and do not carry it" : "",
                        1e-3 * peak_cabin_force[0], 1e-3 * peak_cabin_force[1], 1e-3 * peak_cabin_force[2],
                        1e-3 * peak_cabin_force[3], 1e-3 * peak_cabin_fz[0], 1e-3 * peak_cabin_fz[1],
                        1e-3 * peak_cabin_fz[2], 1e-3 * peak_cabin_fz[3], 1e-3 * peak_cabin_any,
                        time_of_peak_cabin);
  } else {
    text += "leg_cabin_force: not applicable (rigid lander: one body, no legs)\n"
            "peak_leg_cabin_force_kN: not applicable\npeak_leg_cabin_fz_kN: not applicable\n";
  }
  text += fmt::format("max_pad_penetration_mm: [{:.2f}, {:.2f}, {:.2f}, {:.2f}]\nmean_max_pad_penetration_mm: {:.2f}\n"
                      "final_mean_pad_penetration_mm: {:.2f}\n",
                      1e3 * max_pen[0], 1e3 * max_pen[1], 1e3 * max_pen[2], 1e3 * max_pen[3],
                      1e3 * mean_max_pen, 1e3 * final_pen);
  text += fmt::format("max_com_descent_mm: {:.2f}\ntime_of_max_com_descent_s: {:.5f}\nfinal_com_descent_mm: {:.2f}\n"
                      "landing_time_s: {:.5f}\nfinal_cabin_vz: {:.4f}\n",
                      1e3 * max_descent, time_of_max_descent, 1e3 * last.impact_depth,
                      rest_time >= 0.0 ? rest_time - sum.first_contact_time : -1.0, last.cabin_velocity.z);
  text += fmt::format("max_buffer_stroke_mm: [{:.2f}, {:.2f}, {:.2f}, {:.2f}]\n", 1e3 * sum.max_buffer_stroke[0],
                      1e3 * sum.max_buffer_stroke[1], 1e3 * sum.max_buffer_stroke[2], 1e3 * sum.max_buffer_stroke[3]);
  text += fmt::format("lander_kinetic_start_J: {:.1f}\nlander_mechanical_start_J: {:.1f}\nlander_mechanical_end_J: {:.1f}\n"
                      "buffer_crush_work_J: {:.1f}\nsoil_dissipated_J: {:.1f}\nsoil_mechanical_gain_J: {:.1f}\n",
                      lander_ke0, lander_e0, lander_e_end, crush, soil_dissipated, soil_mech_gain);
  text += fmt::format("soil_damping_J: {:.1f}\nsoil_friction_J: {:.1f}\nbond_breakage_J: {:.1f}\n"
                      "bond_break_contact_J: {:.1f}\nboundary_absorbed_J: {:.1f}\nbroken_bonds: {}\n",
                      es.normal_damping_work + es.tangential_damping_work - e_start.normal_damping_work -
                          e_start.tangential_damping_work,
                      es.friction_work - e_start.friction_work, es.bond_breakage_work - e_start.bond_breakage_work,
                      es.bond_break_contact_energy - e_start.bond_break_contact_energy,
                      es.boundary_damping_work - e_start.boundary_damping_work, es.broken_bonds);
  text += fmt::format("max_particle_overlap_ratio_sampled: {:.3f}\n", max_overlap_seen);
  const coupling::LandingEnergies& le = last.energies;
  text += fmt::format("ledger_E0_J: {:.1f}\nledger_E1_J: {:.1f}\nledger_E2_J: {:.1f}\nledger_E3_J: {:.1f}\n"
                      "ledger_E4_J: {:.1f}\nledger_E4_measured_J: {:.1f}\nstructure_strain_J: {:.2f}\n"
                      "structure_kinetic_J: {:.2f}\nstructure_damping_J: {:.2f}\nstructure_frame_work_J: {:.2f}\n"
                      "peak_structure_strain_J: {:.2f}\ntime_of_peak_structure_strain_s: {:.5f}\n"
                      "final_ledger_closure: {:.3e}\nmax_ledger_closure: {:.3e}\n",
                      le.initial, le.strain, le.lander_mechanical, le.buffer_absorbed, le.soil_share,
                      le.soil_measured, le.structure_strain, le.structure_kinetic, le.structure_damping,
                      le.structure_frame_work, peak_structure_strain, time_of_peak_structure_strain,
                      le.closure_error(), max_ledger_closure);
  text += fmt::format("final_closure: {:.3e}\nmax_closure: {:.3e}\nsteps: {}\nwall_s: {:.1f}\nbed_wall_s: {:.1f}\n",
                      last.closure_error, sum.max_closure_error, steps_done, seconds, bed_seconds);
  if (!face_motion.empty()) {
    // Outward motion of the particles next to the floor and the four sides (box_face_motion).
    std::string mean, largest;
    for (const FaceMotion& f : face_motion) {
      mean += fmt::format("{}{:.3f}", mean.empty() ? "" : ", ", 1e3 * f.mean_outward);
      largest += fmt::format("{}{:.3f}", largest.empty() ? "" : ", ", 1e3 * f.max_outward);
    }
    text += fmt::format("box_face_outward_displacement_mean_mm: [{}]\nbox_face_outward_displacement_max_mm: [{}]\n",
                        mean, largest);
  }
  if (!face_motion_peak.empty()) {
    // The same, largest over the 20 report samples (each face's mean and max separately).
    std::string mean, largest;
    for (const FaceMotion& f : face_motion_peak) {
      mean += fmt::format("{}{:.3f}", mean.empty() ? "" : ", ", 1e3 * f.mean_outward);
      largest += fmt::format("{}{:.3f}", largest.empty() ? "" : ", ", 1e3 * f.max_outward);
    }
    text += fmt::format("box_face_outward_displacement_sampled_peak_mean_mm: [{}]\n"
                        "box_face_outward_displacement_sampled_peak_max_mm: [{}]\n",
                        mean, largest);
  }
  if (o.absorbing && o.absorbing_model != "dashpot") {
    text += fmt::format("boundary_elastic_sampled_peak_J: {:.1f}\nboundary_elastic_sampled_peak_time_s: {:.4f}\n",
                        boundary_elastic_peak, time_of_boundary_elastic_peak);
  }
  text += fmt::format("stopped: {}\n", stop_code == 0 ? std::string("no (ran to the end)") : stop_reason);
  std::printf("%s", text.c_str());
  std::printf("soil: %s, rolling friction %g (%s; pads %g)\n", o.bonds ? "bonded" : "unbonded", o.rolling_friction,
              o.rolling_model.c_str(), o.pad_rolling_friction);
  std::printf("summary: %s lander (struts %s): peak single-leg soil force %.1f kN (experiment 80 kN), pad penetration %.1f mm "
              "(max of the mean %.1f mm; experiment 90 mm), COM descent %.1f mm; closure %.1e (ledger %.1e); "
              "%.1f s wall\n",
              o.fidelity.c_str(), o.strut_contacts ? "touch the soil" : "off", 1e-3 * peak_leg, 1e3 * max_pen_all, 1e3 * mean_max_pen, 1e3 * max_descent, sum.max_closure_error,
              max_ledger_closure, seconds);
  if (legs_jointed) {
    std::printf("the load on one leg, three readings (largest over the legs, every step): soil on the footpad %.1f kN, "
                "primary strut axial (buffer) %.1f kN, leg on the cabin %.1f kN (F_z %.1f kN)\n",
                1e-3 * peak_leg, 1e-3 * *std::max_element(peak_buffer_force.begin(), peak_buffer_force.end()),
                1e-3 * peak_cabin_any, 1e-3 * *std::max_element(peak_cabin_fz.begin(), peak_cabin_fz.end()));
  } else {
    std::printf("the load on one leg: soil on the footpad %.1f kN; primary strut and leg-on-cabin readings not "
                "applicable (rigid lander)\n", 1e-3 * peak_leg);
  }
  if (!o.summary.empty()) {
    std::ofstream out(o.summary);
    out << text;
  }
  return stop_code;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"touchdown_earth_drop: the paper's Table 2 Earth drop on a bonded bed (CPU reference or CUDA soil)"};
  app.add_option("--mass", o.mass, "lander mass, kg");
  app.add_option("--speed", o.speed, "vertical speed at the soil surface, m/s");
  app.add_option("--gravity", o.gravity, "m/s^2");
  app.add_option("--fidelity", o.fidelity, "rigid, rigid_with_buffers or flexible (FEM structures on the bodies)");
  app.add_option("--structure-mass-damping", o.structure_mass_damping,
                 "flexible: Rayleigh mass damping of the FEM structures, 1/s (default 0: the paper gives none)");
  app.add_option("--structure-stiffness-damping", o.structure_stiffness_damping,
                 "flexible: Rayleigh stiffness damping of the FEM structures, s (default 0)");
  app.add_flag("!--no-strut-contacts", o.strut_contacts,
               "only the footpads touch the soil (the struts' capsule contacts off: the session-3 model)");
  app.add_flag("--explicit-exchange", o.structure_explicit_exchange,
               "flexible: explicit soil-shell exchange instead of the implicit default");
  app.add_option("--radius", o.radius, "mean sphere radius, m");
  app.add_option("--radius-spread", o.radius_spread, "radii uniform in (1 -+ spread) R");
  app.add_option("--sphere-density", o.sphere_density, "sphere material density, kg/m^3");
  app.add_option("--youngs-modulus", o.youngs_modulus, "soil Young's modulus, Pa");
  app.add_option("--tensile-strength", o.tensile_strength, "bond tensile strength, Pa");
  app.add_option("--shear-strength", o.shear_strength, "bond shear strength, Pa");
  app.add_option("--gap-tolerance", o.gap_tolerance, "bond creation gap / mean radius");
  app.add_flag("!--no-bonds", o.bonds, "unbonded soil (absorbing planes: wave speeds from the contacts)");
  app.add_option("--rolling-friction", o.rolling_friction,
                 "soil rolling friction mu_r (sphere-sphere and sphere-wall, under --rolling-model; switched on "
                 "after the deposition; 0: off, the default)");
  app.add_option("--rolling-model", o.rolling_model,
                 "the soil's rolling law: constant_torque (default) or elastic_plastic (both backends)");
  app.add_option("--pad-rolling-friction", o.pad_rolling_friction,
                 "rolling friction of the lander-soil pair (default 0: the paper's Table 3 pair has none)");
  app.add_flag("!--rigid-walls", o.absorbing, "rigid box instead of absorbing floor and sides");
  app.add_option("--absorbing-planes", o.absorbing_planes,
                 "which box planes absorb: all (default: floor and four sides), floor (rigid sides) or sides "
                 "(rigid floor); ignored with --rigid-walls")
      ->check(CLI::IsMember({"all", "floor", "sides"}));
  app.add_option("--absorbing-model", o.absorbing_model,
                 "absorbing faces' law: dashpot (default: Lysmer dashpots and the t = 0 reaction) or "
                 "spring_dashpot (a static spring alpha G / R_b beside them, R_b from the bed's top "
                 "centre to each face; docs/theory/boundaries.md)")
      ->check(CLI::IsMember({"dashpot", "spring_dashpot"}));
  app.add_option("--grain", o.grain,
                 "grain shape: sphere (default), dimer (2 spheres, aspect 1.5) or tetra (4 spheres on a regular "
                 "tetrahedron of edge r): rigid clumps of the drawn radius r (needs --no-bonds), as touchdown_triaxial")
      ->check(CLI::IsMember({"sphere", "dimer", "tetra"}));
  app.add_option("--member-spacing", o.member_spacing,
                 "clump grains: distance between member centres in radii (dimer: aspect (spacing + 2) / 2; "
                 "tetra: the edge)");
  app.add_option("--placement", o.placement,
                 "deposition placement: lattice (default; settles into vertical columns) or random (random "
                 "sequential addition, no columns; docs/verification/soil_calibration.md section 12)")
      ->check(CLI::IsMember({"lattice", "random"}));
  app.add_option("--margin", o.margin, "bed beyond the footpad rims on each side, m");
  app.add_option("--depth", o.depth, "bed depth, m");
  app.add_option("--seed", o.seed, "deposition seed");
  app.add_option("--settle-fraction", o.settle_fraction, "deposition step / Rayleigh step");
  app.add_option("--settle-tolerance", o.settle_tolerance, "settled: KE < this x M g d_max");
  app.add_option("--bed-cache", o.bed_cache, "settled bed file (read if it matches, else written)");
  app.add_option("--step-fraction", o.step_fraction, "landing step / Rayleigh step");
  app.add_option("--duration", o.duration, "s of landing");
  app.add_option("--max-overlap", o.max_overlap, "blow-up limit on overlap / radius");
  app.add_option("--stage1-stroke", o.stage1_stroke, "stroke of the 50 kN stage, m (of 0.2 m)");
  app.add_flag("--level", o.level, "strike the bed off level before bonding");
  app.add_option("--bond-modulus", o.bond_modulus, "bond Young's modulus E_b, Pa: k_n = E_b / (r_i + r_j) (0: the soil's E)");
  app.add_option("--bond-poisson-ratio", o.bond_poisson_ratio,
                 "bond Poisson ratio nu_b: k_n / k_s = 2 (1 + nu_b) (unset: the soil's nu)");
  app.add_option("--bond-radius-multiplier", o.bond_radius_multiplier, "bond disk radius / mean radius (paper: 1)");
  app.add_flag("--bond-contact-in-parallel", o.bond_contact_in_parallel,
               "keep the damped Hertz-Mindlin contact of bonded pairs beside the bond (both backends)");
  app.add_option("--backend", o.backend, "soil backend: cpu (reference) or cuda");
  app.add_option("--precision", o.precision, "double, or mixed (cuda only)");
  app.add_option("--threads", o.threads, "CPU threads");
  app.add_option("--csv", o.csv, "time series output");
  app.add_option("--summary", o.summary, "key: value summary output");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const BackendUnavailableError& e) {
    std::fprintf(stderr, "backend '%s' unavailable: %s\n(build with -DTOUCHDOWN_ENABLE_CUDA=ON and run on a "
                 "machine with a CUDA device, or use --backend cpu)\n", o.backend.c_str(), e.what());
    return 5;
  } catch (const SimulationBlowUpError& e) {
    std::fprintf(stderr, "blow-up: %s\n", e.what());
    return 3;
  } catch (const InvalidSceneError& e) {
    std::fprintf(stderr, "invalid input: %s\n", e.what());
    return 2;
  } catch (const Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  // Exit codes: 0 done; 2 bad input; 3 blow-up (also a non-finite sample); 4 punch-through (a pad
  // reached the floor; summary written up to then); 5 backend unavailable; 1 other errors.
}
