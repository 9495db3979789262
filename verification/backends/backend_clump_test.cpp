/// Rigid multi-sphere clumps (docs/theory/dem.md section 13, docs/theory/cuda.md "Clumps") on the
/// CUDA backend against the CPU reference (docs/verification/cuda.md, "Clumps"), Ginkgo style:
/// a settling bed of dimers, tetrahedra, bent trimers and free spheres in a walled box through
/// many neighbour rebuilds, a clump dropped on a triangle-mesh floor, and the torque-free
/// asymmetric rotor. Positions, velocities, spins, forces and torques of every particle and the
/// clumps' read-back (read_clumps) must be bitwise those of the reference in double precision on
/// the host emulation; the ledger within named tolerances (sums in another order); mixed
/// precision within the float law's measured bounds. The members
/// of one clump overlap, so a backend that let them interact (no intra-clump exclusion) parts
/// from the reference at the first step; one that summed a clump's member loads in another order
/// parts by ulps, which the bitwise comparison catches.
///
/// Built once per backend like backend_equivalence_test.cpp: against the host emulation of the
/// CUDA kernels (label cpu, CI) and against the device (label gpu, skipped without a GPU).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "backend_compare.hpp"
#include "../split_mix.hpp"
#include "backend_targets.hpp"
#include "touchdown/clump_pose.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/cuda_backend.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::backend_tests {
namespace {

constexpr double kDensity = 2500.0;

Material grain_material() {
  Material m;
  m.name = "grain";
  m.youngs_modulus = 1.0e7;
  m.poisson_ratio = 0.3;
  m.density = kDensity;
  m.restitution = 0.5;
  m.friction = 0.5;
  return m;
}

ClumpTemplate dimer(double r) {
  ClumpTemplate t;
  t.name = "dimer";
  t.member_offsets = {{-0.5 * r, 0.0, 0.0}, {0.5 * r, 0.0, 0.0}};  // overlapping members
  t.member_radii = {r, r};
  return t;
}

/// A regular tetrahedron of four overlapping spheres (centres 1.2 r apart).
ClumpTemplate tetra(double r) {
  ClumpTemplate t;
  t.name = "tetra";
  const double a = 1.2 * r / std::sqrt(8.0);
  t.member_offsets = {{a, a, a}, {a, -a, -a}, {-a, a, -a}, {-a, -a, a}};
  t.member_radii = {r, r, r, r};
  return t;
}

/// Unequal spheres, no symmetry: three distinct principal moments, axes off the template's.
ClumpTemplate bent_trimer(double r) {
  ClumpTemplate t;
  t.name = "bent trimer";
  t.member_offsets = {{0.0, 0.0, 0.0}, {1.3 * r, 0.2 * r, 0.1 * r}, {-0.3 * r, 1.1 * r, -0.2 * r}};
  t.member_radii = {r, 0.8 * r, 0.6 * r};
  return t;
}

using Random = verification::SplitMix;

/// A walled box (floor and four side walls) of clumps of three shapes and free spheres, falling
/// at different speeds under tilted gravity so that the layers run into each other, the floor
/// and the walls within a few hundred steps. The second material has the elastic-plastic rolling
/// law (its pair slots carry the stored torque across the rebuilds); a forced rebuild every 10
/// steps.
Scene settling_bed() {
  Scene s;
  s.materials.push_back(grain_material());
  Material rolling = grain_material();
  rolling.name = "rolling grain";
  rolling.rolling_friction = 0.2;
  rolling.rolling_model = RollingModel::elastic_plastic;
  s.materials.push_back(rolling);
  s.time.step = 2e-5;
  s.gravity = {0.3, -0.2, -9.81};
  s.neighbours.forced_rebuild_interval = 10;
  const double r = 0.002, cell = 3.6 * r;  // the bounding spheres (<= 1.9 r) do not overlap
  const int per_side = 5;
  const double side = per_side * cell;
  const char* names[5] = {"floor", "x-", "x+", "y-", "y+"};
  const Vec3 normals[5] = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  const Vec3 points[5] = {{0, 0, 0}, {0, 0, 0}, {side, 0, 0}, {0, 0, 0}, {0, side, 0}};
  for (int k = 0; k < 5; ++k) {
    Plane p;
    p.name = names[k];
    p.normal = normals[k];
    p.point = points[k];
    p.material = 0;
    s.planes.push_back(p);
  }
  s.clumps.templates = {dimer(r), tetra(0.8 * r), bent_trimer(0.9 * r)};
  Random random{21};
  const int count = 3 * per_side * per_side;
  for (int k = 0; k < count; ++k) {
    const int layer = k / (per_side * per_side), in_layer = k % (per_side * per_side);
    const Vec3 centre{(in_layer % per_side + 0.5) * cell, (in_layer / per_side + 0.5) * cell,
                      (layer + 0.6) * cell};
    const Vec3 velocity{1.5 * (random.uniform() - 0.5), 1.5 * (random.uniform() - 0.5),
                        1.5 * (random.uniform() - 0.5) - 0.5};
    const Vec3 spin{60.0 * (random.uniform() - 0.5), 60.0 * (random.uniform() - 0.5),
                    60.0 * (random.uniform() - 0.5)};
    const std::int32_t material = k % 3 == 0 ? 1 : 0;
    if (k % 4 == 3) {  // a free sphere among the clumps
      s.particles.add(centre, (0.8 + 0.3 * random.uniform()) * r, material, velocity, spin);
      continue;
    }
    Clump c;
    c.template_index = k % 3;
    c.scale = 0.9 + 0.2 * random.uniform();
    c.position = centre;
    c.orientation = uniform_rotation(random.uniform(), random.uniform(), random.uniform());
    c.velocity = velocity;
    c.angular_velocity = spin;
    append_clump(s, c, material);
  }
  return s;
}

/// The reference's drop scene (verification/dem/clump_test.cpp) on a two-triangle mesh floor.
Scene clump_on_mesh_floor() {
  Scene s;
  s.materials.push_back(grain_material());
  s.time.step = 1e-5;
  s.gravity = {0.0, 0.0, -9.81};
  TriangleMesh floor;
  floor.name = "floor mesh";
  floor.vertices = {{-1.0, -1.0, 0.0}, {1.0, -1.0, 0.0}, {1.0, 1.0, 0.0}, {-1.0, 1.0, 0.0}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.meshes.push_back(floor);
  s.clumps.templates.push_back(bent_trimer(0.005));
  Clump c;
  c.position = {0.0, 0.0, 0.012};
  c.orientation = normalised({0.8, 0.3, 0.4, -0.2});
  c.velocity = {0.1, 0.0, -0.4};
  c.angular_velocity = {2.0, 1.0, -3.0};
  append_clump(s, c, 0);
  return s;
}

/// The torque-free asymmetric rotor of the reference's tests: spin off every principal axis.
Scene free_rotor() {
  Scene s;
  s.materials.push_back(grain_material());
  s.time.step = 1e-4;
  s.clumps.templates.push_back(bent_trimer(0.01));
  Clump c;
  c.position = {0.1, 0.2, 0.3};
  c.orientation = normalised({0.9, 0.1, -0.3, 0.2});
  c.velocity = {0.2, -0.1, 0.05};
  c.angular_velocity = {3.0, -2.0, 5.0};
  append_clump(s, c, 0);
  return s;
}

/// Clumps on absorbing (Lysmer) planes, the Eq. 6 bed's boundary: a walled box whose floor and
/// x- wall are absorbing (docs/theory/boundaries.md), the wave speeds given, the bulk density
/// computed from the bed (a clump counted once: mass shares). The bottom layer lies on the floor
/// at 2 % overlap (flat dimers and free spheres: every member a boundary particle with a static
/// reaction F_0), its first column against the x- wall (dimers along y), moving and spinning at
/// random so that both the normal and the shear dashpots act on members from the first step; two
/// layers of tumbling dimers, tetrahedra, bent trimers and spheres fall onto it under tilted
/// gravity. The y walls and x+ are ordinary planes.
Scene absorbing_bed() {
  Scene s;
  s.materials.push_back(grain_material());
  s.time.step = 2e-5;
  s.gravity = {0.3, -0.2, -9.81};
  s.neighbours.forced_rebuild_interval = 10;
  const double r = 0.002, cell = 3.6 * r;
  const int per_side = 4;
  const double side = per_side * cell;
  const char* names[5] = {"absorbing floor", "absorbing x-", "x+", "y-", "y+"};
  const Vec3 normals[5] = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  const Vec3 points[5] = {{0, 0, 0}, {0, 0, 0}, {side, 0, 0}, {0, 0, 0}, {0, side, 0}};
  for (int k = 0; k < 5; ++k) {
    Plane p;
    p.name = names[k];
    p.normal = normals[k];
    p.point = points[k];
    s.planes.push_back(p);
  }
  s.absorbing_boundary.planes = {0, 1};
  s.absorbing_boundary.p_wave_speed = 100.0;  // given: an unbonded bed has no estimate
  s.absorbing_boundary.s_wave_speed = 50.0;
  s.clumps.templates = {dimer(r), tetra(0.8 * r), bent_trimer(0.9 * r)};
  Random random{5};
  const double seat = 0.98;  // centre height / radius on the absorbing planes: 2 % overlap
  for (int layer = 0; layer < 3; ++layer) {
    for (int in_layer = 0; in_layer < per_side * per_side; ++in_layer) {
      const int column = in_layer % per_side, row = in_layer / per_side;
      const bool bottom = layer == 0;
      const double speed = bottom ? 0.2 : 1.5;
      const double spin_rate = bottom ? 20.0 : 60.0;
      const Vec3 velocity{speed * (random.uniform() - 0.5), speed * (random.uniform() - 0.5),
                          speed * (random.uniform() - 0.5) - (bottom ? 0.0 : 0.5)};
      const Vec3 spin{spin_rate * (random.uniform() - 0.5), spin_rate * (random.uniform() - 0.5),
                      spin_rate * (random.uniform() - 0.5)};
      Vec3 centre{(column + 0.5) * cell, (row + 0.5) * cell, (layer + 0.6) * cell};
      if ((layer * 16 + in_layer) % 5 == 4) {  // a free sphere among the clumps
        const double radius = (0.8 + 0.3 * random.uniform()) * r;
        if (bottom) centre.z = seat * radius;
        if (bottom && column == 0) centre.x = seat * radius;
        s.particles.add(centre, radius, 0, velocity, spin);
        continue;
      }
      Clump c;
      c.position = centre;
      c.velocity = velocity;
      c.angular_velocity = spin;
      if (bottom) {
        // A flat dimer (both members on the floor), along y in the first column (both against
        // the x- wall too), turned about z elsewhere.
        c.template_index = 0;
        c.scale = 1.0;
        c.position.z = seat * r;
        if (column == 0) {
          c.position.x = seat * r;
          c.orientation = axis_angle({0.0, 0.0, 1.0}, 0.5 * M_PI);
        } else {
          c.orientation = axis_angle({0.0, 0.0, 1.0}, 2.0 * M_PI * random.uniform());
        }
      } else {
        c.template_index = in_layer % 3;
        c.scale = 0.9 + 0.2 * random.uniform();
        c.orientation = uniform_rotation(random.uniform(), random.uniform(), random.uniform());
      }
      append_clump(s, c, 0);
    }
  }
  return s;
}

/// A packed block of flat dimers (3 x 4 x 2, along x) whose neighbours overlap by 2 % of the
/// radius, on the absorbing floor and against the absorbing x- wall at the same overlap, the wave
/// speeds not given: both backends estimate them from the bed's contacts at t = 0 (the shared
/// host set-up, dem_setup::contact_springs, a clump's own members left out), the unbonded soil of
/// touchdown_earth_drop --grain dimer. The block springs apart a little and settles under
/// gravity with random small velocities and spins.
Scene packed_absorbing_bed() {
  Scene s;
  s.materials.push_back(grain_material());
  s.time.step = 2e-5;
  s.gravity = {0.0, 0.0, -9.81};
  s.neighbours.forced_rebuild_interval = 10;
  const double r = 0.002;
  const int nx = 3, ny = 4, nz = 2;
  const double seat = 0.98, pitch_x = 2.98 * r, pitch = 1.98 * r;
  const char* names[5] = {"absorbing floor", "absorbing x-", "x+", "y-", "y+"};
  const Vec3 normals[5] = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  const Vec3 points[5] = {
      {0, 0, 0}, {0, 0, 0}, {nx * pitch_x + 0.2 * r, 0, 0}, {0, 0, 0}, {0, ny * pitch + 0.2 * r, 0}};
  for (int k = 0; k < 5; ++k) {
    Plane p;
    p.name = names[k];
    p.normal = normals[k];
    p.point = points[k];
    s.planes.push_back(p);
  }
  s.absorbing_boundary.planes = {0, 1};  // wave speeds and bulk density from the bed
  s.clumps.templates = {dimer(r)};
  Random random{9};
  for (int z = 0; z < nz; ++z) {
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        Clump c;
        c.position = {(seat + 0.5) * r + x * pitch_x, (1.05 + 1.98 * y) * r, seat * r + z * pitch};
        c.velocity = {0.05 * (random.uniform() - 0.5), 0.05 * (random.uniform() - 0.5),
                      0.05 * (random.uniform() - 0.5)};
        c.angular_velocity = {5.0 * (random.uniform() - 0.5), 5.0 * (random.uniform() - 0.5),
                              5.0 * (random.uniform() - 0.5)};
        append_clump(s, c, 0);
      }
    }
  }
  return s;
}

/// The packed dimer block with spring-dashpot faces (session 9, docs/theory/boundaries.md), R_b
/// from the block's top centre as touchdown_earth_drop takes it: the springs act at the members'
/// centres and reach each clump as force and torque.
Scene packed_spring_dashpot_bed() {
  Scene s = packed_absorbing_bed();
  const double r = 0.002;
  s.absorbing_boundary.model = LysmerBoundary::Model::spring_dashpot;
  s.absorbing_boundary.source_point = Vec3{0.5 * 3 * 2.98 * r, 0.5 * 4 * 1.98 * r, 0.98 * r + 1.98 * r + r};
  return s;
}

struct Case {
  std::string name;
  Scene (*make)();
  std::vector<std::int64_t> chunks;  ///< advances, compared after each
};

std::vector<Case> cases() {
  // Uneven chunks: advance boundaries fall between the rebuilds (on the device: whole graphs,
  // remainder graphs and single steps).
  return {{"settling_bed", &settling_bed, {1, 499, 1370, 3130}},
          {"mesh_floor", &clump_on_mesh_floor, {1, 999, 1700, 3300}},
          {"free_rotor", &free_rotor, {1, 499, 1500}},
          {"absorbing_bed", &absorbing_bed, {1, 499, 1500}},
          {"packed_absorbing_bed", &packed_absorbing_bed, {1, 499, 1000}},
          {"packed_spring_dashpot_bed", &packed_spring_dashpot_bed, {1, 499, 1000}}};
}

using Param = TargetCase<Case>;

std::vector<Param> params() {
  std::vector<Param> out;
  for (const Target& t : targets_of_this_build()) {
    for (Case c : cases()) {
      if (t.precision == Precision::mixed &&
          (c.name == "settling_bed" || c.name == "absorbing_bed")) {
        // The float law's trajectories part in the colliding beds (measured below): the mixed
        // mode's aggregates are compared over their first 500 steps, as the sphere beds' mixed
        // checks over a few hundred.
        c.chunks = {1, 499};
      }
      out.push_back({t, c});
    }
  }
  return out;
}

std::string target_name(const testing::TestParamInfo<Target>& target) {
  return target.param.name;
}

/// Largest distance in ulps between two doubles (0 for bitwise equal values).
std::uint64_t ulps(double a, double b) {
  if (a == b) return 0;
  std::int64_t ia = 0, ib = 0;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  if (ia < 0) ia = std::numeric_limits<std::int64_t>::min() - ia;
  if (ib < 0) ib = std::numeric_limits<std::int64_t>::min() - ib;
  return ia > ib ? static_cast<std::uint64_t>(ia - ib) : static_cast<std::uint64_t>(ib - ia);
}

class ClumpEquivalence : public testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    const std::string reason = skip_reason(GetParam().target);
    if (!reason.empty()) GTEST_SKIP() << reason;
    scene_ = GetParam().scene.make();
    BackendOptions options;
    options.threads = 1;
    reference_ = make_cpu_dem_backend(scene_, options);
    tested_ = make_target(GetParam().target, scene_);
  }

  /// Double precision: the reference's IEEE operations in its order (no FMA on either side), the
  /// same C library's sin and cos: bitwise on the emulation. On the device, sin and cos of CUDA's
  /// maths library are within 2 ulps but not always correctly rounded (CUDA C Programming Guide,
  /// "Mathematical functions", double precision), so the NO_SQUISH rotation may differ by an ulp
  /// per step, and colliding grains amplify it. The growth of a perturbation of a few ulps in the
  /// settling bed, measured on the emulation (the member loads summed in reversed order, a
  /// mutation: docs/verification/cuda.md "Clumps"): 1e-14 of the state at step 500, 7e-11 at
  /// 1870, 4e-5 at 5000 (energies 4e-9 there). Bound on the device 1e-9 per particle up to step
  /// 2000 (a factor 10 above that growth); later only the ledger, at 1e-6 of the energy scale
  /// (250 x the measured 4e-9). Not yet run on a device.
  ///
  /// Mixed precision (the float contact law; the clump kernel stays double): at the set-up and
  /// after one step the float law's few roundings per contact, bound 1e-6 per particle, for
  /// read_clumps, the ledger and the plane forces (backend_equivalence_test's bound; measured on
  /// the emulation <= 1.4e-7 per particle, 4.2e-8 read_clumps, 3.9e-9 ledger). After more steps
  /// only the ledger: measured on the emulation at step 500 of the settling bed 9.6e-7 of the
  /// energy scale, over the mesh floor's 6000 steps 3.6e-9, over the rotor's 2000 steps 0 (no
  /// contact: the clump state is double); bounds 1e-5 and 1e-7, a factor of about 10 for the
  /// device's FMA in the mixed kernels (docs/verification/cuda.md "Clumps").
  double state_bound() const {
    if (mixed()) return 1e-6;
    return GetParam().target.on_device ? 1e-9 : 1e-12;
  }
  bool mixed() const { return GetParam().target.precision == Precision::mixed; }
  bool bitwise() const { return !GetParam().target.on_device && !mixed(); }
  /// The device in double past step 2000 (trajectories part by the amplified rounding, above);
  /// mixed precision past the first step.
  bool ledger_only() const {
    if (mixed()) return tested_->step_count() > 1;
    return GetParam().target.on_device && tested_->step_count() > 2000;
  }
  double late_ledger_bound() const {
    if (!mixed()) return 1e-6;
    if (GetParam().scene.name == "settling_bed") return 1e-5;
    // The absorbing bed at step 500: measured 9.7e-8 of the energy scale on the emulation (the
    // float law's dashpot velocities and contacts; the dashpots themselves are double); bound a
    // factor of 10 above it, for the device's FMA in the mixed kernels.
    if (GetParam().scene.name == "absorbing_bed") return 1e-6;
    return 1e-7;
  }

  void compare() {
    ASSERT_EQ(tested_->step_count(), reference_->step_count());
    if (ledger_only()) {
      compare_ledger(late_ledger_bound());
      return;
    }
    const ParticleSnapshot r = reference_->read_particles();
    const ParticleSnapshot t = tested_->read_particles();
    expect_particles_close_to_reference(t, r, scene_, state_bound(), bitwise());

    // The clumps' pose and motion, component by component.
    const std::vector<Clump> cr = reference_->read_clumps();
    const std::vector<Clump> ct = tested_->read_clumps();
    ASSERT_EQ(ct.size(), cr.size());
    ASSERT_FALSE(cr.empty());
    std::uint64_t worst_ulps = 0;
    double worst_relative = 0.0;
    const auto offer = [&](double a, double b, double scale) {
      worst_ulps = std::max(worst_ulps, ulps(a, b));
      worst_relative = std::max(worst_relative, std::fabs(a - b) / scale);
    };
    double speed_scale = 0.0, spin_scale = 0.0, length_scale = 0.0;
    for (const Clump& c : cr) {
      speed_scale = std::max(speed_scale, norm(c.velocity));
      spin_scale = std::max(spin_scale, norm(c.angular_velocity));
      length_scale = std::max(length_scale, norm(c.position));
    }
    speed_scale = std::max(speed_scale, 1e-30);
    spin_scale = std::max(spin_scale, 1e-30);
    for (std::size_t c = 0; c < cr.size(); ++c) {
      EXPECT_EQ(ct[c].template_index, cr[c].template_index);
      EXPECT_EQ(ct[c].first_particle, cr[c].first_particle);
      offer(ct[c].position.x, cr[c].position.x, length_scale);
      offer(ct[c].position.y, cr[c].position.y, length_scale);
      offer(ct[c].position.z, cr[c].position.z, length_scale);
      offer(ct[c].orientation.w, cr[c].orientation.w, 1.0);
      offer(ct[c].orientation.x, cr[c].orientation.x, 1.0);
      offer(ct[c].orientation.y, cr[c].orientation.y, 1.0);
      offer(ct[c].orientation.z, cr[c].orientation.z, 1.0);
      offer(ct[c].velocity.x, cr[c].velocity.x, speed_scale);
      offer(ct[c].velocity.y, cr[c].velocity.y, speed_scale);
      offer(ct[c].velocity.z, cr[c].velocity.z, speed_scale);
      offer(ct[c].angular_velocity.x, cr[c].angular_velocity.x, spin_scale);
      offer(ct[c].angular_velocity.y, cr[c].angular_velocity.y, spin_scale);
      offer(ct[c].angular_velocity.z, cr[c].angular_velocity.z, spin_scale);
    }
    std::printf("  %-24s %.3e relative, %llu ulps (%zu clumps)\n", "read_clumps", worst_relative,
                static_cast<unsigned long long>(worst_ulps), cr.size());
    EXPECT_LE(worst_relative, state_bound()) << "read_clumps";
    if (bitwise()) {
      EXPECT_EQ(worst_ulps, 0u) << "read_clumps";
    }

    // The ledger: sums over particles, clumps and contacts in another order than the
    // reference's (blocks of the sorted order, then the clumps' blocks): a few hundred ulps of
    // the largest term, bound 1e-11 of the energy scale (as backend_rolling_test).
    compare_ledger(mixed() ? 1e-6 : 1e-11);
    expect_close_to_reference("plane forces", tested_->plane_forces(), reference_->plane_forces(),
                              mixed() ? 1e-6 : 1e-11, false);
    const ContactStatistics sr = reference_->contact_statistics();
    const ContactStatistics st = tested_->contact_statistics();
    if (!mixed()) {  // a float overlap at the contact threshold may count differently
      EXPECT_EQ(st.particle_contacts, sr.particle_contacts);
      EXPECT_EQ(st.wall_contacts, sr.wall_contacts);
      EXPECT_EQ(st.neighbour_rebuilds, sr.neighbour_rebuilds);
    }
    std::printf("  contacts %lld (reference %lld), wall contacts %lld (%lld), rebuilds %lld (%lld)\n",
                static_cast<long long>(st.particle_contacts),
                static_cast<long long>(sr.particle_contacts),
                static_cast<long long>(st.wall_contacts), static_cast<long long>(sr.wall_contacts),
                static_cast<long long>(st.neighbour_rebuilds),
                static_cast<long long>(sr.neighbour_rebuilds));
  }

  void compare_ledger(double bound) {
    const EnergyReport er = reference_->energies();
    const EnergyReport et = tested_->energies();
    const double scale = std::fabs(er.translational_kinetic) + std::fabs(er.rotational_kinetic) +
                         std::fabs(er.gravitational_potential) + std::fabs(er.normal_elastic) +
                         std::fabs(er.tangential_elastic) + std::fabs(er.rolling_elastic) +
                         std::fabs(er.dissipated()) + std::fabs(er.work_by_moving_walls);
    double worst = 0.0;
    const auto energy = [&](const char* what, double a, double b) {
      worst = std::max(worst, std::fabs(a - b) / scale);
      EXPECT_LE(std::fabs(a - b), bound * scale)
          << what << ": " << a << " vs reference " << b << " (scale " << scale << ")";
    };
    energy("translational kinetic", et.translational_kinetic, er.translational_kinetic);
    energy("rotational kinetic", et.rotational_kinetic, er.rotational_kinetic);
    energy("gravitational potential", et.gravitational_potential, er.gravitational_potential);
    energy("normal elastic", et.normal_elastic, er.normal_elastic);
    energy("tangential elastic", et.tangential_elastic, er.tangential_elastic);
    energy("rolling elastic", et.rolling_elastic, er.rolling_elastic);
    energy("normal damping work", et.normal_damping_work, er.normal_damping_work);
    energy("tangential damping work", et.tangential_damping_work, er.tangential_damping_work);
    energy("friction work", et.friction_work, er.friction_work);
    energy("rolling friction work", et.rolling_friction_work, er.rolling_friction_work);
    energy("work by moving walls", et.work_by_moving_walls, er.work_by_moving_walls);
    energy("boundary damping work", et.boundary_damping_work, er.boundary_damping_work);
    energy("boundary elastic", et.boundary_elastic, er.boundary_elastic);
    std::printf("  %-24s %.3e of the energy scale %.4e J\n", "worst energy term", worst, scale);
  }

  Scene scene_;
  std::unique_ptr<Backend> reference_;
  std::unique_ptr<Backend> tested_;
};

TEST_P(ClumpEquivalence, MatchesTheReferenceThroughTheRun) {
  compare();  // the set-up: the members' rigid placement and the forces at t = 0
  std::int64_t done = 0;
  std::int64_t max_contacts = 0;
  for (const std::int64_t steps : GetParam().scene.chunks) {
    reference_->advance(steps);
    tested_->advance(steps);
    done += steps;
    SCOPED_TRACE("after step " + std::to_string(done));
    compare();
    const ContactStatistics s = reference_->contact_statistics();
    max_contacts = std::max(max_contacts, s.particle_contacts + s.wall_contacts +
                                              static_cast<std::int64_t>(
                                                  reference_->mesh_contacts().size()));
    // The mesh contacts' records (force on the wall per contact, in the reference's order).
    if (ledger_only()) continue;
    const std::vector<MeshContactForce> mr = reference_->mesh_contacts();
    const std::vector<MeshContactForce> mt = tested_->mesh_contacts();
    ASSERT_EQ(mt.size(), mr.size());
    std::vector<Vec3> fr, ft;
    for (std::size_t q = 0; q < mr.size(); ++q) {
      fr.push_back(mr[q].force);
      ft.push_back(mt[q].force);
    }
    std::printf("  mesh contacts %zu (reference %zu)\n", mt.size(), mr.size());
    if (!fr.empty()) expect_close_to_reference("mesh contact forces", ft, fr, state_bound(), bitwise());
  }
  const ContactStatistics s = reference_->contact_statistics();
  if (GetParam().scene.name == "settling_bed") {
    // The case is meant to exercise contacts between clumps and rebuilds that re-sort them
    // (mixed: its 500 steps, measured 16 contacts and 100 rebuilds there).
    EXPECT_GT(mixed() ? max_contacts : s.particle_contacts, 10) << "the bed did not pack";
    EXPECT_GE(s.neighbour_rebuilds, 50) << "too few rebuilds";
  } else if (GetParam().scene.name == "mesh_floor") {
    // It bounced off the floor (the checkpoints may fall between its contacts): the contact
    // damping did work.
    EXPECT_GT(reference_->energies().normal_damping_work, 0.0)
        << "the clump never reached the mesh floor";
  } else if (GetParam().scene.name == "packed_absorbing_bed" ||
             GetParam().scene.name == "packed_spring_dashpot_bed") {
    const EnergyReport e = reference_->energies();
    EXPECT_GT(e.boundary_damping_work, 0.0) << "no dashpot work";
    EXPECT_GT(max_contacts, 10) << "the block is meant to stay packed";
    if (GetParam().scene.name == "packed_spring_dashpot_bed") {
      // The members' springs were stretched (their energy compared above with the ledger).
      EXPECT_GT(e.boundary_elastic, 0.0) << "no spring energy";
      std::printf("  boundary springs %.6e J (reference %.6e J)\n", tested_->energies().boundary_elastic,
                  e.boundary_elastic);
    }
  } else if (GetParam().scene.name == "absorbing_bed") {
    // The absorbing planes acted on the members: the dashpots absorbed energy and the static
    // reactions did work (the bed moves against them), and the falling layers reached the
    // bottom one.
    const EnergyReport e = reference_->energies();
    EXPECT_GT(e.boundary_damping_work, 0.0) << "no dashpot work";
    EXPECT_NE(e.work_by_moving_walls, 0.0) << "no work of the static reactions";
    // Measured on the reference: 6 contacts at step 500 (the mixed mode's last check), 17 at
    // step 2000.
    EXPECT_GT(max_contacts, mixed() ? 3 : 10) << "the layers did not meet";
  } else {
    EXPECT_EQ(max_contacts, 0) << "the rotor is meant to be torque-free";
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, ClumpEquivalence, testing::ValuesIn(params()),
                         TargetCaseName());

// ---------------------------------------------------------------------------------------------
// Restarts (docs/scene-format.md "Clumps in frames"): what `particles: - from_run` makes of a
// frame, built here from a backend's read-back directly: the particles' state and the clumps'
// records with their exact body states (Clump::body_state, read_clump_body_states).

Scene clump_restart_scene(const Scene& base, const Backend& from) {
  Scene out = base;
  const ParticleSnapshot p = from.read_particles();
  out.particles.position = p.particles.position;
  out.particles.velocity = p.particles.velocity;
  out.particles.angular_velocity = p.particles.angular_velocity;
  out.clumps.bodies = from.read_clumps();
  const std::vector<ClumpBodyState> states = from.read_clump_body_states();
  EXPECT_EQ(states.size(), out.clumps.bodies.size());
  for (std::size_t c = 0; c < states.size() && c < out.clumps.bodies.size(); ++c) {
    out.clumps.bodies[c].body_state = states[c];
  }
  return out;
}

/// The settling bed with contacts that keep no state a frame lacks (restitution 1: no damping,
/// which the set-up would evaluate with full-step velocities; friction and rolling friction 0: no
/// tangential or rolling springs), so that a restart can continue its own run bitwise.
Scene stateless_settling_bed() {
  Scene s = settling_bed();
  for (Material& m : s.materials) {
    m.restitution = 1.0;
    m.friction = 0.0;
    m.rolling_friction = 0.0;
    m.rolling_model = RollingModel::constant_torque;
  }
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(Vec3 a, Vec3 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }

/// Particles and clump body states whose bits differ between two backends.
int differing_states(const Backend& a, const Backend& b) {
  int out = 0;
  const ParticleSnapshot pa = a.read_particles(), pb = b.read_particles();
  for (std::size_t i = 0; i < pa.particles.size(); ++i) {
    out += !same_bits(pa.particles.position[i], pb.particles.position[i]) ||
           !same_bits(pa.particles.velocity[i], pb.particles.velocity[i]) ||
           !same_bits(pa.particles.angular_velocity[i], pb.particles.angular_velocity[i]);
  }
  const std::vector<ClumpBodyState> ca = a.read_clump_body_states(), cb = b.read_clump_body_states();
  EXPECT_EQ(ca.size(), cb.size());
  for (std::size_t c = 0; c < ca.size() && c < cb.size(); ++c) {
    const mbd::Quaternion& qa = ca[c].body_orientation;
    const mbd::Quaternion& qb = cb[c].body_orientation;
    out += !same_bits(ca[c].centre_of_mass, cb[c].centre_of_mass) ||
           !same_bits(ca[c].centre_velocity, cb[c].centre_velocity) ||
           !same_bits(ca[c].angular_momentum, cb[c].angular_momentum) || !same_bits(qa.w, qb.w) ||
           !same_bits(qa.x, qb.x) || !same_bits(qa.y, qb.y) || !same_bits(qa.z, qb.z);
  }
  return out;
}

class ClumpRestart : public testing::TestWithParam<Target> {
 protected:
  void SetUp() override {
    const std::string reason = skip_reason(GetParam());
    if (!reason.empty()) GTEST_SKIP() << reason;
    if (GetParam().precision == Precision::mixed) {
      // The set-up path is the same code in both modes; the float contact law's trajectories
      // are compared within bounds by ClumpEquivalence, not bitwise.
      GTEST_SKIP() << "bitwise restarts are checked in double precision";
    }
  }
};

/// The bed run N steps on the reference, restarted from its read-back on the reference and on
/// the backend under test: the same state at the set-up and after M steps, bitwise on the
/// emulation (the set-up takes the given body state on both: dem_setup::take_clump_body_state).
TEST_P(ClumpRestart, RestartMatchesTheReferenceRestart) {
  const Scene scene = settling_bed();
  BackendOptions options;
  options.threads = 1;
  const auto first = make_cpu_dem_backend(scene, options);
  first->advance(1500);
  const Scene restart = clump_restart_scene(scene, *first);
  const auto reference = make_cpu_dem_backend(restart, options);
  const auto tested = make_target(GetParam(), restart);
  EXPECT_EQ(differing_states(*first, *reference), 0) << "the reference's set-up moved the state";
  EXPECT_EQ(differing_states(*reference, *tested), 0) << "at the set-up";
  reference->advance(700);
  tested->advance(700);
  if (!GetParam().on_device) {
    EXPECT_EQ(differing_states(*reference, *tested), 0) << "after 700 steps";
  }
  EXPECT_GT(reference->contact_statistics().particle_contacts, 10) << "the bed is not packed";
}

/// On the backend under test: N + M steps against N steps, a restart from its own read-back and
/// M steps, in the stateless bed: bitwise (on the device too: the same kernels on the same
/// state; not yet run on a device). The control: the records alone (no body states) part.
TEST_P(ClumpRestart, RestartContinuesTheUninterruptedRun) {
  const Scene scene = stateless_settling_bed();
  const std::int64_t before = 1500, after = 1500;
  const auto whole = make_target(GetParam(), scene);
  whole->advance(before);
  Scene restart = clump_restart_scene(scene, *whole);
  Scene records_only = restart;
  for (Clump& c : records_only.clumps.bodies) c.body_state.reset();
  // Elastic grains bounce rather than pack: the contacts are counted every 10 steps after the
  // restart, where they must be for the test to mean anything.
  std::int64_t contacts = 0;
  for (std::int64_t k = 0; k < after / 10; ++k) {
    whole->advance(10);
    contacts += whole->contact_statistics().particle_contacts;
  }
  std::printf("  %lld particle contacts seen every 10 steps after the restart\n",
              static_cast<long long>(contacts));
  EXPECT_GT(contacts, 100) << "too few collisions after the restart";
  const auto restarted = make_target(GetParam(), restart);
  restarted->advance(after);
  EXPECT_EQ(differing_states(*whole, *restarted), 0) << "after the restart";
  const auto control = make_target(GetParam(), records_only);
  control->advance(after);
  const int parted = differing_states(*whole, *control);
  std::printf("  restarted from the records alone: %d particles and clumps differ\n", parted);
  EXPECT_GT(parted, 0) << "the control does not part: the test could not fail";
}

INSTANTIATE_TEST_SUITE_P(Targets, ClumpRestart, testing::ValuesIn(targets_of_this_build()),
                         target_name);

// ---------------------------------------------------------------------------------------------
// What is refused

class ClumpRefusal : public testing::TestWithParam<Target> {};

/// Combinations the reference refuses are refused by the CUDA backend with the same key.
TEST_P(ClumpRefusal, CombinationsTheReferenceRefusesAreRefusedWithTheKeyNamed) {
  if (const std::string reason = skip_reason(GetParam()); !reason.empty()) GTEST_SKIP() << reason;
  const auto expect_refused = [&](const Scene& s, const std::string& key) {
    BackendOptions options;
    options.threads = 1;
    EXPECT_THROW(make_cpu_dem_backend(s, options), InvalidSceneError) << key;
    try {
      make_target(GetParam(), s);
      ADD_FAILURE() << "accepted: " << key;
    } catch (const InvalidSceneError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  {
    Scene s = free_rotor();
    s.periodic_box.periodic = {true, false, false};
    s.periodic_box.lower = {-1.0, -1.0, -1.0};
    s.periodic_box.upper = {1.0, 1.0, 1.0};
    expect_refused(s, "periodic_box.periodic");
  }
  {
    Scene s = free_rotor();
    s.bonds.create_at_start = true;
    expect_refused(s, "(bonds)");
  }
  {
    Scene s = free_rotor();
    s.particles.position[1].x += 1e-4;  // member 1 away from its rigid place
    expect_refused(s, "particles.position[1]");
  }
}

/// A blow-up of a clump member names the clump, as the reference's (dem_clump_test's
/// ABlowUpNamesTheClump scene: a clump driven into a plane at 30 m/s with a step near the
/// Rayleigh step).
TEST_P(ClumpRefusal, ABlowUpNamesTheClumpAsTheReference) {
  if (const std::string reason = skip_reason(GetParam()); !reason.empty()) GTEST_SKIP() << reason;
  Scene s;
  s.materials.push_back(grain_material());
  s.time.step = 2e-4;
  s.gravity = {0.0, 0.0, -9.81};
  Plane floor;
  floor.name = "floor";
  floor.normal = {0.0, 0.0, 1.0};
  s.planes.push_back(floor);
  s.clumps.templates.push_back(bent_trimer(0.005));
  Clump c;
  c.position = {0.0, 0.0, 0.012};
  c.velocity = {0.0, 0.0, -30.0};
  append_clump(s, c, 0);
  for (const bool reference : {true, false}) {
    BackendOptions options;
    options.threads = 1;
    auto backend = reference ? make_cpu_dem_backend(s, options) : make_target(GetParam(), s);
    try {
      backend->advance(200);
      ADD_FAILURE() << "no blow-up (" << (reference ? "reference" : "tested") << ")";
    } catch (const SimulationBlowUpError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("of clumps.bodies[0]"), std::string::npos) << what;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, ClumpRefusal, testing::ValuesIn(targets_of_this_build()),
                         target_name);

}  // namespace
}  // namespace touchdown::backend_tests
