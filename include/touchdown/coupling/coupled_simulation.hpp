#pragma once
/// \file
/// Soil (a DEM backend) and a multibody structure advanced together at the DEM time step, as the
/// paper does (docs/theory/coupling.md). One step n -> n+1:
///   1. multibody begin_step(): bodies at t_{n+1}, velocities predicted (second order);
///   2. every body mesh is placed at its body's pose, with the rigid velocity field, and handed to
///      the soil by Backend::set_mesh_motion();
///   3. soil advance(1): particles at t_{n+1}, contact forces at t_{n+1} with the meshes there;
///   4. the mesh contact forces (Backend::mesh_contacts) are summed per body into force and torque
///      about its centre of mass and set as the bodies' external loads;
///   5. multibody finish_step() with those loads.
/// Both integrators kick with (F_n + F_{n+1})/2 per step, and the body receives exactly minus what
/// the particles receive, so the total linear momentum of soil and bodies changes only by gravity
/// and the planes' reactions (to round-off). The energy of the whole closes to the integrators'
/// O(dt^2) (the two sides evaluate the power of the contact forces at slightly different
/// velocities).
///
/// The second constructor adds flexible structures on the bodies (flexible_structure.hpp: the
/// soil's forces reach their nodes by Eqs. 19-20, their displacements move the contact meshes,
/// their reactions load the bodies) and the multi-rate option (bodies and structures step once
/// per k DEM steps with the soil's impulse over the k steps). By default the structures' exchange
/// with the soil is implicit in the contacts' linearised normal law (CouplingOptions::
/// implicit_exchange). See docs/theory/coupling.md, sections 6 and 7.

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "touchdown/backend.hpp"
#include "touchdown/contact/pair_properties.hpp"
#include "touchdown/coupling/body_capsule.hpp"
#include "touchdown/coupling/body_mesh.hpp"
#include "touchdown/coupling/contact_loads.hpp"
#include "touchdown/coupling/flexible_structure.hpp"
#include "touchdown/mbd/multibody_system.hpp"
#include "touchdown/scene.hpp"

namespace touchdown::coupling {

/// Energies of the coupled system (J). The balance: soil mechanical + bodies mechanical + soil
/// dissipation + bodies' absorbed energy (buffer crush, dampers) = initial total + work of the
/// soil's moving planes (W_planes). The contact work between soil and bodies cancels in exact
/// arithmetic; what is left of it is the coupling's own error (interaction_work_mismatch).
struct CoupledEnergy {
  EnergyReport soil;
  mbd::MultibodyEnergy bodies;
  double initial_total = 0.0;
  /// Work of the body meshes on the particles (trapezoidal sum of the contact forces' power at
  /// the wall velocities the soil was given), J; the soil's work_by_moving_walls minus this is the
  /// work of its moving planes.
  double mesh_work_on_soil = 0.0;
  /// Work of the external loads on the bodies (the soil's contact forces on rigid meshes and the
  /// flexible structures' reactions), J.
  double contact_work_on_bodies = 0.0;
  /// Flexible structures (0 without): kinetic energy of the elastic motion relative to the
  /// bodies, strain energy, their sum at the start, and the work done on the elastic motion by the
  /// bodies' inertial loads and gravity (the floating frame's one-way coupling: this energy is not
  /// taken from the bodies, so the balance books it as an input like the planes' work), J.
  double structure_kinetic = 0.0;
  double structure_strain = 0.0;
  double structure_initial_mechanical = 0.0;
  double structure_frame_work = 0.0;
  double structure_damping_work = 0.0;  ///< dissipated by the structures' Rayleigh damping, J

  double structure_mechanical() const { return structure_kinetic + structure_strain; }
  double total() const {
    return soil.mechanical() + bodies.mechanical() + soil.dissipated() + bodies.buffer_crush_work +
           bodies.damping_work + structure_mechanical() + structure_damping_work;
  }
  /// Work done on the particles by the meshes plus on the bodies by the particles plus on the
  /// structures' elastic motion by the particles (their energy gain less the frame's work): 0 in
  /// exact arithmetic and continuous time; O(dt^2) here.
  double interaction_work_mismatch() const {
    return mesh_work_on_soil + contact_work_on_bodies +
           (structure_mechanical() + structure_damping_work - structure_initial_mechanical -
            structure_frame_work);
  }
  /// (total - initial - work of the moving planes - structure_frame_work) / |initial| (or / 1 J
  /// if the initial total is 0).
  double closure_error() const;
};

/// Wall time spent in each phase of CoupledSimulation::advance() since construction, measured with
/// std::chrono::steady_clock around the calls (the timing reads the clock only: no result changes).
/// The phases do not overlap; total_seconds - (their sum) is the loop's own bookkeeping (momentum
/// and work sums, the bodies' accelerations).
struct CouplingPhaseTimes {
  double soil_seconds = 0.0;       ///< Backend::advance (the DEM steps)
  /// The soil-structure exchange: Backend::set_mesh_motion (meshes placed, Hermite paths),
  /// Backend::mesh_contacts readback and the loads made from it (body resultants, nodal forces,
  /// plane forces, the meshes' power).
  double exchange_seconds = 0.0;
  double structure_seconds = 0.0;  ///< flexible structures: restart, trial step, step (solves)
  double multibody_seconds = 0.0;  ///< MultibodySystem::begin_step and finish_step
  double total_seconds = 0.0;      ///< all of advance()
  std::int64_t steps = 0;          ///< DEM steps advanced (timed)
};

/// Options of the second constructor.
struct CouplingOptions {
  /// Multi-rate: the multibody system and the flexible structures step once per this many DEM
  /// steps (k >= 1); the meshes move along cubic Hermite paths between the bodies' and structures'
  /// states at the ends of the long step, and the long step's loads deliver exactly the soil's
  /// impulse over its k DEM steps (the forces averaged over them). k = 1 is the single-rate loop.
  int multi_rate_steps = 1;
  /// Implicit soil-structure exchange for the flexible structures (docs/theory/coupling.md,
  /// section 6, "Implicit exchange"): each step's soil contacts on a structure's mesh enter its
  /// step matrix as their linearised normal Hertz law (tangent S_n = 2 E* sqrt(R* delta) and
  /// damping 2/h gamma_n, at the contact point's area coordinates), so that a light shell node
  /// pinched by a heavy sphere stays stable at the DEM step. On by default: without it the
  /// exchange is explicit and a sphere pinched against the shell runs away at normal DEM steps
  /// (coupling_pinched_sphere_test). No effect without flexible structures; off reproduces the
  /// explicit exchange bit for bit.
  bool implicit_exchange = true;
  /// Multi-rate (k > 1): the structures with a contact mesh (FlexibleStructureDescription::mesh
  /// >= 0, the lander's footpad dishes) step at the soil's DEM step inside each long step, with
  /// the k = 1 exchange (restart, trial, soil step, implicit step) at every DEM step and their
  /// body's pose interpolated along the long step (Hermite position, slerp orientation); the
  /// other structures and the multibody system keep the long step (docs/theory/coupling.md
  /// section 7, "the second loop"). Off: every structure steps at the long step and its mesh
  /// follows the rigid-elastic path (the earlier loop, bit for bit). No effect at k = 1.
  bool mesh_structures_at_soil_step = false;
  /// Struts as the soil sees them (body_capsule.hpp, docs/theory/coupling.md section 2): capsule
  /// chains carried rigidly by their bodies or following the beam nodes of a structure, appended
  /// to the soil scene's capsules (indices soil_scene.capsules.size() + k). The soil's forces on
  /// them load the bodies (force at the contact point plus the contact's couple) and, for a chain
  /// on a structure, the beam nodes (Eqs. 21-23 with end moments). Their loads are explicit (not
  /// in the implicit exchange's linearisation). None by default.
  std::vector<BodyCapsuleChain> capsules;
};

class CoupledSimulation {
 public:
  /// `soil_scene`: the particles, planes, materials and time step; its gravity acts on the bodies
  /// too (the description's is replaced). `meshes`: triangle meshes on the bodies, appended to the
  /// soil scene's meshes (their indices there are soil_scene.meshes.size() + k). The multibody step
  /// is the scene's time step. Throws InvalidSceneError for inconsistent input.
  CoupledSimulation(Scene soil_scene, const mbd::MultibodyDescription& bodies,
                    std::vector<BodyMesh> meshes, BackendKind kind = BackendKind::cpu,
                    const BackendOptions& options = {}, mbd::MultibodySettings settings = {});
  /// As above, with flexible structures on the bodies (their meshes, named by
  /// FlexibleStructureDescription::mesh, follow the structures' nodes) and the multi-rate option.
  /// The multibody and structure step is coupling.multi_rate_steps times the soil's (settings'
  /// time_step must be 0 or that). Throws InvalidSceneError for inconsistent input.
  CoupledSimulation(Scene soil_scene, const mbd::MultibodyDescription& bodies,
                    std::vector<BodyMesh> meshes, std::vector<FlexibleStructureDescription> structures,
                    CouplingOptions coupling, BackendKind kind = BackendKind::cpu,
                    const BackendOptions& options = {}, mbd::MultibodySettings settings = {});

  /// Advances by `steps` DEM steps (a multiple of multi_rate_steps(); else std::invalid_argument).
  void advance(std::int64_t steps);
  double time() const { return soil_->time(); }
  std::int64_t step_count() const { return soil_->step_count(); }

  const Backend& soil() const { return *soil_; }
  const mbd::MultibodySystem& bodies() const { return bodies_; }
  /// Scene index of body mesh k.
  std::size_t scene_mesh(std::size_t k) const { return first_mesh_ + k; }
  std::size_t mesh_count() const { return meshes_.size(); }

  /// The soil's load on each body at the last step (torque about the body's centre of mass).
  const std::vector<BodyLoad>& soil_loads() const { return loads_; }
  /// The soil's load carried by body mesh k alone (torque about its body's centre of mass).
  const BodyLoad& mesh_load(std::size_t k) const { return mesh_loads_[k]; }
  /// Capsule chains (CouplingOptions::capsules): count, scene index of chain k, the soil's load
  /// on chain k at the last step (torque about its body's centre of mass) and its contacts then.
  std::size_t capsule_count() const { return capsules_.size(); }
  std::size_t scene_capsule(std::size_t k) const { return first_capsule_ + k; }
  const BodyCapsuleChain& capsule(std::size_t k) const { return capsules_[k]; }
  const BodyLoad& capsule_load(std::size_t k) const { return capsule_loads_[k]; }
  std::size_t capsule_contact_count(std::size_t k) const;
  /// All capsule contacts of the last DEM step (empty without capsules).
  const std::vector<CapsuleContactForce>& capsule_contacts() const { return capsule_contacts_; }

  int multi_rate_steps() const { return multi_rate_; }
  std::size_t structure_count() const { return structures_.size(); }
  const FlexibleStructure& structure(std::size_t s) const { return structures_[s]; }
  /// Structure s's mean inertia reaction over the last (long) step, -(S_{n+1} - S_n)/h (torque
  /// about the body's centre): what the one-way floating frame does NOT apply to the body (a
  /// diagnostic of the neglected coupling; the body carries the soil's loads on the structure's
  /// mesh, soil_loads()).
  const BodyLoad& structure_load(std::size_t s) const { return structure_loads_[s]; }
  /// Sum of the structures' relative momenta S = sum m R d' (outside linear_momentum()), kg m/s.
  Vec3 structure_relative_momentum() const;
  /// Von Mises stress per element of structure s (FlexibleStructure::element_von_mises), Pa.
  std::vector<double> structure_von_mises(std::size_t s) const {
    return structures_[s].element_von_mises();
  }

  /// Wall time per phase of the loop since construction (soil, exchange, structures, multibody),
  /// and the DEM steps advanced: seconds per step = phase / steps.
  const CouplingPhaseTimes& phase_times() const { return phase_times_; }

  CoupledEnergy energy() const;
  /// Linear momentum of particles and bodies (whose masses include their structures'), kg m/s.
  Vec3 linear_momentum() const;
  /// Impulse of gravity and of the planes' (and any static meshes') reactions on the particles
  /// since the start (the trapezoidal sum of the velocity-Verlet kicks), N s: linear_momentum()
  /// minus the initial momentum equals it up to round-off.
  Vec3 external_impulse() const { return external_impulse_; }

 private:
  void initialise(Scene soil_scene, const mbd::MultibodyDescription& bodies, BackendKind kind,
                  const BackendOptions& options);
  void place_meshes();
  void collect_loads();
  double mesh_power() const;
  Vec3 other_wall_force() const;
  // The general loop (second constructor).
  void long_step();
  BodyPose pose(int body) const;
  void rigid_mesh_loads(std::vector<BodyLoad>& loads) const;
  void structure_node_forces(std::size_t s, std::vector<Vec3>& forces) const;
  void end_vertex_states();
  void place_meshes_at(int substep);
  /// A structure's points at DEM step `substep` of a long step (k > 1; docs/theory/coupling.md
  /// section 7): the rigid points r (velocities w) on their cubic Hermite path between the long
  /// step's start (0) and end (1), the elastic offsets x - r linear between them (the chord's
  /// velocity). Used for the structures' meshes and the capsule chains on their beam nodes.
  void rigid_elastic_path(int substep, const std::vector<Vec3>& r0, const std::vector<Vec3>& w0,
                          const std::vector<Vec3>& r1, const std::vector<Vec3>& w1,
                          const std::vector<Vec3>& x0, const std::vector<Vec3>& x1,
                          std::vector<Vec3>& positions, std::vector<Vec3>& velocities) const;
  void linearise_structure_contacts(std::size_t s);
  /// The same with the body's pose given (a structure at the soil's step: its substep pose).
  void linearise_structure_contacts(std::size_t s, const BodyPose& body_pose);
  /// The body's pose at DEM step `substep` of the long step that started in `start` (the body's
  /// state now being the long step's predicted end): cubic Hermite position and velocity, slerp
  /// orientation, linear angular velocity; the end state itself at substep = k.
  BodyPose substep_pose(const mbd::BodyState& start, int body, int substep) const;
  /// Multi-rate: the restart and trial step of the structures at the soil's step for DEM step
  /// `substep`, their meshes placed at the trial; `poses` receives every body's substep pose.
  void step_structures_at_soil_step_begin(int substep, const std::vector<mbd::BodyState>& start_states,
                                          const std::vector<Vec3>& acceleration,
                                          const std::vector<Vec3>& angular_acceleration,
                                          const std::vector<std::vector<Vec3>>& start_forces,
                                          std::vector<BodyPose>& poses,
                                          const std::vector<BodyPose>& last_poses);
  double given_mesh_power(bool rigid_field) const;
  // Capsule chains (capsule parts of the loop, coupled_capsules.cpp).
  void validate_capsules(const Scene& soil_scene) const;
  CapsuleNodeStates capsule_states_now(std::size_t k) const;
  CapsuleNodeStates capsule_states_end(std::size_t k) const;
  CapsuleNodeStates capsule_rigid_states(std::size_t k) const;
  void start_capsule_states();
  void place_capsules_at(int substep);
  void read_capsule_contacts();
  /// Adds the capsules' loads to `loads` (per body); per chain into `per_chain` if given.
  void add_capsule_body_loads(std::vector<BodyLoad>& loads, std::vector<BodyLoad>* per_chain) const;
  void add_capsule_node_loads(std::size_t s, std::vector<Vec3>& loads) const;
  double given_capsule_power() const;

  std::unique_ptr<Backend> soil_;
  mbd::MultibodySystem bodies_;
  std::vector<BodyMesh> meshes_;
  std::size_t first_mesh_ = 0;
  std::vector<double> particle_mass_;
  double total_mass_ = 0.0;
  Vec3 gravity_;
  std::vector<BodyLoad> loads_;
  std::vector<BodyLoad> mesh_loads_;
  Vec3 wall_force_;  ///< force of the planes and static meshes on the particles, last step
  Vec3 external_impulse_;
  std::vector<MeshContactForce> contacts_;  ///< of the last step
  double mesh_power_ = 0.0;  ///< power of the meshes on the particles at the last step, W
  double mesh_work_ = 0.0;
  double initial_total_ = 0.0;
  double structure_initial_ = 0.0;
  double dt_ = 0.0;
  // Flexible structures and the multi-rate loop.
  bool general_loop_ = false;
  int multi_rate_ = 1;
  std::vector<FlexibleStructure> structures_;
  std::vector<int> structure_of_mesh_;  // -1: a rigid mesh
  /// Per structure: steps at the DEM step inside the long step (mesh_structures_at_soil_step).
  std::vector<bool> at_soil_step_;
  /// The indices of those structures, in order (the parallel loops' lists).
  std::vector<std::size_t> soil_step_structures_;
  /// Per structure: the soil never touches it (no mesh, no capsule chain follows it: the cabin
  /// skin). Its long step needs nothing of the DEM steps and runs beside them (long_step()).
  std::vector<bool> soil_free_;
  /// The indices of those structures, in order.
  std::vector<std::size_t> soil_free_structures_;
  /// Per mesh of such a structure: its vertices where the soil last met them (the trial's).
  std::vector<std::vector<Vec3>> soil_step_vertices_;
  std::vector<BodyLoad> structure_loads_;
  std::vector<std::vector<Vec3>> start_positions_, start_velocities_;  // per mesh, long step start
  std::vector<std::vector<Vec3>> end_positions_, end_velocities_;      // per mesh, long step end
  std::vector<std::vector<Vec3>> given_velocities_;                    // per mesh, last given
  // Per structure mesh: the vertices' rigid points (the body's pose, no elastic displacement) and
  // their rigid-field velocities at the long step's start and end.
  std::vector<std::vector<Vec3>> start_rigid_positions_, start_rigid_velocities_;
  std::vector<std::vector<Vec3>> end_rigid_positions_, end_rigid_velocities_;
  std::vector<std::vector<Vec3>> predicted_nodes_, predicted_node_velocities_;  // per structure
  std::vector<Vec3> body_acceleration_, body_angular_acceleration_;  // last long step's mean
  bool implicit_exchange_ = false;
  std::vector<double> particle_radius_;
  std::vector<int> particle_material_;
  std::vector<PairProperties> pair_table_;  // materials x materials
  std::size_t material_count_ = 0;
  /// OpenMP threads for the structures' solves (BackendOptions::threads; 0 = all): the
  /// structures are independent within each phase, so any count gives the same bits.
  int structure_threads_ = 0;
  // Wall time per phase (phase_times()).
  using Clock = std::chrono::steady_clock;
  CouplingPhaseTimes phase_times_;
  /// Adds the time since `mark` to `phase` and moves `mark` to now.
  static void lap(Clock::time_point& mark, double& phase) {
    const Clock::time_point now = Clock::now();
    phase += std::chrono::duration<double>(now - mark).count();
    mark = now;
  }
  // Capsule chains.
  std::vector<BodyCapsuleChain> capsules_;
  std::size_t first_capsule_ = 0;
  std::vector<CapsuleContactForce> capsule_contacts_;  ///< of the last step
  std::vector<BodyLoad> capsule_loads_;
  std::vector<CapsuleNodeStates> capsule_start_, capsule_end_, capsule_given_;
  /// Per chain on a structure at k > 1: its nodes' rigid points and rigid-field velocities at the
  /// long step's start and end (angular velocities unused), for rigid_elastic_path.
  std::vector<CapsuleNodeStates> capsule_start_rigid_, capsule_end_rigid_;
  // Scratch.
  std::vector<Vec3> positions_, velocities_;
};

}  // namespace touchdown::coupling
