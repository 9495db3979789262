// Section `particles`: a list of entries, each making particles one way (particle_*.cpp), then
// checks of the whole set against the walls, the periodic box and the overlap limit.
#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "particle_generators.hpp"
#include "sphere_grid.hpp"

namespace touchdown::io::detail {

namespace {

struct GeneratorEntry {
  const char* key;
  ParticleGenerator generate;
};

constexpr std::array<GeneratorEntry, 4> generators{{
    {"list", generate_particle_list},
    {"lattice", generate_lattice_block},
    {"random", generate_random_packing},
    {"from_run", load_particles_from_run},
}};

struct MadeBy {
  std::size_t end;  ///< particles [previous end, end) came from `entry`
  Value entry;
};

const Value& entry_of(const std::vector<MadeBy>& made_by, std::size_t particle) {
  for (const MadeBy& m : made_by) {
    if (particle < m.end) return m.entry;
  }
  return made_by.back().entry;
}

std::string describe(const ParticleArrays& p, std::size_t i) {
  return fmt::format("particle {} at ({:g}, {:g}, {:g}) m, radius {:g} m", i, p.position[i].x,
                     p.position[i].y, p.position[i].z, p.radius[i]);
}

void check_against_walls(const Scene& scene, const std::vector<MadeBy>& made_by,
                         std::vector<std::string>& notes) {
  const ParticleArrays& p = scene.particles;
  std::size_t overlapping = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const Plane& plane : scene.planes) {
      const double distance = dot(p.position[i] - plane.point, plane.normal);
      if (distance <= 0.0) {
        entry_of(made_by, i)
            .fail(describe(p, i) + " lies behind plane '" + plane.name +
                  "' (its centre is on the side the normal points away from)");
      }
      if (distance < p.radius[i]) {
        const double fraction = (p.radius[i] - distance) / p.radius[i];
        if (fraction > scene.safety.max_overlap_fraction) {
          entry_of(made_by, i)
              .fail(fmt::format("{} overlaps plane '{}' by {:.3g} of its radius, more than "
                                "safety.max_overlap_fraction = {:g}",
                                describe(p, i), plane.name, fraction,
                                scene.safety.max_overlap_fraction));
        }
        ++overlapping;
        worst = std::max(worst, fraction);
      }
    }
  }
  if (overlapping > 0) {
    notes.push_back(
        fmt::format("{} particle-wall contacts at the start (largest overlap {:.3g} "
                    "of the radius)",
                    overlapping, worst));
  }
}

void check_periodic_box(const Scene& scene, const std::vector<MadeBy>& made_by) {
  const PeriodicBox& box = scene.periodic_box;
  if (!box.any()) return;
  const double lower[3] = {box.lower.x, box.lower.y, box.lower.z};
  const double upper[3] = {box.upper.x, box.upper.y, box.upper.z};
  const ParticleArrays& p = scene.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x[3] = {p.position[i].x, p.position[i].y, p.position[i].z};
    for (int axis = 0; axis < 3; ++axis) {
      if (box.periodic[axis] && (x[axis] < lower[axis] || x[axis] >= upper[axis])) {
        entry_of(made_by, i)
            .fail(fmt::format("{} is outside the periodic box along {} ([{:g}, {:g}) m)",
                              describe(p, i), "xyz"[axis], lower[axis], upper[axis]));
      }
    }
  }
}

// The largest sphere-sphere overlap at the start; an overlap beyond the blow-up limit is an
// error here, where it can name the file and entry, instead of a blow-up at step 0. Periodic
// images are not searched (a periodic packing is checked for direct overlaps only).
void check_particle_overlaps(const Scene& scene, const std::vector<MadeBy>& made_by,
                             std::vector<std::string>& notes) {
  const ParticleArrays& p = scene.particles;
  if (p.size() < 2) return;
  const double largest = *std::max_element(p.radius.begin(), p.radius.end());
  SphereGrid grid(2.0 * largest);
  std::size_t contacts = 0;
  double worst = 0.0;
  // Members of one clump (restored by from_run) overlap by design and never interact.
  std::vector<std::int64_t> clump_of(p.size(), -1);
  for (std::size_t c = 0; c < scene.clumps.bodies.size(); ++c) {
    const Clump& body = scene.clumps.bodies[c];
    const std::size_t members =
        scene.clumps.templates[static_cast<std::size_t>(body.template_index)].member_radii.size();
    for (std::size_t k = 0; k < members; ++k) {
      clump_of[static_cast<std::size_t>(body.first_particle) + k] = static_cast<std::int64_t>(c);
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    grid.for_each_near(p.position[i], [&](std::int64_t j, Vec3 x, double r) {
      if (clump_of[i] >= 0 && clump_of[i] == clump_of[static_cast<std::size_t>(j)]) return;
      const double gap = norm(x - p.position[i]) - r - p.radius[i];
      if (gap >= 0.0) return;
      const double fraction = -gap / std::min(r, p.radius[i]);
      if (fraction > scene.safety.max_overlap_fraction) {
        entry_of(made_by, i)
            .fail(fmt::format("{} overlaps particle {} by {:.3g} of the smaller radius, more than "
                              "safety.max_overlap_fraction = {:g}",
                              describe(p, i), j, fraction, scene.safety.max_overlap_fraction));
      }
      ++contacts;
      worst = std::max(worst, fraction);
    });
    grid.insert(static_cast<std::int64_t>(i), p.position[i], p.radius[i]);
  }
  if (contacts > 0) {
    notes.push_back(
        fmt::format("{} particle-particle contacts at the start (largest overlap "
                    "{:.3g} of the smaller radius)",
                    contacts, worst));
  }
}

}  // namespace

void parse_particles(const std::optional<Value>& section, SceneBuilder& builder) {
  if (!section) return;
  std::vector<MadeBy> made_by;
  for (const Value& item : section->elements()) {
    MapReader m(item);
    std::string keys;
    std::optional<Value> chosen;
    const GeneratorEntry* generator = nullptr;
    for (const GeneratorEntry& g : generators) {
      keys += (keys.empty() ? "" : ", ") + std::string(g.key);
      if (auto v = m.optional(g.key)) {
        if (chosen) v->fail("give one way of making particles per entry (start a new '- ' item)");
        chosen = v;
        generator = &g;
      }
    }
    m.finish();
    if (!chosen) item.fail("an entry of particles needs one of: " + keys);
    generator->generate(*chosen, builder);
    made_by.push_back({builder.out.scene.particles.size(), *chosen});
  }
  if (builder.out.scene.particles.size() == 0) return;
  check_against_walls(builder.out.scene, made_by, builder.out.notes);
  check_periodic_box(builder.out.scene, made_by);
  check_particle_overlaps(builder.out.scene, made_by, builder.out.notes);
}

}  // namespace touchdown::io::detail
