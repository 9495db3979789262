#pragma once
// Where the kernels of the CUDA DEM backend run. Two implementations: the device (CUDA kernels,
// CUB sort, CUDA Graphs with conditional rebuild nodes; device_executor.cu) and the host
// emulation (the same kernel bodies in plain loops; host_executor.cpp), which lets CI check the
// backend's logic on machines without a GPU (the MFEM "debug device" idea).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "layout.hpp"
#include "touchdown_cuda/tuning.hpp"

namespace touchdown::cuda_dem {

/// Sums of the block partials, in this order: kAccumulatedTermCount accumulated terms,
/// kInstantTermCount instant terms (kMaxOverlapFraction reduced by max), then 3 per plane.
inline std::size_t reduced_size(std::int32_t plane_count) {
  return kAccumulatedTermCount + kInstantTermCount + 3 * static_cast<std::size_t>(plane_count);
}

template <typename Real>
class Executor {
 public:
  virtual ~Executor() = default;
  virtual std::string description() const = 0;
  virtual bool on_device() const = 0;

  // Memory in the executor's address space. download() waits for all work queued before it.
  virtual void* allocate(std::size_t bytes) = 0;
  virtual void release(void* pointer) noexcept = 0;
  virtual void upload(void* destination, const void* source, std::size_t bytes) = 0;
  virtual void download(void* destination, const void* source, std::size_t bytes) = 0;
  virtual void fill_bytes(void* destination, int value, std::size_t bytes) = 0;
  virtual void copy(void* destination, const void* source, std::size_t bytes) = 0;
  /// Bytes of device memory held now (0 on the host).
  virtual std::size_t bytes_allocated() const = 0;

  // Host memory the executor copies from and to without staging (page-locked on the device, plain
  // on the host), and queued copies with it: they return at once, in stream order with the
  // kernels; the coupled step uses them to move all its small data in a few copies and one wait.
  virtual void* allocate_host(std::size_t bytes) = 0;
  virtual void release_host(void* pointer) noexcept = 0;
  /// Queues a copy from allocate_host() memory; the source must stay unchanged until the next
  /// synchronize() or download().
  virtual void upload_queued(void* destination, const void* source, std::size_t bytes) = 0;
  /// Queues a copy into allocate_host() memory; the bytes are there after synchronize().
  virtual void download_queued(void* destination, const void* source, std::size_t bytes) = 0;

  /// Takes the kernel arguments (pointers, constants) for all later work; recorded graphs that
  /// hold older arguments are dropped.
  virtual void bind(const KernelArguments<Real>& arguments) = 0;

  /// Queues an unconditional neighbour-list rebuild (with the re-sort) at the current step.
  virtual void rebuild() = 0;
  /// Queues the initial force evaluation (history untouched) and its finish.
  virtual void initial_evaluation() = 0;
  /// Queues: a drift (when `with_drift`), `fused_steps` fused steps, and a final kick (when
  /// `with_final`); each position update is followed by the rebuild decision and, when it says
  /// so, a rebuild. No step waits for the host.
  virtual void steps(std::int64_t fused_steps, bool with_drift, bool with_final) = 0;
  /// Sums the block partials (deterministically) into `host_out` (reduced_size values).
  virtual void reduce(double* host_out) = 0;
  /// As reduce(), queued: `host_out` (allocate_host() memory) holds the sums after synchronize().
  virtual void reduce_queued(double* host_out) = 0;
  virtual void synchronize() = 0;
};

template <typename Real>
std::unique_ptr<Executor<Real>> make_host_executor();

/// The CUDA device executor (only in builds with CUDA; device_executor.cu).
template <typename Real>
std::unique_ptr<Executor<Real>> make_device_executor(int device, const CudaTuning& tuning);

}  // namespace touchdown::cuda_dem
