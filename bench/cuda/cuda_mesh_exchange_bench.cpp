/// \file
/// The cost of coupling triangle-mesh walls to the CUDA backend (docs/performance-cuda.md,
/// "Mesh walls: the exchange per step"): the standard dense bed (58^3 = 195,112 spheres, periodic
/// in x and y, a floor) with four footpads of 600 triangles each pressed into its top, driven the
/// way CoupledSimulation drives the soil: per step, set_mesh_motion for each footpad (host to
/// device), advance(1), mesh_contacts() (device to host). Prints, per step: the time of each part,
/// the bytes moved, and advance(1) of the same bed without meshes (what the mesh kernel adds).
///
/// --struts adds the lander's strut capsule chains (lander.strut_contacts: 4 per leg, upper and
/// lower cylinder and two secondary struts, one element each: 16 chains), slanted tubes beside
/// each pad whose lowest point sinks with it, and drives the step as the coupled landing does
/// (CoupledSimulation::long_step at k = 1 and LanderLanding::sample): set_mesh_motion for each pad
/// and set_capsule_motion for each chain, advance(1), mesh_contacts(), capsule_contacts(),
/// plane_forces(), mesh_contacts() again (collect_loads) and energies() (the ledger sample).
///
///   touchdown_cuda_mesh_exchange_bench [--steps 300] [--side 58] [--struts]

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "dense_bed_scene.hpp"
#include "touchdown/backend.hpp"
#include "touchdown/cuda_backend.hpp"
#include "touchdown/errors.hpp"
#include "touchdown_cuda/tuning.hpp"

namespace {

using touchdown::Vec3;
using Clock = std::chrono::steady_clock;

/// FNV-1a over the bytes of what the steps read: equal hashes before and after a change of the
/// engine's host path say that it read the same bits (the results are deterministic).
struct ResultHash {
  std::uint64_t value = 14695981039346656037ull;
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) value = (value ^ p[i]) * 1099511628211ull;
  }
  void add(double x) { add(&x, sizeof x); }
  void add(const Vec3& v) {
    add(v.x);
    add(v.y);
    add(v.z);
  }
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// A footpad: a shallow dish of nx x ny squares (2 triangles each) centred at (cx, cy), lowest
/// point at z0 (convex towards the bed).
touchdown::TriangleMesh footpad(const std::string& name, double cx, double cy, double z0,
                                double side, int nx, int ny, int material) {
  touchdown::TriangleMesh mesh;
  mesh.name = name;
  mesh.material = material;
  const double half = 0.5 * side;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double u = -half + side * i / nx;
      const double v = -half + side * j / ny;
      mesh.vertices.push_back({cx + u, cy + v, z0 + 0.1 * (u * u + v * v) / side});
    }
  }
  const auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      mesh.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j)});
      mesh.triangles.push_back({id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)});
    }
  }
  return mesh;
}

/// Chains per pad (lander_model.cpp: upper and lower cylinder, secondary struts - and +).
constexpr int kChainsPerPad = 4;

/// A strut beside a pad: one element from just outside the pad's rim (its lowest point 0.05
/// diameters below the pad's, so that it touches the lattice between sphere tops from the start,
/// overlaps below a tenth of a sphere radius) up and outwards, in direction `angle` (rad) around
/// the pad centre.
touchdown::CapsuleChain strut(const std::string& name, double cx, double cy, double z0,
                              double diameter, double angle, int material) {
  touchdown::CapsuleChain c;
  c.name = name;
  c.material = material;
  const double radius = diameter;  // a tube of two sphere diameters beside a pad of ten
  const double ux = std::cos(angle), uy = std::sin(angle);
  const double lowest = z0 - 0.05 * diameter;
  c.nodes = {{cx + 6.0 * diameter * ux, cy + 6.0 * diameter * uy, lowest + radius},
             {cx + 12.0 * diameter * ux, cy + 12.0 * diameter * uy,
              lowest + radius + 10.0 * diameter}};
  c.segments = {{0, 1}};
  c.radii = {radius};
  return c;
}

touchdown::Scene make_scene(int side, bool with_meshes, bool with_struts, int steps) {
  touchdown::bench::DenseBedParameters p;
  p.spheres_per_side = side;
  p.total_steps = steps + 100;
  touchdown::Scene scene = touchdown::bench::make_dense_bed_scene(p);
  const double spacing = p.spacing_over_diameter * p.diameter;
  const double length = side * spacing;
  scene.periodic_box.periodic = {true, true, false};
  touchdown::Material wall = scene.materials.front();
  wall.name = "footpad";
  wall.youngs_modulus = 7e10;
  scene.materials.push_back(wall);
  touchdown::Plane floor;
  floor.name = "floor";
  floor.normal = {0.0, 0.0, 1.0};
  floor.material = 1;
  scene.planes.push_back(floor);
  scene.gravity = {0.0, 0.0, -1.62};
  if (with_meshes) {
    // Four pads of 20 x 15 squares (600 triangles), 10 diameters wide, at the bed's top.
    const double pad = 10.0 * p.diameter;
    const double top = length + 1e-6;
    const double q = 0.25 * length;
    int k = 0;
    for (double cx : {q, 3.0 * q}) {
      for (double cy : {q, 3.0 * q}) {
        if (with_struts) {
          for (int c = 0; c < kChainsPerPad; ++c) {
            scene.capsules.push_back(strut(fmt::format("leg {} strut {}", k, c), cx, cy, top,
                                           p.diameter, 0.5 * M_PI * c + 0.25 * M_PI, 1));
          }
        }
        scene.meshes.push_back(footpad(fmt::format("pad {}", k++), cx, cy, top, pad, 20, 15, 1));
      }
    }
  }
  return scene;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"CUDA backend: cost of the mesh-wall exchange per coupled step"};
  int side = 58;
  int steps = 300;
  bool struts = false;
  bool emulated = false;
  app.add_option("--side", side, "spheres per side of the lattice (58: 195,112)");
  app.add_option("--steps", steps, "timed coupled steps");
  app.add_flag("--struts", struts,
               "add the lander's 16 strut capsule chains and the coupled landing's reads per step");
  app.add_flag("--emulated", emulated,
               "run the host emulation of the kernels (checks the driver without a GPU; its times "
               "say nothing about the device)");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto make_backend = [emulated](const touchdown::Scene& s) {
      return emulated ? touchdown::make_cuda_emulated_backend(s, {}, touchdown::CudaTuning{})
                      : touchdown::make_cuda_backend(s, {});
    };
    if (!emulated && !touchdown::cuda_backend_usable()) {
      std::printf("no usable CUDA device: %s\n", touchdown::cuda_backend_unavailable_reason().c_str());
      return 1;
    }
    const int warmup = emulated ? 2 : 20;
    const double sink = 0.3;  // m/s, the pads' speed into the bed
    // Baseline: the same bed without meshes, stepped one advance(1) at a time.
    double baseline = 0.0;
    {
      const touchdown::Scene scene = make_scene(side, false, false, steps + warmup);
      auto backend = make_backend(scene);
      for (int s = 0; s < warmup; ++s) backend->advance(1);
      const auto start = Clock::now();
      for (int s = 0; s < steps; ++s) backend->advance(1);
      baseline = seconds_since(start) / steps;
    }
    const touchdown::Scene scene = make_scene(side, true, struts, steps + warmup);
    auto backend = make_backend(scene);
    double motion = 0.0, chain_motion = 0.0, advance = 0.0, contacts = 0.0, chain_contacts = 0.0,
           other_reads = 0.0;
    std::size_t records = 0, max_records = 0, chain_records = 0, max_chain_records = 0;
    std::size_t nodes = 0, segments = 0;
    for (const auto& c : scene.capsules) {
      nodes += c.nodes.size();
      segments += c.segments.size();
    }
    ResultHash hash;  // of every record and sum read (keeps the reads' results alive, too)
    const auto add_mesh = [&hash](const std::vector<touchdown::MeshContactForce>& read) {
      for (const auto& r : read) {
        hash.add(&r.mesh, sizeof r.mesh);
        hash.add(&r.triangle, sizeof r.triangle);
        hash.add(&r.particle, sizeof r.particle);
        hash.add(r.point);
        hash.add(r.force);
        hash.add(r.overlap);
      }
    };
    std::size_t vertices = 0, triangles = 0;
    for (const auto& m : scene.meshes) {
      vertices += m.vertices.size();
      triangles += m.triangles.size();
    }
    for (int s = 0; s < warmup + steps; ++s) {
      const double t = backend->time() + scene.time.step;
      const auto start = Clock::now();
      for (std::size_t k = 0; k < scene.meshes.size(); ++k) {
        std::vector<Vec3> positions = scene.meshes[k].vertices;
        for (Vec3& x : positions) x.z -= sink * t;
        const std::vector<Vec3> velocities(positions.size(), Vec3{0.0, 0.0, -sink});
        backend->set_mesh_motion(k, positions, velocities);
      }
      const auto moved = Clock::now();
      for (std::size_t k = 0; k < scene.capsules.size(); ++k) {
        std::vector<Vec3> positions = scene.capsules[k].nodes;
        for (Vec3& x : positions) x.z -= sink * t;
        const std::vector<Vec3> velocities(positions.size(), Vec3{0.0, 0.0, -sink});
        const std::vector<Vec3> angular(positions.size(), Vec3{});
        backend->set_capsule_motion(k, positions, velocities, angular);
      }
      const auto chains_moved = Clock::now();
      backend->advance(1);
      const auto advanced = Clock::now();
      const std::vector<touchdown::MeshContactForce> c = backend->mesh_contacts();
      const auto read = Clock::now();
      std::size_t chain_count = 0;
      auto chains_read = read;
      auto all_read = read;
      std::vector<touchdown::CapsuleContactForce> chain_records_now;
      std::vector<Vec3> planes;
      std::vector<touchdown::MeshContactForce> again;
      touchdown::EnergyReport energy;
      if (struts) {
        chain_records_now = backend->capsule_contacts();
        chain_count = chain_records_now.size();
        chains_read = Clock::now();
        planes = backend->plane_forces();
        again = backend->mesh_contacts();
        energy = backend->energies();
        all_read = Clock::now();
      }
      add_mesh(c);
      for (const auto& r : chain_records_now) {
        hash.add(&r.chain, sizeof r.chain);
        hash.add(&r.particle, sizeof r.particle);
        hash.add(r.point);
        hash.add(r.axis_point);
        hash.add(r.force);
        hash.add(r.torque);
        hash.add(r.overlap);
      }
      for (const Vec3& f : planes) hash.add(f);
      add_mesh(again);
      if (struts) {
        for (double e : {energy.translational_kinetic, energy.rotational_kinetic,
                         energy.gravitational_potential, energy.normal_elastic,
                         energy.tangential_elastic, energy.normal_damping_work,
                         energy.friction_work, energy.work_by_moving_walls}) {
          hash.add(e);
        }
      }
      if (s >= warmup) {
        motion += std::chrono::duration<double>(moved - start).count();
        chain_motion += std::chrono::duration<double>(chains_moved - moved).count();
        advance += std::chrono::duration<double>(advanced - chains_moved).count();
        contacts += std::chrono::duration<double>(read - advanced).count();
        chain_contacts += std::chrono::duration<double>(chains_read - read).count();
        other_reads += std::chrono::duration<double>(all_read - chains_read).count();
        records += c.size();
        max_records = std::max(max_records, c.size());
        chain_records += chain_count;
        max_chain_records = std::max(max_chain_records, chain_count);
      }
    }
    const double per = 1e6 / steps;
    std::printf("bed: %zu spheres; %zu footpads, %zu triangles, %zu vertices; %zu capsule chains, "
                "%zu elements, %zu nodes; %d coupled steps\n\n",
                scene.particles.size(), scene.meshes.size(), triangles, vertices,
                scene.capsules.size(), segments, nodes, steps);
    std::printf("| part | us per step | bytes per step |\n|---|---|---|\n");
    // Positions and velocities (the triangle boxes are made on the device since run 8).
    std::printf("| set_mesh_motion (4 pads, host to device) | %.1f | %zu |\n", motion * per,
                vertices * 2 * sizeof(Vec3));
    if (struts) {
      std::printf("| set_capsule_motion (%zu chains, host to device) | %.1f | %zu |\n",
                  scene.capsules.size(), chain_motion * per, (3 * nodes + 2 * segments) * sizeof(Vec3));
    }
    std::printf("| advance(1) with the mesh%s kernels | %.1f | - |\n",
                struts ? " and capsule" : "", advance * per);
    std::printf("| mesh_contacts() (device to host, sorted) | %.1f | %.0f (%.1f contacts mean, %zu max) |\n",
                contacts * per, static_cast<double>(records) / steps * 136.0,
                static_cast<double>(records) / steps, max_records);
    if (struts) {
      std::printf("| capsule_contacts() (device to host, sorted) | %.1f | %.0f (%.1f contacts mean, %zu max) |\n",
                  chain_contacts * per,
                  static_cast<double>(chain_records) / steps * 192.0,  // CapsulePoolEntry
                  static_cast<double>(chain_records) / steps, max_chain_records);
      std::printf("| plane_forces(), mesh_contacts() again, energies() | %.1f | - |\n",
                  other_reads * per);
    }
    std::printf("| advance(1), same bed without meshes | %.1f | - |\n", baseline * 1e6);
    const double exchange = motion + chain_motion + contacts + chain_contacts + other_reads;
    std::printf("| exchange (motion + contacts%s) | %.1f | - |\n",
                struts ? " + the other reads" : "", exchange * per);
    std::printf("| wall kernels and their launches (advance difference) | %.1f | - |\n",
                advance * per - baseline * 1e6);
    std::printf("| coupled step (exchange + advance) | %.1f | - |\n", (exchange + advance) * per);
    std::printf("\nhash of every record and sum read (FNV-1a; equal before and after a change of the "
                "host path): %016llx\n",
                static_cast<unsigned long long>(hash.value));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
