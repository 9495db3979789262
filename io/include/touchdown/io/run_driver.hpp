#pragma once
/// \file
/// The run loop shared by `touchdown run` and the tests: advances a backend to the scene's end
/// time in chunks, writes frames and time-history rows on schedule, checks a stop flag between
/// chunks (SIGINT/SIGTERM), and turns a blow-up into a clean end with the diagnosis.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "touchdown/backend.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/run_file.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::io {

struct RunProgress {
  std::int64_t step = 0;  ///< steps done in this run
  std::int64_t total_steps = 0;
  double time = 0.0;          ///< simulated time, s
  double end_time = 0.0;      ///< s
  double wall_seconds = 0.0;  ///< since the first step
  std::size_t particle_count = 0;
};

/// Receives progress after every chunk of steps (a few per second).
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_progress(const RunProgress& progress) = 0;
};

/// The energy balance E(t) + dissipated(t) - work_by_walls(t) = E(0) (EnergyReport), and the scale
/// its relative error is measured against: the energy that changed form, |dV| + T(0) + T(t) +
/// elastic(0) + elastic(t) + dissipated + |wall work| (J), elastic including bond energy. The
/// gravitational potential's datum is arbitrary, so E(0) itself is no scale.
struct EnergyBalance {
  double error = 0.0;  ///< J
  double scale = 0.0;  ///< J
  double relative() const { return scale > 0.0 ? error / scale : 0.0; }
};
EnergyBalance energy_balance(const EnergyReport& initial, const EnergyReport& now);

enum class RunEnd { completed, interrupted, blew_up };

struct RunResult {
  RunEnd end = RunEnd::completed;
  int signal = 0;          ///< the signal that stopped an interrupted run
  std::int64_t steps = 0;  ///< steps done
  std::int64_t total_steps = 0;
  double simulated_time = 0.0;  ///< s
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  EnergyReport initial_energy;
  EnergyReport final_energy;
  EnergyBalance balance;
  std::optional<BlowUpDiagnosis> diagnosis;
  std::string blow_up_message;
  std::int64_t frames = 0;
  std::int64_t history_rows = 0;
};

/// The time-history columns of a scene: time, step, the EnergyReport terms, the balance error,
/// contact statistics, then three columns per probe.
std::vector<HistoryColumn> history_columns(const SceneFile& scene);

/// Steps between frames and between history rows (interval / step, rounded, at least 1).
std::int64_t steps_per_interval(double interval, double time_step);

/// Runs `backend` (created from scene.scene) to the end time. `stop_signal` is polled between
/// chunks; a non-zero value ends the run as interrupted after writing a final frame. Closes the
/// writer with the run's status. Throws OutputError when output fails.
RunResult run_scene(Backend& backend, const SceneFile& scene, RunWriter& writer,
                    RunObserver* observer, const std::function<int()>& stop_signal);

/// Size of a scene's run file, for `touchdown check` (the backend's memory is measured there by
/// creating the backend).
struct MemoryEstimate {
  double frame_bytes = 0.0;  ///< one frame in the run file
  std::int64_t frames = 0;   ///< frames the run writes
  std::int64_t history_rows = 0;
  double output_bytes = 0.0;  ///< the whole run file, approximately
};
/// `bond_count`: the bonds the backend holds at set-up (those of create_at_start included), each
/// written with its state in every frame while intact (an upper bound: broken bonds are not).
MemoryEstimate estimate_memory(const SceneFile& scene, std::size_t bond_count = 0);

}  // namespace touchdown::io
