#pragma once
/// \file
/// The plain-data scene description shared by every backend.
///
/// A scene is what a user can simulate: materials, particles, walls, a periodic box, gravity and
/// the time-stepping settings, all in SI units. Scene files (io/), the C++ API and tests build the
/// same structures; no solver ever reads a file. Everything here is a value type with no behaviour
/// beyond trivial helpers, so that a scene can be copied to several backends and compared.
///
/// Later parts of the project (bonds, boundaries, structures, bodies, joints) add their own plain
/// structures next to these and a member to Scene.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "touchdown/bonds.hpp"
#include "touchdown/contact_history.hpp"
#include "touchdown/core/vec3.hpp"
#include "touchdown/mbd/multibody_description.hpp"

namespace touchdown {

/// How the normal force behaves while a damped contact separates.
///
/// The Hertz spring force is always repulsive; the viscous term opposes the normal velocity and can
/// make the total normal force attractive during separation.
enum class NormalForceModel {
  /// The total normal force may become tensile until the overlap returns to zero. With the
  /// EDEM/LIGGGHTS damping coefficient this reproduces the input restitution (see
  /// docs/theory/dem.md for the measured accuracy). LIGGGHTS default (limitForce off).
  tension_allowed,
  /// The total normal force is clipped at zero (no attraction). Physically cleaner, but the
  /// realised restitution is higher than the input at low restitution (recorded in
  /// docs/verification.md).
  clipped_at_zero,
};

/// The rolling-resistance law of a material (docs/theory/dem.md, "Rolling resistance").
enum class RollingModel {
  /// Constant directional torque -mu_r R* f_n w_roll/|w_roll| (Ai et al. 2011 type A); no rest
  /// state. The default.
  constant_torque,
  /// Elastic-plastic spring (Ai et al. 2011 type C, LIGGGHTS epsd2 without viscous part): a
  /// stored rolling torque per contact with stiffness 2.25 S_n mu_r^2 R*^2, capped at mu_r R* f_n.
  /// A pair uses it when either of its materials selects it. Sphere-sphere and sphere-plane
  /// contacts (CPU reference and CUDA backend); mesh and capsule pairs with mu_r > 0 are refused.
  elastic_plastic,
};

/// One particle or wall material. Contact properties of a pair follow from the two materials
/// (effective moduli; friction and restitution are taken as the mean of the two unless a
/// MaterialPairOverride names the pair).
struct Material {
  std::string name;
  double youngs_modulus = 0.0;  ///< Pa
  double poisson_ratio = 0.0;   ///< dimensionless, in (-1, 0.5)
  double density = 0.0;         ///< kg/m^3 (particles only; ignored for walls)
  double restitution = 1.0;     ///< coefficient of normal restitution, in (0, 1]
  double friction = 0.0;        ///< Coulomb sliding friction coefficient, >= 0
  /// Rolling friction coefficient mu_r (law: rolling_model), >= 0; 0 switches it off.
  /// Not in the paper; off by default.
  double rolling_friction = 0.0;
  RollingModel rolling_model = RollingModel::constant_torque;
  NormalForceModel normal_force_model = NormalForceModel::tension_allowed;
};

/// Pairwise overrides of friction and restitution between two materials (by index into
/// Scene::materials). Unset members keep the value derived from the two materials.
struct MaterialPairOverride {
  int material_a = 0;
  int material_b = 0;
  std::optional<double> friction;
  std::optional<double> restitution;
  std::optional<double> rolling_friction;
};

/// Particles as structure of arrays: element k of every array describes particle k, and k is the
/// particle's identity for output and diagnostics.
struct ParticleArrays {
  std::vector<Vec3> position;          ///< m
  std::vector<Vec3> velocity;          ///< m/s
  std::vector<Vec3> angular_velocity;  ///< rad/s
  std::vector<double> radius;          ///< m
  std::vector<std::int32_t> material;  ///< index into Scene::materials

  std::size_t size() const { return radius.size(); }

  void add(Vec3 x, double r, std::int32_t material_index, Vec3 v = {}, Vec3 w = {}) {
    position.push_back(x);
    velocity.push_back(v);
    angular_velocity.push_back(w);
    radius.push_back(r);
    material.push_back(material_index);
  }
};

/// An infinite rigid plane; particles live on the side the normal points to. A plane may translate
/// at a constant velocity (compression tests, moving floors).
struct Plane {
  std::string name;
  Vec3 point;          ///< any point on the plane, m
  Vec3 normal;         ///< unit normal pointing into the particle region
  int material = 0;    ///< index into Scene::materials
  Vec3 velocity;       ///< m/s, constant translation
};

/// Periodic boundaries: along each axis marked periodic, the box [lower, upper) repeats.
struct PeriodicBox {
  std::array<bool, 3> periodic{false, false, false};
  Vec3 lower;
  Vec3 upper;

  bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
};

/// Neighbour-search settings. The list is rebuilt automatically when any particle has moved more
/// than half the skin since the last build.
struct NeighbourSettings {
  /// Verlet skin distance, m. When unset, 0.1 times the largest particle diameter.
  std::optional<double> skin;
  /// If > 0, also rebuild every this many steps regardless of motion (benchmarks).
  std::int64_t forced_rebuild_interval = 0;
};

/// What counts as a blown-up step.
struct SafetySettings {
  /// A contact overlap larger than this fraction of the smaller radius stops the run.
  double max_overlap_fraction = 0.25;
};

struct TimeSettings {
  double step = 0.0;      ///< s, fixed time step
  double end_time = 0.0;  ///< s
};

/// A wall made of triangles (a footpad dish, the surface of a structure), for the soil-structure
/// coupling (docs/theory/coupling.md). The scene gives its initial vertex positions; a coupled
/// solver moves the vertices every step through Backend::set_mesh_motion() and reads the contact
/// forces back with Backend::mesh_contacts(). Particles touch the faces, edges and vertices; each
/// touching feature counts once (include/touchdown/contact/sphere_triangle.hpp).
struct TriangleMesh {
  std::string name;
  std::vector<Vec3> vertices;  ///< initial positions, m
  /// Vertex numbers of each triangle; counter-clockwise seen from the side the particles are on
  /// (that orientation is only used when a particle centre lies exactly on a triangle).
  std::vector<std::array<std::int32_t, 3>> triangles;
  int material = 0;  ///< index into Scene::materials
  /// Initial vertex velocities, m/s (for the contact forces at t = 0); empty: at rest.
  std::vector<Vec3> vertex_velocities;
};

/// Struts as the soil sees them (docs/theory/coupling.md section 2): a chain of beam elements,
/// each the capsule of its segment between two nodes swept by the tube's outer radius. The scene
/// gives the initial node positions; a coupled solver moves the nodes every step through
/// Backend::set_capsule_motion() and reads the contact forces back with
/// Backend::capsule_contacts(). A point touched by two elements of one chain (at a shared node)
/// counts once (is_genuine_polyline_contact in include/touchdown/contact/sphere_capsule.hpp).
struct CapsuleChain {
  std::string name;
  std::vector<Vec3> nodes;  ///< initial node positions, m
  /// Node numbers (a, b) of each element; elements sharing a node are neighbours along the strut.
  std::vector<std::array<std::int32_t, 2>> segments;
  std::vector<double> radii;  ///< outer radius of each element's tube, m (one per segment)
  int material = 0;           ///< index into Scene::materials
  /// Initial node velocities (m/s) and angular velocities (rad/s); empty: at rest.
  std::vector<Vec3> node_velocities;
  std::vector<Vec3> node_angular_velocities;
};

/// The shape of a rigid multi-sphere clump (docs/theory/dem.md, "Clumps"): member spheres, which
/// may overlap, in the template's own frame. The mass, centre of mass and inertia tensor are
/// those of the union of the members at the members' material density.
struct ClumpTemplate {
  std::string name;
  std::vector<Vec3> member_offsets;  ///< member centres in the template frame, m
  std::vector<double> member_radii;  ///< m
};

/// One rigid clump. Its members are the consecutive particles first_particle,
/// first_particle + 1, ... (one per template member, in template order, all of one material),
/// with radius scale * member_radii[k] and centre position + R(orientation) scale *
/// member_offsets[k]; their velocities and spins follow the rigid motion. Pairs within one clump
/// never interact. include/touchdown/clump_pose.hpp appends a clump and its members consistently.
/// A clump's state as the integrators hold it (docs/theory/dem.md, "Clumps"): the centre of mass,
/// the principal (body) frame, the centre's velocity and the angular momentum. A pose given as a
/// Clump record (template origin and frame) goes through the principal axes and the inertia on
/// its way in, which rounds; a restart that must continue bitwise gives this state too
/// (Backend::read_clump_body_states, the run files' clumps group).
struct ClumpBodyState {
  Vec3 centre_of_mass;              ///< m
  mbd::Quaternion body_orientation; ///< principal (body) frame -> space, unit
  Vec3 centre_velocity;             ///< m/s
  Vec3 angular_momentum;            ///< about the centre of mass, space frame, kg m^2/s
};

struct Clump {
  int template_index = 0;
  std::int64_t first_particle = 0;
  double scale = 1.0;        ///< lengths of the template times this
  Vec3 position;             ///< where the template's origin is, m
  mbd::Quaternion orientation;  ///< template frame -> space (unit quaternion, mbd's type)
  Vec3 velocity;             ///< of the template's origin, m/s
  Vec3 angular_velocity;     ///< space frame, rad/s
  /// The integrators' exact state, when given (a restart): the backends take it instead of
  /// deriving it from the pose and motion above, which it must agree with to rounding (refused
  /// otherwise, naming clumps.bodies[c].body_state). None: derived from the record.
  std::optional<ClumpBodyState> body_state;
};

struct ClumpSet {
  std::vector<ClumpTemplate> templates;
  std::vector<Clump> bodies;
  /// Grid columns across the larger lateral extent of a template for the integration of the
  /// union's mass properties (docs/theory/dem.md, "Clumps").
  int integration_columns = 400;

  bool empty() const { return bodies.empty(); }
};

struct Scene {
  std::vector<Material> materials;
  std::vector<MaterialPairOverride> pair_overrides;
  ParticleArrays particles;
  std::vector<Plane> planes;
  PeriodicBox periodic_box;
  Vec3 gravity;  ///< m/s^2
  TimeSettings time;
  NeighbourSettings neighbours;
  SafetySettings safety;
  /// Parallel bonds between particles (none by default; bonds.hpp, docs/theory/bonds.md).
  ParallelBonds bonds;
  /// Lysmer-Kuhlemeyer absorbing planes (none by default; docs/theory/boundaries.md).
  LysmerBoundary absorbing_boundary;
  /// Triangle-mesh walls (none by default; backends without them reject a scene that has any).
  std::vector<TriangleMesh> meshes;
  /// Capsule (beam) walls (none by default; backends without them reject a scene that has any).
  std::vector<CapsuleChain> capsules;
  /// Rigid bodies, joints, spring-dampers and honeycomb buffers (none by default; simulated by
  /// touchdown::mbd::MultibodySystem, docs/theory/multibody.md). Its gravity is Scene::gravity.
  mbd::MultibodyDescription multibody;
  /// Rigid multi-sphere clumps (none by default; the CPU reference and the CUDA backend run them).
  ClumpSet clumps;
  /// Restored contact state of a restart (`particles: - from_run` on a frame with a
  /// contact_history group; contact_history.hpp). None: every contact starts without history and
  /// the forces of step 0 are evaluated at the set-up. The CPU reference takes it; the CUDA
  /// backend refuses a scene that has it.
  std::optional<ContactHistory> contact_history;
};

}  // namespace touchdown
