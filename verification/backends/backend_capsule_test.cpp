/// Capsule (beam) chain walls on the CUDA backend against the CPU reference
/// (docs/verification/cuda.md, "Capsule walls"), Ginkgo style: the same scene on the reference and
/// on the backend under test, the chains moved through Backend::set_capsule_motion before every
/// step exactly as the coupled solver does; the state, the forces, the energy ledger and every
/// capsule contact record (Backend::capsule_contacts) must agree within a named tolerance
/// (double: bitwise). Built twice like the other cross-checks (emulation: label cpu; device:
/// label gpu, skipped without a GPU).
///
/// Scenes: two spheres sliding and rolling on a fixed, slightly bent two-element strut across its
/// shared node; a bed pushed by a rotating V-shaped two-element chain (end contacts at its lowest,
/// shared node); the same bed with a flat triangle-mesh pad beside the chain, both pools started
/// tiny so that each is grown mid-run (the wall evaluations of the halted step redone).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "backend_compare.hpp"
#include "backend_targets.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::backend_tests {
namespace {

/// A scene and the rigid motion of its chains and meshes: translation at `velocity` and, for the
/// chains, the node angular velocity `spin` (a rotating strut; its nodes are moved by the
/// translation only, the spin enters the contact velocities and the rolling power).
struct Walls {
  Scene scene;
  Vec3 velocity{};
  Vec3 spin{};
  bool moving = false;  ///< set_capsule_motion / set_mesh_motion before every step
};

/// Two 1 mm spheres pressed by a strong gravity (50 m/s^2) onto a fixed strut of two 4 mm elements
/// (tube radius 1 mm) bent up by 0.2 mm at its far end (a shallow concave bend, 2.9 degrees): one
/// slides and spins across the shared node at 0.5 m/s (from the first element's side over both
/// sides at the bend to the second's), the other slides towards it from the second element.
/// dt = 5 us (0.13 of the Rayleigh step).
Walls make_fixed_strut() {
  BedOptions materials;
  materials.rolling_friction = 0.05;
  const Scene bed = make_bed(materials);
  Walls w;
  w.scene.materials = bed.materials;
  const int wall = static_cast<int>(w.scene.materials.size()) - 1;
  // Overlaps of 0.5 um and 1 um to start (about the static ones under this gravity).
  w.scene.particles.add({-0.3e-3, 0.0, 1.9995e-3}, 1.0e-3, 0, {0.5, 0.0, 0.0}, {0.0, 30.0, 0.0});
  const Vec3 axis = Vec3{4.0e-3, 0.0, 0.2e-3} / std::sqrt(16.0e-6 + 0.04e-6);
  const Vec3 up{-axis.z, 0.0, axis.x};  // unit, normal to the second element, upwards
  w.scene.particles.add(2.5e-3 * axis + 1.979e-3 * up, 0.98e-3, 0, -0.3 * axis, {5.0, 0.0, 2.0});
  w.scene.gravity = {0.0, 0.0, -50.0};
  w.scene.time.step = 5.0e-6;
  w.scene.time.end_time = 1.0;
  CapsuleChain strut;
  strut.name = "fixed strut";
  strut.nodes = {{-4.0e-3, 0.0, 0.0}, {0.0, 0.0, 0.0}, {4.0e-3, 0.0, 0.2e-3}};
  strut.segments = {{0, 1}, {1, 2}};
  strut.radii = {1.0e-3, 1.0e-3};
  strut.material = wall;
  w.scene.capsules.push_back(strut);
  return w;
}

/// The bed of the mesh cross-check (8 x 8 x 5 spheres of 1 mm, periodic in x and y, gravity,
/// rolling friction) with its floor but without its roof, and a shallow V-shaped chain across it:
/// two 6 mm elements of tube radius 1 mm rising 0.3 mm and 0.25 mm from the shared node, which is
/// lowest, above a sphere and 20 um into the top layer, lowered at 0.2 m/s and spinning about its
/// length at 3 rad/s.
Walls make_pushed_bed() {
  BedOptions bed;
  bed.seed = 91;
  bed.periodic[2] = false;
  bed.cells[0] = bed.cells[1] = 8;
  bed.cells[2] = 5;
  bed.gravity = {0.0, 0.0, -9.81};
  bed.rolling_friction = 0.05;
  Walls w;
  w.scene = make_bed(bed);
  std::erase_if(w.scene.planes, [](const Plane& p) { return p.name == "high z"; });
  w.velocity = {0.0, 0.0, -0.2};
  w.spin = {3.0, 0.0, 0.0};
  w.moving = true;
  const double spacing = 2.0 * bed.radius * bed.spacing_over_diameter;
  const double top = (bed.cells[2] - 0.5) * spacing + bed.radius;  // of the highest spheres
  const double x = 4.5 * spacing;  // above the sphere of lattice cell (4, 5, 4)
  const double y = 5.5 * spacing;
  const double z = top + 1.0e-3 - 2.0e-5;
  const int wall = static_cast<int>(w.scene.materials.size()) - 1;
  CapsuleChain chain;
  chain.name = "V strut";
  chain.nodes = {{x - 6.0e-3, y + 0.1e-3, z + 0.3e-3},
                 {x + 0.05e-3, y, z},
                 {x + 6.0e-3, y - 0.1e-3, z + 0.25e-3}};
  chain.segments = {{0, 1}, {1, 2}};
  chain.radii = {1.0e-3, 1.0e-3};
  chain.material = wall;
  chain.node_velocities.assign(3, w.velocity);
  chain.node_angular_velocities.assign(3, w.spin);
  w.scene.capsules.push_back(chain);
  return w;
}

/// The pushed bed with a flat pad of two triangles (12 mm x 3 mm) beside the chain, just above
/// the bed, lowered with it.
Walls make_pushed_bed_with_pad() {
  Walls w = make_pushed_bed();
  const CapsuleChain& chain = w.scene.capsules[0];
  const double z = chain.nodes[1].z - 1.0e-3 + 2.0e-5;  // the chain's lowest point, 20 um higher
  const double y = chain.nodes[1].y - 6.0e-3;
  const double x0 = chain.nodes[0].x;
  const double x1 = chain.nodes[2].x;
  TriangleMesh pad;
  pad.name = "flat pad";
  pad.material = chain.material;
  pad.vertices = {{x0, y - 1.5e-3, z}, {x1, y - 1.5e-3, z}, {x0, y + 1.5e-3, z}, {x1, y + 1.5e-3, z}};
  // Counter-clockwise seen from below (the particle side).
  pad.triangles = {{0, 2, 1}, {1, 2, 3}};
  pad.vertex_velocities.assign(pad.vertices.size(), w.velocity);
  w.scene.meshes.push_back(pad);
  return w;
}

/// The pushed bed with a second chain crossing the first at its lowest node: a branching junction
/// (three elements of tube radii 1.0, 0.8 and 1.2 mm meeting at one node, one of them listing it as
/// its end b) and a separate fourth element (0.9 mm), of the bed's own material, moving with the
/// first chain. A sphere under the crossing touches both chains (its sum runs over them in order).
Walls make_two_chains() {
  Walls w = make_pushed_bed();
  const Vec3 low = w.scene.capsules[0].nodes[1];  // the V's lowest node
  CapsuleChain junction;
  junction.name = "junction";
  const Vec3 j = low + Vec3{0.0, 0.0, -0.01e-3};  // 10 um below the V's lowest node
  junction.nodes = {j,
                    j + Vec3{0.0, 5.0e-3, 0.15e-3},
                    j + Vec3{0.0, -5.0e-3, 0.12e-3},
                    j + Vec3{-4.0e-3, 0.3e-3, 0.1e-3},
                    low + Vec3{4.0e-3, -4.0e-3, -0.01e-3},
                    low + Vec3{7.0e-3, -6.0e-3, 0.05e-3}};
  junction.segments = {{0, 1}, {2, 0}, {0, 3}, {4, 5}};
  junction.radii = {1.0e-3, 0.8e-3, 1.2e-3, 0.9e-3};
  junction.material = 0;
  junction.node_velocities.assign(junction.nodes.size(), w.velocity);
  junction.node_angular_velocities.assign(junction.nodes.size(), w.spin);
  w.scene.capsules.push_back(junction);
  return w;
}

struct Tolerance {
  double state = 1e-12;   ///< double: the reference's operations in its order (bitwise, below)
  double energy = 1e-11;  ///< sums over particles in another order (block sums): a few ulps
  double capsule_force = 1e-11;  ///< total force on each chain, a sum over contacts
  bool bitwise = false;
  bool per_particle = true;
};

Tolerance tolerance_for(const Target& target, int steps) {
  Tolerance t;
  if (target.precision == Precision::double_precision) {
    // The shared routine and the gather in the reference's order, without FMA contraction on the
    // device: the same IEEE operations, hence bitwise on both the emulation and the device.
    t.bitwise = true;
    return t;
  }
  // Mixed: float contact law of the sphere and plane contacts (the capsule and mesh contacts stay
  // double), float velocities, spins and history (2^-24 per operation and store); one step
  // measured below 3e-7 (docs/verification/cuda.md): 1e-6 leaves a factor 3.
  t.state = 1e-6;
  t.energy = 1e-6;
  t.capsule_force = 1e-6;
  if (steps > 1) {
    // Trajectories part over hundreds of steps (non-smooth contact law): aggregates only, with
    // the bounds of the mesh cross-check (the same bed and the same kind of wall).
    t.per_particle = false;
    t.energy = 1e-4;
    t.capsule_force = 2e-3;
  }
  return t;
}

std::string target_name(const testing::TestParamInfo<Target>& info) { return info.param.name; }

class CapsuleEquivalence : public testing::TestWithParam<Target> {
 protected:
  void start(const Walls& walls, const CudaTuning* tuning = nullptr) {
    walls_ = walls;
    BackendOptions serial;
    serial.threads = 1;  // deterministic for any count; CI's two cores are shared
    reference_ = make_cpu_dem_backend(walls_.scene, serial);
    Target target = GetParam();
    if (tuning != nullptr) target.tuning = *tuning;
    tested_ = make_target(target, walls_.scene);
  }

  void SetUp() override {
    const std::string reason = skip_reason(GetParam());
    if (!reason.empty()) GTEST_SKIP() << reason;
  }

  /// The coupled solver's loop: the walls' state of t_{n+1} (moving scenes), then one step.
  /// Counts the reference's contacts at an interior node of a chain (an end contact there).
  void coupled_steps(int steps) {
    for (int s = 0; s < steps; ++s) {
      if (walls_.moving) move_walls(reference_->time() + walls_.scene.time.step, true);
      reference_->advance(1);
      tested_->advance(1);
      const std::vector<CapsuleContactForce> records = reference_->capsule_contacts();
      for (std::size_t q = 0; q + 1 < records.size(); ++q) {
        if (records[q].particle == records[q + 1].particle &&
            records[q].chain != records[q + 1].chain) {
          ++on_two_chains_;
        }
      }
      for (const CapsuleContactForce& c : records) {
        if (c.chain == 1) touched_junction_[c.segment] = true;
        if (c.chain != 0) continue;
        const bool at_node = (c.segment == 0 && c.axis_parameter == 1.0) ||
                             (c.segment == 1 && c.axis_parameter == 0.0);
        if (at_node) ++node_contacts_;
        if (c.particle == 0) touched_segment_[c.segment == 0 ? 0 : 1] = true;
      }
    }
  }

  /// Both backends: every chain and mesh translated by t v from the scene's state, moving at v
  /// (and the chains spinning) when `moving`, else at rest there.
  void move_walls(double t, bool moving) {
    const Vec3 u = moving ? walls_.velocity : Vec3{};
    for (std::size_t k = 0; k < walls_.scene.capsules.size(); ++k) {
      std::vector<Vec3> positions = walls_.scene.capsules[k].nodes;
      for (Vec3& x : positions) x += t * walls_.velocity;
      const std::vector<Vec3> velocities(positions.size(), u);
      const std::vector<Vec3> spins(positions.size(), moving ? walls_.spin : Vec3{});
      reference_->set_capsule_motion(k, positions, velocities, spins);
      tested_->set_capsule_motion(k, positions, velocities, spins);
    }
    for (std::size_t k = 0; k < walls_.scene.meshes.size(); ++k) {
      std::vector<Vec3> positions = walls_.scene.meshes[k].vertices;
      for (Vec3& x : positions) x += t * walls_.velocity;
      const std::vector<Vec3> velocities(positions.size(), u);
      reference_->set_mesh_motion(k, positions, velocities);
      tested_->set_mesh_motion(k, positions, velocities);
    }
  }

  void compare(const Tolerance& tol) {
    ASSERT_EQ(tested_->step_count(), reference_->step_count());
    const auto check = [&](const char* what, const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                           double bound, bool is_sum) {
      expect_close_to_reference(what, a, b, bound, tol.bitwise && !is_sum);
    };
    const ParticleSnapshot r = reference_->read_particles();
    const ParticleSnapshot t = tested_->read_particles();
    const std::vector<CapsuleContactForce> cr = reference_->capsule_contacts();
    const std::vector<CapsuleContactForce> ct = tested_->capsule_contacts();
    std::printf("  capsule contacts %zu (reference %zu)\n", ct.size(), cr.size());
    if (tol.per_particle) {
      expect_particles_close_to_reference(t, r, walls_.scene, tol.state, tol.bitwise);
      // Every record: the same contacts in the same order, the same forces, torques and points.
      ASSERT_EQ(ct.size(), cr.size());
      std::vector<Vec3> fr, ft, mr, mt, pr, pt, qr, qt, sr, st;
      for (std::size_t q = 0; q < cr.size(); ++q) {
        ASSERT_EQ(ct[q].particle, cr[q].particle) << "record " << q;
        ASSERT_EQ(ct[q].chain, cr[q].chain) << "record " << q;
        ASSERT_EQ(ct[q].segment, cr[q].segment) << "record " << q;
        const Vec3 x = r.particles.position[static_cast<std::size_t>(cr[q].particle)];
        fr.push_back(cr[q].force);
        ft.push_back(ct[q].force);
        mr.push_back(cr[q].torque);
        mt.push_back(ct[q].torque);
        pr.push_back(cr[q].point - x);
        pt.push_back(ct[q].point - x);
        qr.push_back(cr[q].axis_point - x);
        qt.push_back(ct[q].axis_point - x);
        sr.push_back({cr[q].axis_parameter, cr[q].overlap, 0.0});
        st.push_back({ct[q].axis_parameter, ct[q].overlap, 0.0});
      }
      check("capsule contact forces", ft, fr, tol.state, false);
      check("capsule contact torques", mt, mr, tol.state, false);
      check("capsule contact points", pt, pr, tol.state, false);
      check("capsule axis points", qt, qr, tol.state, false);
      check("axis parameter, overlap", st, sr, tol.state, false);
      if (!walls_.scene.meshes.empty()) {
        const std::vector<MeshContactForce> mesh_r = reference_->mesh_contacts();
        const std::vector<MeshContactForce> mesh_t = tested_->mesh_contacts();
        ASSERT_EQ(mesh_t.size(), mesh_r.size());
        std::vector<Vec3> gr, gt;
        for (std::size_t q = 0; q < mesh_r.size(); ++q) {
          ASSERT_EQ(mesh_t[q].particle, mesh_r[q].particle) << "mesh record " << q;
          ASSERT_EQ(mesh_t[q].triangle, mesh_r[q].triangle) << "mesh record " << q;
          gr.push_back(mesh_r[q].force);
          gt.push_back(mesh_t[q].force);
        }
        std::printf("  mesh contacts %zu\n", mesh_t.size());
        check("mesh contact forces", gt, gr, tol.state, false);
      }
    }
    // What the structure receives: the total force on each chain.
    std::vector<Vec3> total_r(walls_.scene.capsules.size()), total_t(walls_.scene.capsules.size());
    for (const CapsuleContactForce& c : cr) total_r[static_cast<std::size_t>(c.chain)] += c.force;
    for (const CapsuleContactForce& c : ct) total_t[static_cast<std::size_t>(c.chain)] += c.force;
    check("total capsule forces", total_t, total_r, tol.capsule_force, true);

    const EnergyReport er = reference_->energies();
    const EnergyReport et = tested_->energies();
    const double scale = std::fabs(er.translational_kinetic) + std::fabs(er.rotational_kinetic) +
                         std::fabs(er.gravitational_potential) + std::fabs(er.normal_elastic) +
                         std::fabs(er.tangential_elastic) + std::fabs(er.dissipated()) +
                         std::fabs(er.work_by_moving_walls);
    double worst = 0.0;
    const auto energy = [&](const char* what, double a, double b) {
      worst = std::max(worst, std::fabs(a - b) / scale);
      EXPECT_LE(std::fabs(a - b), tol.energy * scale) << what << ": " << a << " vs " << b;
    };
    energy("translational kinetic", et.translational_kinetic, er.translational_kinetic);
    energy("rotational kinetic", et.rotational_kinetic, er.rotational_kinetic);
    energy("gravitational potential", et.gravitational_potential, er.gravitational_potential);
    energy("normal elastic", et.normal_elastic, er.normal_elastic);
    energy("tangential elastic", et.tangential_elastic, er.tangential_elastic);
    energy("normal damping work", et.normal_damping_work, er.normal_damping_work);
    energy("tangential damping work", et.tangential_damping_work, er.tangential_damping_work);
    energy("friction work", et.friction_work, er.friction_work);
    energy("rolling friction work", et.rolling_friction_work, er.rolling_friction_work);
    energy("work by moving walls", et.work_by_moving_walls, er.work_by_moving_walls);
    std::printf("  %-24s %.3e of the energy scale %.4e J\n", "worst energy term", worst, scale);
  }

  Walls walls_;
  std::unique_ptr<Backend> reference_;
  std::unique_ptr<Backend> tested_;
  int node_contacts_ = 0;
  bool touched_segment_[2] = {false, false};  ///< particle 0 touched element 0 / element 1
  int on_two_chains_ = 0;  ///< (step, particle) with contacts on two chains, in the reference
  bool touched_junction_[4] = {false, false, false, false};  ///< elements of chain 1 touched
};

TEST_P(CapsuleEquivalence, SpheresSlidingOnAFixedBentStrutMatchReference) {
  start(make_fixed_strut());
  compare(tolerance_for(GetParam(), 1));
  EXPECT_EQ(reference_->capsule_contacts().size(), 2u) << "both spheres start on the strut";
  coupled_steps(150);
  compare(tolerance_for(GetParam(), 150));
  coupled_steps(150);
  compare(tolerance_for(GetParam(), 300));
  EXPECT_TRUE(touched_segment_[0] && touched_segment_[1])
      << "the first sphere did not slide from one element onto the other";
  EXPECT_FALSE(reference_->capsule_contacts().empty()) << "the spheres left the strut";
  // Then 100 steps in one advance (graphs on the device).
  reference_->advance(100);
  tested_->advance(100);
  compare(tolerance_for(GetParam(), 400));
}

TEST_P(CapsuleEquivalence, InitialContactsOfThePushedBedMatchReference) {
  start(make_pushed_bed());
  compare(tolerance_for(GetParam(), 1));
}

TEST_P(CapsuleEquivalence, OneCoupledStepOfThePushedBedMatchesReference) {
  start(make_pushed_bed());
  coupled_steps(1);
  compare(tolerance_for(GetParam(), 1));
}

TEST_P(CapsuleEquivalence, ThreeHundredCoupledStepsOfThePushedBedMatchReference) {
  start(make_pushed_bed());
  coupled_steps(150);
  compare(tolerance_for(GetParam(), 300));
  coupled_steps(150);
  compare(tolerance_for(GetParam(), 300));
  EXPECT_GE(reference_->capsule_contacts().size(), 4u) << "the chain barely touches the bed";
  EXPECT_GT(node_contacts_, 0) << "no contact at the chain's shared node";
  // Then the chain stops and the bed settles under it in a longer advance (graphs on the
  // device, the capsule kernels in every step).
  move_walls(reference_->time(), false);
  reference_->advance(77);
  tested_->advance(77);
  compare(tolerance_for(GetParam(), 377));
}

TEST_P(CapsuleEquivalence, TwoCrossingChainsWithABranchingNodeMatchReference) {
  start(make_two_chains());
  compare(tolerance_for(GetParam(), 1));
  coupled_steps(1);
  compare(tolerance_for(GetParam(), 1));
  coupled_steps(149);
  compare(tolerance_for(GetParam(), 150));
  EXPECT_GT(on_two_chains_, 0) << "no sphere touched both chains at once";
  int elements = 0;
  for (bool touched : touched_junction_) elements += touched ? 1 : 0;
  std::printf("  junction elements touched %d, sphere-steps on two chains %d\n", elements,
              on_two_chains_);
  EXPECT_GE(elements, 3) << "the junction's elements were not touched";
}

TEST_P(CapsuleEquivalence, PoolsGrowWithoutChangingTheResultWithAMeshBesideTheChain) {
  // Both pools start with 2 entries and overflow at the first evaluation with more contacts:
  // each halt grows its pool and the wall evaluations of that step are redone from the
  // untouched history (a capsule overflow redoes the mesh evaluation too).
  CudaTuning small = GetParam().tuning;
  small.capsule_contact_capacity = 2;
  small.mesh_contact_capacity = 2;
  start(make_pushed_bed_with_pad(), &small);
  coupled_steps(150);
  compare(tolerance_for(GetParam(), 150));
  EXPECT_GT(tested_->capsule_contacts().size(), 2u) << "the capsule pool was not outgrown";
  EXPECT_GT(tested_->mesh_contacts().size(), 2u) << "the mesh pool was not outgrown";
}

TEST_P(CapsuleEquivalence, BadCapsuleInputIsRejectedByName) {
  start(make_fixed_strut());
  const auto message_of = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const InvalidSceneError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  // The backend's message is the reference's, word for word.
  const auto same = [&](auto&& on_reference, auto&& on_tested, const char* part) {
    const std::string r = message_of(on_reference);
    const std::string t = message_of(on_tested);
    EXPECT_EQ(t, r);
    EXPECT_NE(t.find(part), std::string::npos) << t;
  };
  same([&] { reference_->set_capsule_motion(1, {}, {}, {}); },
       [&] { tested_->set_capsule_motion(1, {}, {}, {}); }, "capsules[1] does not exist");
  same([&] { reference_->set_capsule_motion(0, {Vec3{}}, {Vec3{}}, {Vec3{}}); },
       [&] { tested_->set_capsule_motion(0, {Vec3{}}, {Vec3{}}, {Vec3{}}); }, "fixed strut");
  const std::vector<Vec3> coincide(3, Vec3{});
  same([&] { reference_->set_capsule_motion(0, coincide, coincide, coincide); },
       [&] { tested_->set_capsule_motion(0, coincide, coincide, coincide); }, "zero length");
  const auto scene_message = [&](const Scene& bad, bool on_reference) {
    return message_of([&] {
      BackendOptions serial;
      serial.threads = 1;
      std::unique_ptr<Backend> backend =
          on_reference ? make_cpu_dem_backend(bad, serial) : make_target(GetParam(), bad);
      (void)backend;
    });
  };
  Scene bad = walls_.scene;
  bad.capsules[0].segments[1][1] = 7;
  EXPECT_EQ(scene_message(bad, false), scene_message(bad, true));
  EXPECT_NE(scene_message(bad, false).find("capsules[0].segments[1] names node 7"),
            std::string::npos)
      << scene_message(bad, false);
  bad = walls_.scene;
  bad.capsules[0].radii.pop_back();
  EXPECT_EQ(scene_message(bad, false), scene_message(bad, true));
  EXPECT_NE(scene_message(bad, false).find("capsules[0].radii"), std::string::npos);
  bad = walls_.scene;
  bad.capsules[0].radii[0] = -1.0;
  EXPECT_EQ(scene_message(bad, false), scene_message(bad, true));
  bad = walls_.scene;
  bad.capsules[0].node_angular_velocities = {Vec3{}};
  EXPECT_EQ(scene_message(bad, false), scene_message(bad, true));
  EXPECT_NE(scene_message(bad, false).find("node_angular_velocities"), std::string::npos);
}

TEST_P(CapsuleEquivalence, CapsuleAlarmsStopTheRunLikeTheReference) {
  const bool exact = GetParam().precision == Precision::double_precision;
  BackendOptions serial;
  serial.threads = 1;
  const auto start_message = [&](const Scene& scene, bool on_reference) -> std::string {
    try {
      std::unique_ptr<Backend> backend =
          on_reference ? make_cpu_dem_backend(scene, serial) : make_target(GetParam(), scene);
    } catch (const InvalidSceneError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  // At the start: an overlap of 30 % of the radius (the safety fraction is 25 %).
  Walls deep = make_fixed_strut();
  deep.scene.particles.position[0].z = 1.7e-3;
  const std::string deep_message = start_message(deep.scene, false);
  EXPECT_EQ(deep_message, start_message(deep.scene, true));
  EXPECT_NE(deep_message.find("at the start: particle 0 overlaps capsules[0] (\"fixed strut\")"),
            std::string::npos)
      << deep_message;
  // At the start: a strut of 0.05 mm elements, more than 16 of them under one sphere (10 %
  // overlap: the sphere reaches 0.87 mm along the axis either way).
  Walls fine = make_fixed_strut();
  fine.scene.particles.position[0].z = 1.8e-3;
  CapsuleChain& strut = fine.scene.capsules[0];
  strut.nodes.clear();
  strut.segments.clear();
  strut.radii.clear();
  for (int v = 0; v <= 60; ++v) strut.nodes.push_back({-1.5e-3 + 0.05e-3 * v, 0.0, 0.0});
  for (int e = 0; e < 60; ++e) {
    strut.segments.push_back({e, e + 1});
    strut.radii.push_back(1.0e-3);
  }
  const std::string fine_message = start_message(fine.scene, false);
  EXPECT_EQ(fine_message, start_message(fine.scene, true));
  EXPECT_NE(fine_message.find("touches more than 16 elements of capsules[0]"), std::string::npos)
      << fine_message;
  // In the run: the strut jumps 0.35 mm up into the spheres (overlaps about 35 % of the radius).
  start(make_fixed_strut());
  coupled_steps(10);
  std::vector<Vec3> raised = walls_.scene.capsules[0].nodes;
  for (Vec3& x : raised) x.z += 0.35e-3;
  const std::vector<Vec3> rest(raised.size(), Vec3{});
  reference_->set_capsule_motion(0, raised, rest, rest);
  tested_->set_capsule_motion(0, raised, rest, rest);
  BlowUpDiagnosis expected;
  try {
    reference_->advance(1);
    FAIL() << "the reference did not stop";
  } catch (const SimulationBlowUpError& e) {
    expected = e.diagnosis();
  }
  try {
    tested_->advance(1);
    FAIL() << "the backend did not stop";
  } catch (const SimulationBlowUpError& e) {
    const BlowUpDiagnosis& d = e.diagnosis();
    std::printf("  %s\n", e.what());
    EXPECT_EQ(d.step, expected.step);
    EXPECT_EQ(d.particle, expected.particle);
    EXPECT_NE(d.what.find("overlaps capsules[0] (\"fixed strut\").segments["), std::string::npos)
        << d.what;
    if (exact) {
      EXPECT_EQ(d.what, expected.what);
      EXPECT_DOUBLE_EQ(d.contact_time_step, expected.contact_time_step);
    }
  }
  EXPECT_THROW(tested_->advance(1), Error);  // a stopped run stays stopped
}

INSTANTIATE_TEST_SUITE_P(Targets, CapsuleEquivalence, testing::ValuesIn(targets_of_this_build()),
                         target_name);

}  // namespace
}  // namespace touchdown::backend_tests
