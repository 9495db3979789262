/// The contact fabric of deposited beds (bed_fabric.hpp) and the bed generator's random placement
/// (BedPlacement::random; docs/verification/soil_calibration.md section 12): the fabric measure
/// is exact on known contact sets; the random placement starts every grain clear of the others
/// and of the walls; the lattice deposition settles into vertical columns (a sharp excess of
/// near-vertical contact normals) and the random placement does not.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "touchdown/clump_pose.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/regolith/bed_fabric.hpp"
#include "touchdown/regolith/bed_generator.hpp"

namespace touchdown::regolith {
namespace {

Material soil(double rolling_friction) {
  Material m;
  m.name = "soil";
  m.youngs_modulus = 48.8e6;  // paper, Table 1
  m.poisson_ratio = 0.3;
  m.density = 1370.0;
  m.restitution = 0.35;
  m.friction = 0.44;
  m.rolling_friction = rolling_friction;
  m.rolling_model = RollingModel::elastic_plastic;
  return m;
}

TEST(BedFabric, SimpleCubicLatticeHasOneThirdVerticalContactsAndAnIsotropicTensor) {
  // 4 x 4 x 4 spheres pressed together by 1e-9 of the radius: 3 x 48 contacts, a third along
  // each axis. F = I/3 exactly (a_c = 0), yet a third of the normals are vertical: the column
  // excess is (1/3) / (1 - cos 10 deg) = 21.9, the signature of a columnar fabric.
  Scene scene;
  const double r = 0.045, pitch = 2.0 * r * (1.0 - 1e-9);
  for (int c = 0; c < 4; ++c)
    for (int b = 0; b < 4; ++b)
      for (int a = 0; a < 4; ++a) scene.particles.add({pitch * a, pitch * b, pitch * c}, r, 0);
  const BedFabric f = measure_fabric(scene);
  EXPECT_EQ(f.contacts, 144);
  EXPECT_NEAR(f.vertical_fraction, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(f.fabric_xx, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(f.fabric_zz, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(f.fabric_xz, 0.0, 1e-15);
  EXPECT_NEAR(f.vertical_anisotropy, 0.0, 1e-14);
  EXPECT_NEAR(f.isotropic_vertical_fraction, 1.0 - std::cos(M_PI / 18.0), 1e-15);
  EXPECT_NEAR(f.column_excess, (1.0 / 3.0) / (1.0 - std::cos(M_PI / 18.0)), 1e-12);
  // Only the contacts with their midpoint in [z_from, z_to]: the vertical ones between layers 0
  // and 1 (midpoints at z = r) and the 2 x 12 lateral ones in layer 0 (z = 0).
  const BedFabric low = measure_fabric(scene, 10.0, -0.5 * r, 1.5 * r);
  EXPECT_EQ(low.contacts, 16 + 24);
  EXPECT_THROW(measure_fabric(scene, 0.0), InvalidSceneError);
  EXPECT_THROW(measure_fabric(scene, 90.0), InvalidSceneError);
}

TEST(BedFabric, ContactsInsideAClumpDoNotCount) {
  // Two overlapping dimers side by side: each has one internal (overlapping) member pair, which
  // is not a contact; the two clumps touch at two member pairs, both horizontal.
  Scene scene;
  scene.materials = {soil(0.0)};
  ClumpTemplate dimer;
  dimer.member_offsets = {{0.0, -0.5, 0.0}, {0.0, 0.5, 0.0}};
  dimer.member_radii = {1.0, 1.0};
  scene.clumps.templates.push_back(dimer);
  for (double x : {0.0, 0.0899}) {
    Clump c;
    c.scale = 0.045;
    c.position = {x, 0.0, 0.0};
    append_clump(scene, c, 0);
  }
  const BedFabric f = measure_fabric(scene);
  EXPECT_EQ(f.contacts, 2);
  EXPECT_NEAR(f.fabric_xx, 1.0, 1e-15);
  EXPECT_EQ(f.vertical_fraction, 0.0);
}

BedSpec fabric_bed(BedPlacement placement, double rolling_friction, std::uint64_t seed) {
  BedSpec spec;
  spec.particle_material = soil(rolling_friction);
  spec.wall_material = spec.particle_material;
  spec.wall_material.name = "wall";
  spec.sizes = {0.0405, 0.0495};  // the calibration's 45 mm +- 10 %
  spec.region = {{0.0, 0.0, 0.0}, {0.65, 0.65, 0.6}};
  spec.particle_count = 700;
  spec.gravity = {0.0, 0.0, -9.81};  // settles 2.5 times faster than lunar g; the fabric is the point
  spec.seed = seed;
  spec.kinetic_energy_tolerance = 1e-4;  // the triaxial calibration's (rolling beds rock)
  spec.placement = placement;
  spec.options.threads = 1;
  return spec;
}

TEST(BedPlacement, RandomPlacementStartsEveryGrainClearOfTheOthersAndTheWalls) {
  for (bool clumps : {false, true}) {
    BedSpec spec = fabric_bed(BedPlacement::random, 0.5, 7);
    double reach = 1.0;
    if (clumps) {
      ClumpTemplate dimer;
      dimer.member_offsets = {{-0.5, 0.0, 0.0}, {0.5, 0.0, 0.0}};
      dimer.member_radii = {1.0, 1.0};
      spec.clump_shape = dimer;
      reach = 1.5;
    }
    const Scene scene = deposition_scene(spec);
    // Grain centres and bounding radii (a sphere: itself; a clump: B r about its origin).
    std::vector<Vec3> centre;
    std::vector<double> bound;
    if (clumps) {
      ASSERT_EQ(scene.clumps.bodies.size(), 700u);
      for (const Clump& c : scene.clumps.bodies) {
        centre.push_back(c.position);
        bound.push_back(reach * c.scale);
      }
    } else {
      ASSERT_EQ(scene.particles.size(), 700u);
      centre = scene.particles.position;
      bound = scene.particles.radius;
    }
    const double gap = spec.placement_gap * reach * spec.sizes.max_radius;
    double top = 0.0;
    for (std::size_t i = 0; i < centre.size(); ++i) {
      // Exact by construction: the draw is kept only when these hold (round-off aside).
      EXPECT_GE(centre[i].x - bound[i], gap * (1.0 - 1e-12));
      EXPECT_LE(centre[i].x + bound[i], 0.65 - gap * (1.0 - 1e-12));
      EXPECT_GE(centre[i].y - bound[i], gap * (1.0 - 1e-12));
      EXPECT_GE(centre[i].z - bound[i], gap * (1.0 - 1e-12));
      top = std::max(top, centre[i].z);
      for (std::size_t j = 0; j < i; ++j) {
        ASSERT_GE(norm(centre[i] - centre[j]), (bound[i] + bound[j] + gap) * (1.0 - 1e-12))
            << (clumps ? "clumps " : "spheres ") << i << " and " << j;
      }
    }
    // The column fills placement_solid_fraction of the centres' reachable volume with the
    // bounding spheres: height = N B^3 v_mean / (0.25 (L - 2 B r_max - 2 gap)^2), the highest
    // centre within it and (700 draws) near its top.
    const double side = 0.65 - 2.0 * (reach * spec.sizes.max_radius + gap);
    const double height = 700.0 * reach * reach * reach * spec.sizes.mean_volume() / (0.25 * side * side);
    EXPECT_LE(top, reach * spec.sizes.max_radius + gap + height);
    EXPECT_GE(top, 0.9 * height);
  }
}

TEST(BedPlacement, BadPlacementSettingsAreRefusedWithTheKeyNamed) {
  BedSpec spec = fabric_bed(BedPlacement::random, 0.0, 1);
  spec.placement_solid_fraction = 0.4;
  try {
    (void)deposition_scene(spec);
    ADD_FAILURE() << "placement_solid_fraction 0.4 accepted";
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("placement_solid_fraction"), std::string::npos) << e.what();
  }
  spec.placement_solid_fraction = 0.25;
  spec.placement_gap = -0.1;
  EXPECT_THROW((void)deposition_scene(spec), InvalidSceneError);
  spec.placement_gap = 0.05;
  spec.region.upper.x = 0.1;  // narrower than a sphere plus the gaps
  EXPECT_THROW((void)deposition_scene(spec), InvalidSceneError);
  EXPECT_EQ(parse_bed_placement("random"), BedPlacement::random);
  EXPECT_EQ(parse_bed_placement("lattice"), BedPlacement::lattice);
  try {
    (void)parse_bed_placement("grid", "--placement");
    ADD_FAILURE() << "'grid' accepted";
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("--placement"), std::string::npos) << e.what();
  }
}

TEST(BedPlacement, LatticeDepositionBuildsColumnsAndRandomPlacementDoesNot) {
  // The triaxial calibration's deposition (triaxial_test.cpp; soil_calibration.md section 12):
  // 2000 spheres wanted, box side L = (2000 v_mean / 0.58)^(1/3), L + 3 d_max deep, lunar g, the
  // calibrated soil (elastic-plastic mu_r = 0.5) on the walls too, settled to 1e-4; the contacts
  // below the strike-off cut min(L, core_upper).
  BedSpec spec = fabric_bed(BedPlacement::lattice, 0.5, 1);
  const double side = std::cbrt(2000.0 * spec.sizes.mean_volume() / 0.58);
  spec.region = {{0.0, 0.0, 0.0}, {side, side, side + 6.0 * spec.sizes.max_radius}};
  spec.particle_count.reset();  // fill at the assumed 0.58, as the triaxial test
  spec.gravity = {0.0, 0.0, -1.63};
  BedFabric fabric[2];
  for (BedPlacement placement : {BedPlacement::lattice, BedPlacement::random}) {
    spec.placement = placement;
    const GeneratedBed bed = generate_bed(spec);
    const BedFabric f =
        measure_fabric(bed.scene, 10.0, -1e300, std::min(side, bed.statistics.core_upper));
    fabric[placement == BedPlacement::random ? 1 : 0] = f;
    std::printf("%s: %lld contacts, within 10 deg of vertical %.4f (isotropic %.4f, smooth %.4f), "
                "F_zz %.4f, a_c %.3f, column excess %.2f; porosity %.4f; settled %.2f s, %.1f s wall\n",
                to_string(placement), static_cast<long long>(f.contacts), f.vertical_fraction,
                f.isotropic_vertical_fraction, f.smooth_vertical_fraction, f.fabric_zz,
                f.vertical_anisotropy, f.column_excess, bed.statistics.porosity, bed.settling_time,
                bed.wall_seconds);
  }
  // Column excess bound 1.6. Measured with this deposition (seeds 1, 2, 3): lattice 2.66, 2.74,
  // 2.21; random 1.05, 1.13, 1.13. Its counting error: ~75 contacts expected in the cone of
  // ~3000-3600, so one standard deviation of the excess is ~0.12; 1.6 lies 4 of them above the
  // random beds and 5 below the lowest lattice bed. (Beds deposited at mu_r = 0 give 1.2-1.5 with
  // either placement, soil_calibration.md section 12: the lattice's columns roll apart there.)
  EXPECT_GT(fabric[0].column_excess, 1.6) << "the lattice's columns are no longer measured";
  EXPECT_LT(fabric[1].column_excess, 1.6) << "the random placement builds columns";
  // The smooth anisotropy a_c bound 0.5: measured lattice 0.74, 0.75, 0.58 and random 0.36,
  // 0.36, 0.37 (seeds 1-3); one standard deviation of a_c over ~3500 normals is ~0.03.
  EXPECT_GT(fabric[0].vertical_anisotropy, 0.5);
  EXPECT_LT(fabric[1].vertical_anisotropy, 0.5);
}

}  // namespace
}  // namespace touchdown::regolith
