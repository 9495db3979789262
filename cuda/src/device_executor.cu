// The device executor: device memory, the single-thread control kernels, the deterministic
// reduction, and the CUDA Graphs that run chunks of steps with the rebuild decision on the device.
//
// A recorded chunk is, per step: [step kernel] -> [IF node: rebuild]. The last block of the step
// kernel flips the state buffers, counts the step and sets the IF node's condition from the
// device-side rebuild rules, so no step waits for the host. Without graphs (the cross-check
// path) the host reads the decision after every step instead.

#include <algorithm>
#include <unordered_map>
#include <vector>

#include "device_common.cuh"
#include "device_launch.hpp"
#include "executor.hpp"
#include "neighbour_body.hpp"
#include "touchdown_cuda/tuning.hpp"

namespace touchdown::cuda_dem {
namespace {

/// One block: thread t sums the partials of blocks t, t + 256, ... in order, then the block
/// combines the 256 partial results in a fixed tree.
__global__ void __launch_bounds__(kBlockSize)
    reduce_kernel(const RunConstants c, const double* accumulated, const double* instant,
                  const double* plane_force, double* out) {
  const std::uint32_t blocks = summed_block_count(c);  // the particles', then the clumps'
  for (int q = 0; q < kAccumulatedTermCount; ++q) {
    const bool is_max = is_max_term_accumulated(q);
    double v[1] = {is_max ? 0.0 : 0.0};
    for (std::uint32_t b = threadIdx.x; b < blocks; b += kBlockSize) {
      const double x = accumulated[static_cast<std::size_t>(b) * kAccumulatedTermCount + q];
      v[0] = is_max ? fmax(v[0], x) : v[0] + x;
    }
    if (is_max) {
      block_reduce<1, 0>(v);
    } else {
      block_reduce<1, -1>(v);
    }
    if (threadIdx.x == 0) out[q] = v[0];
  }
  for (int q = 0; q < kInstantTermCount; ++q) {
    const bool is_max = is_max_term_instant(q);
    double v[1] = {0.0};
    for (std::uint32_t b = threadIdx.x; b < blocks; b += kBlockSize) {
      const double x = instant[static_cast<std::size_t>(b) * kInstantTermCount + q];
      v[0] = is_max ? fmax(v[0], x) : v[0] + x;
    }
    if (is_max) {
      block_reduce<1, 0>(v);
    } else {
      block_reduce<1, -1>(v);
    }
    if (threadIdx.x == 0) out[kAccumulatedTermCount + q] = v[0];
  }
  const int plane_terms = 3 * c.plane_count;
  for (int q = 0; q < plane_terms; ++q) {
    double v[1] = {0.0};
    for (std::uint32_t b = threadIdx.x; b < c.block_count; b += kBlockSize) {
      v[0] += plane_force[static_cast<std::size_t>(b) * static_cast<std::size_t>(plane_terms) + q];
    }
    block_reduce<1, -1>(v);
    if (threadIdx.x == 0) out[kAccumulatedTermCount + kInstantTermCount + q] = v[0];
  }
}

int bits_for(std::uint32_t values) {
  int bits = 1;
  while (bits < 32 && (1ull << bits) < values) ++bits;
  return bits;
}

template <typename Real>
class DeviceExecutor final : public Executor<Real> {
 public:
  DeviceExecutor(int device, const CudaTuning& tuning) : device_(device), tuning_(tuning) {
    TD_CUDA(cudaSetDevice(device_));
    TD_CUDA(cudaStreamCreateWithFlags(&stream_, cudaStreamNonBlocking));
    cudaDeviceProp properties{};
    TD_CUDA(cudaGetDeviceProperties(&properties, device_));
    name_ = properties.name;
    TD_CUDA(cudaMalloc(&reduced_, sizeof(double) * 4096));
    TD_CUDA(cudaMallocHost(&pending_, sizeof(std::uint32_t)));
  }
  ~DeviceExecutor() override {
    drop_graphs();
    if (scratch_ != nullptr) cudaFree(scratch_);
    if (mesh_near_ != nullptr) cudaFree(mesh_near_);
    if (capsule_near_ != nullptr) cudaFree(capsule_near_);
    cudaFree(reduced_);
    cudaFreeHost(pending_);
    for (auto& [p, size] : sizes_) cudaFree(p);
    cudaStreamDestroy(stream_);
  }
  DeviceExecutor(const DeviceExecutor&) = delete;
  DeviceExecutor& operator=(const DeviceExecutor&) = delete;

  std::string description() const override {
    return name_ + (tuning_.use_graphs ? ", CUDA Graphs" : ", stream launches");
  }
  bool on_device() const override { return true; }

  void* allocate(std::size_t bytes) override {
    void* p = nullptr;
    TD_CUDA(cudaMalloc(&p, bytes));
    sizes_[p] = bytes;
    bytes_ += bytes;
    return p;
  }
  void release(void* pointer) noexcept override {
    const auto it = sizes_.find(pointer);
    if (it == sizes_.end()) return;
    cudaStreamSynchronize(stream_);
    cudaFree(pointer);
    bytes_ -= it->second;
    sizes_.erase(it);
  }
  void upload(void* d, const void* s, std::size_t bytes) override {
    if (bytes == 0) return;
    TD_CUDA(cudaMemcpyAsync(d, s, bytes, cudaMemcpyHostToDevice, stream_));
    TD_CUDA(cudaStreamSynchronize(stream_));
  }
  void download(void* d, const void* s, std::size_t bytes) override {
    if (bytes == 0) return;
    TD_CUDA(cudaMemcpyAsync(d, s, bytes, cudaMemcpyDeviceToHost, stream_));
    TD_CUDA(cudaStreamSynchronize(stream_));
  }
  void fill_bytes(void* d, int value, std::size_t bytes) override {
    if (bytes == 0) return;
    TD_CUDA(cudaMemsetAsync(d, value, bytes, stream_));
  }
  void copy(void* d, const void* s, std::size_t bytes) override {
    if (bytes == 0) return;
    TD_CUDA(cudaMemcpyAsync(d, s, bytes, cudaMemcpyDeviceToDevice, stream_));
  }
  std::size_t bytes_allocated() const override { return bytes_ + scratch_bytes_; }
  void* allocate_host(std::size_t bytes) override {
    void* p = nullptr;
    TD_CUDA(cudaMallocHost(&p, std::max<std::size_t>(bytes, 1)));
    return p;
  }
  void release_host(void* pointer) noexcept override {
    if (pointer != nullptr) cudaFreeHost(pointer);
  }
  void upload_queued(void* d, const void* s, std::size_t bytes) override {
    if (bytes == 0) return;
    TD_CUDA(cudaMemcpyAsync(d, s, bytes, cudaMemcpyHostToDevice, stream_));
  }
  void download_queued(void* d, const void* s, std::size_t bytes) override {
    if (bytes == 0) return;
    TD_CUDA(cudaMemcpyAsync(d, s, bytes, cudaMemcpyDeviceToHost, stream_));
  }

  void bind(const KernelArguments<Real>& arguments) override {
    TD_CUDA(cudaStreamSynchronize(stream_));
    drop_graphs();
    a_ = arguments;
    sort_bits_ = bits_for(std::max<std::uint32_t>(a_.constants.cell_capacity, 2));
    const std::size_t needed = rebuild_scratch_bytes<Real>(a_.constants.particle_count, sort_bits_);
    if (needed > scratch_bytes_) {
      if (scratch_ != nullptr) TD_CUDA(cudaFree(scratch_));
      TD_CUDA(cudaMalloc(&scratch_, needed));
      scratch_bytes_ = needed;
    }
    if (a_.constants.meshes.count != 0) {
      bind_mesh_list();
      reserve_kernel_stack(mesh_kernel_function<Real>());
    }
    if (a_.constants.capsules.count != 0) {
      bind_capsule_list();
      reserve_kernel_stack(capsule_kernel_function<Real>());
    }
    if (reduced_size(a_.constants.plane_count) > 4096) {
      throw Error("CUDA backend: more than 1300 planes are not supported");
    }
  }

  void rebuild() override {
    launch_rebuild<Real>(a_, scratch_, scratch_bytes_, sort_bits_, stream_);
  }

  void initial_evaluation() override {
    if (a_.constants.meshes.count != 0) launch_meshes<Real>(a_, 0.0, stream_);
    if (a_.constants.capsules.count != 0) launch_capsules<Real>(a_, 0.0, stream_);
    if (a_.constants.bonds.count != 0u) launch_bonds<Real>(a_, 0.0, stream_);
    launch_step<Real>(StepMode::initial, a_, stream_);
    launch_clumps<Real>(StepMode::initial, a_, stream_);
  }

  void steps(std::int64_t fused_steps, bool with_drift, bool with_final) override {
    if (tuning_.use_graphs) {
      steps_with_graphs(fused_steps, with_drift, with_final);
    } else {
      steps_with_stream(fused_steps, with_drift, with_final);
    }
  }

  void reduce(double* host_out) override {
    launch_reduce(a_.constants, a_.accumulated, a_.instant, a_.plane_force, reduced_, stream_);
    download(host_out, reduced_, reduced_size(a_.constants.plane_count) * sizeof(double));
  }

  void reduce_queued(double* host_out) override {
    launch_reduce(a_.constants, a_.accumulated, a_.instant, a_.plane_force, reduced_, stream_);
    download_queued(host_out, reduced_, reduced_size(a_.constants.plane_count) * sizeof(double));
  }

  void synchronize() override { TD_CUDA(cudaStreamSynchronize(stream_)); }

 private:
  struct Recorded {
    cudaGraph_t graph = nullptr;
    cudaGraphExec_t exec = nullptr;
  };

  void steps_with_stream(std::int64_t fused_steps, bool with_drift, bool with_final) {
    const auto after_update = [&]() {
      TD_CUDA(cudaMemcpyAsync(pending_, &a_.control->rebuild_pending, sizeof(std::uint32_t),
                              cudaMemcpyDeviceToHost, stream_));
      TD_CUDA(cudaStreamSynchronize(stream_));
      if (*pending_ != 0u) rebuild();
    };
    if (with_drift) {
      launch_step<Real>(StepMode::drift, a_, stream_);
      launch_clumps<Real>(StepMode::drift, a_, stream_);
      after_update();
    }
    const bool with_bonds = a_.constants.bonds.count != 0u;
    const bool with_meshes = a_.constants.meshes.count != 0;
    const bool with_capsules = a_.constants.capsules.count != 0;
    const double dt = a_.constants.time_step;
    for (std::int64_t s = 0; s < fused_steps; ++s) {
      if (with_meshes) launch_meshes<Real>(a_, dt, stream_);
      if (with_capsules) launch_capsules<Real>(a_, dt, stream_);
      if (with_bonds) launch_bonds<Real>(a_, dt, stream_);
      launch_step<Real>(StepMode::fused, a_, stream_);
      launch_clumps<Real>(StepMode::fused, a_, stream_);
      after_update();
    }
    if (with_final) {
      if (with_meshes) launch_meshes<Real>(a_, dt, stream_);
      if (with_capsules) launch_capsules<Real>(a_, dt, stream_);
      if (with_bonds) launch_bonds<Real>(a_, dt, stream_);
      launch_step<Real>(StepMode::final_kick, a_, stream_);
      launch_clumps<Real>(StepMode::final_kick, a_, stream_);
    }
  }

  void steps_with_graphs(std::int64_t fused_steps, bool with_drift, bool with_final) {
    const auto chunk = static_cast<std::int64_t>(std::max(1, tuning_.graph_steps));
    if (with_drift) launch(head_, [&](cudaGraph_t g) { record_step(g, StepMode::drift, nullptr); });
    for (std::int64_t done = 0; done + chunk <= fused_steps; done += chunk) {
      launch(body_, [&](cudaGraph_t g) {
        cudaGraphNode_t last = nullptr;
        for (std::int64_t s = 0; s < chunk; ++s) last = record_step(g, StepMode::fused, last);
      });
    }
    for (std::int64_t s = 0; s < fused_steps % chunk; ++s) {
      launch(single_, [&](cudaGraph_t g) { record_step(g, StepMode::fused, nullptr); });
    }
    if (with_final) {
      launch(tail_, [&](cudaGraph_t g) {
        cudaGraphConditionalHandle none{};
        int use_handle = 0;
        void* args[] = {&a_, &none, &use_handle};
        const cudaGraphNode_t step =
            add_kernel(g, step_kernel_function<Real>(StepMode::final_kick, a_.constants),
                       add_bond_node(g, nullptr), a_.constants.block_count, kBlockSize, args);
        add_clump_node(g, StepMode::final_kick, step, args);
      });
    }
  }

  template <typename Record>
  void launch(Recorded& r, Record&& record) {
    if (r.exec == nullptr) {
      // Queued copies (the coupled step's motion upload) finish before a capture on the stream.
      TD_CUDA(cudaStreamSynchronize(stream_));
      TD_CUDA(cudaGraphCreate(&r.graph, 0));
      record(r.graph);
      TD_CUDA(cudaGraphInstantiate(&r.exec, r.graph, 0));
    }
    TD_CUDA(cudaGraphLaunch(r.exec, stream_));
  }

  cudaGraphNode_t add_kernel(cudaGraph_t g, const void* function, cudaGraphNode_t after,
                             std::uint32_t blocks, std::uint32_t threads, void** args) {
    cudaKernelNodeParams p{};
    p.func = const_cast<void*>(function);
    p.gridDim = dim3(blocks);
    p.blockDim = dim3(threads);
    p.sharedMemBytes = 0;
    p.kernelParams = args;
    p.extra = nullptr;
    cudaGraphNode_t node = nullptr;
    TD_CUDA(cudaGraphAddKernelNode(&node, g, after != nullptr ? &after : nullptr,
                                   after != nullptr ? 1 : 0, &p));
    return node;
  }

  /// The list of particles inside a grown mesh box ([1 + n]: count, sorted indices) that the mesh
  /// scan kernel fills and the mesh contact kernel reads and empties (mesh_body.hpp).
  void bind_mesh_list() {
    const std::size_t entries = static_cast<std::size_t>(a_.constants.particle_count) + 1;
    if (entries > mesh_near_entries_) {
      if (mesh_near_ != nullptr) TD_CUDA(cudaFree(mesh_near_));
      TD_CUDA(cudaMalloc(&mesh_near_, entries * sizeof(std::uint32_t)));
      mesh_near_entries_ = entries;
    }
    TD_CUDA(cudaMemsetAsync(mesh_near_, 0, sizeof(std::uint32_t), stream_));
    a_.constants.meshes.near = mesh_near_;
  }

  /// The list of particles inside a grown chain box, as bind_mesh_list (capsule_body.hpp).
  void bind_capsule_list() {
    const std::size_t entries = static_cast<std::size_t>(a_.constants.particle_count) + 1;
    if (entries > capsule_near_entries_) {
      if (capsule_near_ != nullptr) TD_CUDA(cudaFree(capsule_near_));
      TD_CUDA(cudaMalloc(&capsule_near_, entries * sizeof(std::uint32_t)));
      capsule_near_entries_ = entries;
    }
    TD_CUDA(cudaMemsetAsync(capsule_near_, 0, sizeof(std::uint32_t), stream_));
    a_.constants.capsules.near = capsule_near_;
  }

  /// The mesh contact kernel keeps its per-warp scratch in shared memory; should its stack ever
  /// exceed the device's stack limit, the driver would reserve that local memory for each launch
  /// and release it after (measured with the former one-thread kernel's 25 KB: 400 us a step on
  /// an H100); raising the limit once keeps the reservation.
  /// (The same for the capsule contact kernel.)
  void reserve_kernel_stack(const void* function) {
    cudaFuncAttributes attributes{};
    TD_CUDA(cudaFuncGetAttributes(&attributes, function));
    std::size_t limit = 0;
    TD_CUDA(cudaDeviceGetLimit(&limit, cudaLimitStackSize));
    if (attributes.localSizeBytes > limit &&
        cudaDeviceSetLimit(cudaLimitStackSize, attributes.localSizeBytes) != cudaSuccess) {
      // Only speed depends on it (the driver then reserves the stack for each launch).
      (void)cudaGetLastError();
    }
  }

  /// Appends the mesh kernels, the capsule kernels and the per-bond kernel after `after` when the
  /// scene has meshes, capsule chains or bonds; returns the node the force evaluation must follow.
  cudaGraphNode_t add_bond_node(cudaGraph_t g, cudaGraphNode_t after) {
    if (a_.constants.meshes.count != 0) {  // the mesh contacts first, as in the reference
      cudaGraphNode_t node = nullptr;
      TD_CUDA(cudaGraphAddChildGraphNode(&node, g, after != nullptr ? &after : nullptr,
                                         after != nullptr ? 1 : 0, mesh_graph()));
      after = node;
    }
    if (a_.constants.capsules.count != 0) {  // then the capsule contacts
      cudaGraphNode_t node = nullptr;
      TD_CUDA(cudaGraphAddChildGraphNode(&node, g, after != nullptr ? &after : nullptr,
                                         after != nullptr ? 1 : 0, capsule_graph()));
      after = node;
    }
    if (a_.constants.bonds.count == 0u) return after;
    double dt = a_.constants.time_step;
    void* args[] = {&a_, &dt};
    return add_kernel(g, bond_kernel_function<Real>(), after, a_.constants.bonds.block_count,
                      kBlockSize, args);
  }

  /// Appends the clump kernel of `mode` after `after` when the scene has clumps (it then takes
  /// the step's decision: `args` are the step kernel's); returns the node the next must follow.
  cudaGraphNode_t add_clump_node(cudaGraph_t g, StepMode mode, cudaGraphNode_t after, void** args) {
    if (a_.constants.clumps.count == 0u) return after;
    return add_kernel(g, clump_kernel_function<Real>(mode), after, a_.constants.clumps.block_count,
                      kBlockSize, args);
  }
  /// Appends [meshes] -> [bonds] -> [step] -> [clumps] -> [IF: rebuild] after `after`; returns
  /// the IF node.
  cudaGraphNode_t record_step(cudaGraph_t g, StepMode mode, cudaGraphNode_t after) {
    if (mode != StepMode::drift) after = add_bond_node(g, after);
    cudaGraphConditionalHandle handle{};
    TD_CUDA(cudaGraphConditionalHandleCreate(&handle, g, 0, 0));
    int use_handle = 1;
    void* args[] = {&a_, &handle, &use_handle};
    const cudaGraphNode_t step =
        add_clump_node(g, mode,
                       add_kernel(g, step_kernel_function<Real>(mode, a_.constants), after,
                                  a_.constants.block_count, kBlockSize, args),
                       args);
    cudaGraphNodeParams params{};
    params.type = cudaGraphNodeTypeConditional;
    params.conditional.handle = handle;
    params.conditional.type = cudaGraphCondTypeIf;
    params.conditional.size = 1;
    cudaGraphNode_t conditional = nullptr;
    TD_CUDA(cudaGraphAddNode(&conditional, g, &step, nullptr, 1, &params));
    cudaGraph_t body = params.conditional.phGraph_out[0];
    cudaGraphNode_t child = nullptr;
    TD_CUDA(cudaGraphAddChildGraphNode(&child, body, nullptr, 0, rebuild_graph()));
    return conditional;
  }

  /// The rebuild sequence captured once per binding (cloned into each IF body).
  cudaGraph_t rebuild_graph() {
    if (rebuild_graph_ == nullptr) {
      TD_CUDA(cudaStreamBeginCapture(stream_, cudaStreamCaptureModeThreadLocal));
      launch_rebuild<Real>(a_, scratch_, scratch_bytes_, sort_bits_, stream_);
      TD_CUDA(cudaStreamEndCapture(stream_, &rebuild_graph_));
    }
    return rebuild_graph_;
  }

  /// The mesh passes (scan kernel, contact kernel) of a step, captured once per binding.
  cudaGraph_t mesh_graph() {
    if (mesh_graph_ == nullptr) {
      TD_CUDA(cudaStreamBeginCapture(stream_, cudaStreamCaptureModeThreadLocal));
      launch_meshes<Real>(a_, a_.constants.time_step, stream_);
      TD_CUDA(cudaStreamEndCapture(stream_, &mesh_graph_));
    }
    return mesh_graph_;
  }

  /// The capsule passes (scan kernel, contact kernel) of a step, captured once per binding.
  cudaGraph_t capsule_graph() {
    if (capsule_graph_ == nullptr) {
      TD_CUDA(cudaStreamBeginCapture(stream_, cudaStreamCaptureModeThreadLocal));
      launch_capsules<Real>(a_, a_.constants.time_step, stream_);
      TD_CUDA(cudaStreamEndCapture(stream_, &capsule_graph_));
    }
    return capsule_graph_;
  }

  void drop_graphs() {
    for (Recorded* r : {&head_, &body_, &single_, &tail_}) {
      if (r->exec != nullptr) cudaGraphExecDestroy(r->exec);
      if (r->graph != nullptr) cudaGraphDestroy(r->graph);
      *r = Recorded{};
    }
    if (rebuild_graph_ != nullptr) cudaGraphDestroy(rebuild_graph_);
    rebuild_graph_ = nullptr;
    if (mesh_graph_ != nullptr) cudaGraphDestroy(mesh_graph_);
    mesh_graph_ = nullptr;
    if (capsule_graph_ != nullptr) cudaGraphDestroy(capsule_graph_);
    capsule_graph_ = nullptr;
  }

  int device_ = 0;
  CudaTuning tuning_;
  std::string name_;
  cudaStream_t stream_ = nullptr;
  std::unordered_map<void*, std::size_t> sizes_;
  std::size_t bytes_ = 0;
  KernelArguments<Real> a_{};
  void* scratch_ = nullptr;
  std::size_t scratch_bytes_ = 0;
  int sort_bits_ = 32;
  double* reduced_ = nullptr;
  std::uint32_t* pending_ = nullptr;
  Recorded head_;
  Recorded body_;
  Recorded single_;
  Recorded tail_;
  cudaGraph_t rebuild_graph_ = nullptr;
  cudaGraph_t mesh_graph_ = nullptr;
  std::uint32_t* mesh_near_ = nullptr;
  std::size_t mesh_near_entries_ = 0;
  cudaGraph_t capsule_graph_ = nullptr;
  std::uint32_t* capsule_near_ = nullptr;
  std::size_t capsule_near_entries_ = 0;
};

}  // namespace

void launch_reduce(const RunConstants& constants, const double* accumulated, const double* instant,
                   const double* plane_force, double* out, cudaStream_t stream) {
  reduce_kernel<<<1, kBlockSize, 0, stream>>>(constants, accumulated, instant, plane_force, out);
  TD_CUDA(cudaGetLastError());
}

template <typename Real>
std::unique_ptr<Executor<Real>> make_device_executor(int device, const CudaTuning& tuning) {
  return std::make_unique<DeviceExecutor<Real>>(device, tuning);
}

template std::unique_ptr<Executor<double>> make_device_executor<double>(int, const CudaTuning&);
template std::unique_ptr<Executor<float>> make_device_executor<float>(int, const CudaTuning&);

}  // namespace touchdown::cuda_dem
