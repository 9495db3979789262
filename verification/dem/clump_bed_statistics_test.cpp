/// Bed statistics of clump beds (regolith::measure_bed with Scene::clumps; docs/verification/
/// soil_calibration.md section 11.1): a clump is one grain whose solid is the union of its
/// members and whose members' overlaps are not contacts. Known answers: a lattice of dimers
/// whose union volume is the closed-form two-sphere union, in a core window that holds a whole
/// number of lattice periods, with contacts only between neighbouring dimers; the count that
/// treated members as spheres is shown wrong on the same bed; the slab integration of a clump cut
/// by the window against symmetry and the one-sphere case.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "touchdown/clump_pose.hpp"
#include "touchdown/regolith/bed_generator.hpp"
#include "touchdown/regolith/bed_statistics.hpp"

namespace touchdown::regolith {
namespace {

constexpr double kRadius = 0.01;               // member radius, m
constexpr double kSeparation = 1.0 * kRadius;  // centre distance of a dimer's members
constexpr double kDensity = 2000.0;

/// The union of two spheres of radius r whose centres are d < 2 r apart: twice the sphere less
/// the lens pi (4 r + d) (2 r - d)^2 / 12.
double dimer_union_volume(double r, double d) {
  return 2.0 * (4.0 / 3.0) * M_PI * r * r * r -
         M_PI * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
}

Material grain() {
  Material m;
  m.name = "grain";
  m.density = kDensity;
  m.youngs_modulus = 1e7;
  m.poisson_ratio = 0.3;
  m.restitution = 0.5;
  m.friction = 0.5;
  return m;
}

struct DimerLattice {
  Scene scene;
  int nx = 3, ny = 4, layers = 6;
  double pitch_x = 0.0, pitch_y = 0.0, pitch_z = 0.0;
};

/// Horizontal dimers (axis along x) on a rectangular lattice: along x they are apart, along y
/// neighbours' members overlap by 1e-3 r (two contacts per neighbouring pair), along z apart.
/// The z pitch 2.8 r makes the core window [4 r, top - 4 r] exactly (layers - 3) periods long:
/// centres at (k + 1/2) 2.8 r, top (layers - 1/2) 2.8 r + r, so the window length is
/// (layers - 1/2) 2.8 r - 7 r = (layers - 3) 2.8 r, and the solid in it is the lattice average.
DimerLattice dimer_lattice() {
  DimerLattice l;
  l.pitch_x = kSeparation + 2.0 * kRadius + 0.5 * kRadius;
  l.pitch_y = 2.0 * kRadius * (1.0 - 0.5e-3);
  l.pitch_z = 2.8 * kRadius;
  Scene& s = l.scene;
  s.materials.push_back(grain());
  ClumpTemplate dimer;
  dimer.name = "dimer";
  dimer.member_offsets = {{-0.5 * kSeparation, 0.0, 0.0}, {0.5 * kSeparation, 0.0, 0.0}};
  dimer.member_radii = {kRadius, kRadius};
  s.clumps.templates.push_back(dimer);
  for (int k = 0; k < l.layers; ++k) {
    for (int j = 0; j < l.ny; ++j) {
      for (int i = 0; i < l.nx; ++i) {
        Clump c;
        c.position = {(i + 0.5) * l.pitch_x, (j + 0.5) * l.pitch_y, (k + 0.5) * l.pitch_z};
        append_clump(s, c, 0);
      }
    }
  }
  return l;
}

TEST(ClumpBedStatistics, ADimerLatticeHasTheClosedFormPorosityAndNeighbourContacts) {
  const DimerLattice l = dimer_lattice();
  const Scene& s = l.scene;
  const BedFrame frame{0.0, l.nx * l.pitch_x * l.ny * l.pitch_y};
  const BedStatistics b = measure_bed(s.particles, s.materials, frame, s.clumps);
  const double v_union = dimer_union_volume(kRadius, kSeparation);
  const double grains = static_cast<double>(l.nx * l.ny * l.layers);
  const double phi = l.nx * l.ny * v_union / (frame.lateral_area * l.pitch_z);
  std::printf("union %.10e m^3 (closed form %.10e), porosity %.10f (closed form %.10f)\n",
              b.solid_volume / grains, v_union, b.porosity, 1.0 - phi);
  EXPECT_EQ(b.grain_count, l.nx * l.ny * l.layers);
  EXPECT_EQ(b.particle_count, 2 * b.grain_count);
  // The union volume is clump_mass_properties' (400 columns: the overlap's midpoint rule across
  // the columns; measured 1.7e-6 relative for this dimer), bound 1e-5.
  EXPECT_NEAR(b.solid_volume / grains, v_union, 1e-5 * v_union);
  EXPECT_NEAR(b.mass, kDensity * grains * v_union, 1e-5 * kDensity * grains * v_union);
  // The window holds three whole periods: the core solid fraction is the lattice's. The layer the
  // window's lower edge cuts goes through union_slice_volume (its own midpoint rule, measured
  // below), the others are whole unions (measured 2.0e-6 of phi, mostly the union's 1.7e-6):
  // bound 1e-5 of phi.
  EXPECT_NEAR(1.0 - b.porosity, phi, 1e-5 * phi);
  EXPECT_NEAR(b.bed_height, l.layers * l.pitch_z, 1e-5 * l.layers * l.pitch_z);
  // Contacts: two per pair of neighbours along y (both members), none along x or z, none inside
  // a clump: nx (ny - 1) layers pairs; exact counts.
  const std::int64_t contacts = 2LL * l.nx * (l.ny - 1) * l.layers;
  EXPECT_EQ(b.contacts, contacts);
  EXPECT_DOUBLE_EQ(b.coordination_number, 2.0 * static_cast<double>(contacts) / grains);
  // Every grain has a neighbour along y (two contacts): no rattlers.
  EXPECT_EQ(b.rattler_fraction, 0.0);
  // The core grains (centres in the window: layers 2 .. 4) have the same per-row count.
  EXPECT_DOUBLE_EQ(b.core_coordination_number, 2.0 * 2.0 * (l.ny - 1) / l.ny);
}

TEST(ClumpBedStatistics, TheSphereCountOfTheSameBedIsWrong) {
  // What measure_bed gave clump beds before (members as spheres): every lens counted twice as
  // solid and every member pair as a contact. Its numbers are the closed forms of that error,
  // which the clump count above does not have.
  const DimerLattice l = dimer_lattice();
  const Scene& s = l.scene;
  const BedFrame frame{0.0, l.nx * l.pitch_x * l.ny * l.pitch_y};
  const BedStatistics spheres = measure_bed(s.particles, s.materials, frame);
  const BedStatistics clumps = measure_bed(s.particles, s.materials, frame, s.clumps);
  const double v_sphere = (4.0 / 3.0) * M_PI * kRadius * kRadius * kRadius;
  const double phi_spheres = l.nx * l.ny * 2.0 * v_sphere / (frame.lateral_area * l.pitch_z);
  const double v_union = dimer_union_volume(kRadius, kSeparation);
  std::printf(
      "solid fraction: as spheres %.6f, as clumps %.6f (lens share %.4f); coordination "
      "%.4f vs %.4f\n",
      1.0 - spheres.porosity, 1.0 - clumps.porosity, 1.0 - v_union / (2.0 * v_sphere),
      spheres.coordination_number, clumps.coordination_number);
  // The sphere count's solid fraction is the double-counting one (the same window, exact sphere
  // slices: to rounding, 1e-12).
  EXPECT_NEAR(1.0 - spheres.porosity, phi_spheres, 1e-12);
  // It overstates the solid by the lens: both are lattice averages, so their ratio is
  // 2 V_s / V_union = 1.185 here, to the union integration's error (bound 1e-5 as above).
  const double lens_ratio = 2.0 * v_sphere / v_union;
  EXPECT_NEAR((1.0 - spheres.porosity) / (1.0 - clumps.porosity), lens_ratio, 1e-5 * lens_ratio);
  EXPECT_GT(lens_ratio, 1.18);
  // Its contacts hold the one member pair per clump; per sphere, not per grain.
  const std::int64_t grains = l.nx * l.ny * l.layers;
  EXPECT_EQ(spheres.contacts, clumps.contacts + grains);
  EXPECT_DOUBLE_EQ(
      spheres.coordination_number,
      2.0 * static_cast<double>(clumps.contacts + grains) / (2.0 * static_cast<double>(grains)));
}

TEST(ClumpBedStatistics, UnionSliceVolumeMatchesSymmetryAndTheSphere) {
  const double r = kRadius, d = kSeparation;
  const double v_union = dimer_union_volume(r, d);
  const double inf = 1.0;  // far beyond the clump (m)
  for (double tilt : {0.0, 0.3, 0.7, 1.2, M_PI / 2.0}) {
    const Vec3 axis{std::cos(tilt), 0.0, std::sin(tilt)};
    const Vec3 centre{0.1, 0.2, 0.3};
    const std::vector<Vec3> centres{centre - 0.5 * d * axis, centre + 0.5 * d * axis};
    const std::vector<double> radii{r, r};
    const double whole = union_slice_volume(centres, radii, -inf, inf, 400);
    // The dimer is point-symmetric about its centre: the plane through it halves the union.
    const double upper = union_slice_volume(centres, radii, centre.z, inf, 400);
    const double lower = union_slice_volume(centres, radii, -inf, centre.z, 400);
    std::printf("tilt %.2f: whole %.3e relative off, upper half %.3e, lower + upper - whole %.1e\n",
                tilt, whole / v_union - 1.0, upper / (0.5 * v_union) - 1.0,
                (upper + lower - whole) / v_union);
    // Midpoint rule across 400 columns on the lens's footprint: its error falls as the columns'
    // size to the power 1.5 at the footprint's edge (a disk: the cut cells' share); measured
    // at most 4.2e-6 of the union over the five tilts, bound 2e-5.
    EXPECT_NEAR(whole, v_union, 2e-5 * v_union) << tilt;
    EXPECT_NEAR(upper, 0.5 * v_union, 2e-5 * v_union) << tilt;
    // The same columns split between two slabs: additive to rounding.
    EXPECT_NEAR(upper + lower, whole, 1e-12 * v_union) << tilt;
  }
  // One sphere, or spheres that overlap nothing: the exact slices.
  const std::vector<Vec3> one{{0.0, 0.0, 0.0}};
  EXPECT_EQ(union_slice_volume(one, {r}, -0.3 * r, 0.5 * r, 400),
            sphere_slice_volume(0.0, r, -0.3 * r, 0.5 * r));
  const std::vector<Vec3> apart{{0.0, 0.0, 0.0}, {3.0 * r, 0.0, 0.0}};
  EXPECT_EQ(union_slice_volume(apart, {r, r}, -0.3 * r, 0.5 * r, 400),
            2.0 * sphere_slice_volume(0.0, r, -0.3 * r, 0.5 * r));
}

TEST(ClumpBedStatistics, AGeneratedDimerBedIsMeasuredByGrains) {
  // A deposited bed of 150 aspect-1.5 dimers (dem_clump_bed_test's, seed 3): its statistics count
  // grains. The sphere count of the same bed is printed beside it (docs/verification/
  // soil_calibration.md section 11.1). Checks with known answers on a disordered bed: the solid
  // volume is the sum of the unions; the sphere count's contacts are the grains' plus exactly one
  // member pair per dimer (each dimer's members overlap, and two members of one clump are never
  // counted by the grain count); its solid fraction is the grains' times at most the lens ratio.
  BedSpec spec;
  Material m = grain();
  m.youngs_modulus = 48.8e6;
  m.density = 1370.0;
  m.restitution = 0.35;
  m.friction = 0.44;
  spec.particle_material = m;
  spec.wall_material = m;
  spec.wall_material.name = "wall";
  spec.sizes = {0.0405, 0.0495};
  ClumpTemplate dimer;
  dimer.name = "dimer 1.5";
  dimer.member_offsets = {{-0.5, 0.0, 0.0}, {0.5, 0.0, 0.0}};
  dimer.member_radii = {1.0, 1.0};
  spec.clump_shape = dimer;
  spec.region = {{0.0, 0.0, 0.0}, {0.4, 0.4, 1.2}};
  spec.particle_count = 150;
  spec.seed = 3;
  spec.kinetic_energy_tolerance = 1e-5;
  spec.options.threads = 1;
  const GeneratedBed bed = generate_bed(spec);
  const Scene& s = bed.scene;
  const BedFrame frame{0.0, 0.4 * 0.4};
  const BedStatistics grains = bed.statistics;  // the generator measures by grains
  const BedStatistics spheres = measure_bed(s.particles, s.materials, frame);
  std::printf(
      "150 dimers: porosity %.4f by grains, %.4f as spheres; coordination %.3f per grain "
      "(core %.3f), %.3f per sphere; rattlers %.3f vs %.3f; contacts %lld vs %lld\n",
      grains.porosity, spheres.porosity, grains.coordination_number,
      grains.core_coordination_number, spheres.coordination_number, grains.rattler_fraction,
      spheres.rattler_fraction, static_cast<long long>(grains.contacts),
      static_cast<long long>(spheres.contacts));
  EXPECT_EQ(grains.grain_count, 150);
  double unions = 0.0;
  const double v_unit = dimer_union_volume(1.0, 1.0);
  for (const Clump& c : s.clumps.bodies) unions += v_unit * c.scale * c.scale * c.scale;
  EXPECT_NEAR(grains.solid_volume, unions, 1e-5 * unions);  // the union integration's 1.7e-6
  EXPECT_EQ(spheres.contacts, grains.contacts + 150);
  const double lens_ratio = 2.0 * (4.0 / 3.0) * M_PI / v_unit;  // 2 V_s / V_union = 1.186
  EXPECT_GT(grains.porosity, spheres.porosity);
  EXPECT_LE((1.0 - spheres.porosity) / (1.0 - grains.porosity), lens_ratio * (1.0 + 1e-5));
}

TEST(ClumpBedStatistics, WithoutClumpsTheNumbersAreTheSpheresOnes) {
  // measure_bed with an empty clump set is the sphere measure, bit for bit.
  const DimerLattice l = dimer_lattice();
  const Scene& s = l.scene;
  const BedFrame frame{0.0, l.nx * l.pitch_x * l.ny * l.pitch_y};
  const BedStatistics a = measure_bed(s.particles, s.materials, frame);
  const BedStatistics b = measure_bed(s.particles, s.materials, frame, ClumpSet{});
  EXPECT_EQ(a.porosity, b.porosity);
  EXPECT_EQ(a.solid_volume, b.solid_volume);
  EXPECT_EQ(a.coordination_number, b.coordination_number);
  EXPECT_EQ(a.grain_count, a.particle_count);
}

}  // namespace
}  // namespace touchdown::regolith
