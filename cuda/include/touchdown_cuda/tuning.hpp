#pragma once
/// \file
/// Internal entry points of the CUDA DEM backend for tests and benchmarks: the backend with its
/// tuning knobs, and the same backend with its kernels emulated on the host (no GPU needed, so
/// CI checks the backend's logic; MFEM's "debug device" idea).

#include <memory>

#include "touchdown/backend.hpp"

namespace touchdown {

/// Knobs that change how the CUDA backend runs, never what it computes.
struct CudaTuning {
  /// Record chunks of steps as CUDA Graphs with conditional rebuild nodes (no host round trip
  /// per step). Off: plain stream launches with one host synchronisation per step (slow; kept as
  /// the cross-check of the graph path, which must give bitwise the same state).
  bool use_graphs = true;
  /// Fused steps per recorded graph.
  int graph_steps = 32;
  /// Neighbour slots per particle to start with (grown automatically when a build needs more).
  int initial_capacity = 0;  ///< 0: automatic (8)
  /// Slots added above the longest row when a build overflows (then rounded up to 4).
  int capacity_margin = 2;
  /// Sphere-mesh contacts the mesh pools hold to start with (grown automatically when an
  /// evaluation needs more); 0: automatic (16 per triangle, at least 4096).
  int mesh_contact_capacity = 0;
  /// Sphere-capsule contacts the capsule pools hold to start with (grown automatically when an
  /// evaluation needs more); 0: automatic (32 per element, at least 4096).
  int capsule_contact_capacity = 0;
};

/// The CUDA backend with explicit tuning. Throws BackendUnavailableError like make_cuda_backend.
std::unique_ptr<Backend> make_cuda_backend_tuned(const Scene& scene, const BackendOptions& options,
                                                 const CudaTuning& tuning);

/// The CUDA backend's kernels run serially on the host (any build, no GPU).
std::unique_ptr<Backend> make_cuda_emulated_backend(const Scene& scene,
                                                    const BackendOptions& options,
                                                    const CudaTuning& tuning = {});

/// Device memory the backend holds now, bytes (0 for the emulation or another backend).
std::size_t cuda_backend_device_bytes(const Backend& backend);

/// Neighbour slots per particle the backend holds now (0 when `backend` is not this backend).
int cuda_backend_neighbour_capacity(const Backend& backend);

}  // namespace touchdown
