#pragma once
/// \file
/// The run file: one HDF5 file per run, with an XDMF sidecar for ParaView and a CSV copy of the
/// time history. Layout (format "touchdown-run", version 1; docs/scene-format.md#output-files):
///
///     /                         attrs format = "touchdown-run", format_version = 1
///     /metadata                 attrs touchdown_version, git_revision, build_type, backend,
///                               precision, threads, scene_file, time_step, end_time,
///                               particle_count, status, status_message, created_utc
///       scene_text              the scene file's text (string)
///       material_names          one string per material, in index order
///       plane_names             one string per plane, in index order
///     /frames                   attr count (frames completely written)
///       frame_000000            attrs time (s), step; datasets
///         id (N, int64)  material (N, int32)  radius (N, m)  position (N x 3, m)
///         velocity (N x 3, m/s)  angular_velocity (N x 3, rad/s)  force (N x 3, N)
///         torque (N x 3, N m)   (the last four as chosen by output.fields)
///         bonds/                (scenes with parallel bonds only) attrs intact_count, broken_count;
///                               the M intact bonds, ascending (i, j):
///           pairs (M x 2, int64)  normal (M x 3)  normal_force (M, N, > 0 in tension)
///           shear_force (M x 3, N)  twisting_moment (M, N m)  bending_moment (M x 3, N m)
///           force_magnitude (M, N)  moment_magnitude (M, N m)  tensile_stress (M, Pa)
///           shear_stress (M, Pa)   (the state a restart restores; the XDMF draws pairs as lines)
///         clumps/               (scenes with clumps only) attrs layout_version, count,
///                               template_count, integration_columns, has_body_states; the
///                               templates (template_names, template_member_count,
///                               template_member_offset, template_member_radius), per clump its
///                               record (template, first_particle, scale, position, orientation
///                               (C x 4, w x y z), velocity, angular_velocity) and exact state
///                               (centre_of_mass, body_orientation, centre_velocity,
///                               angular_momentum), and member_clump (N, int32, -1 free): what
///                               a restart restores (docs/scene-format.md#clumps-in-frames)
///         contact_history/      (runs of either backend) attrs layout_version, pair_count,
///                               wall_count; the contacts that carry state, ascending:
///           pairs (P x 2, int64)  pair_tangential_displacement (P x 3, m)
///           pair_rolling_torque (P x 3, N m, on i)  wall_particle (W, int64)  wall_plane (W,
///           int32)  wall_tangential_displacement (W x 3)  wall_rolling_torque (W x 3)
///           particle_force (N x 3, N)  particle_torque (N x 3, N m)   (the last step's, with
///                               which a restart kicks; docs/scene-format.md#contact-history-in-frames)
///         meshes/               (landings only) surface meshes and beam lines at the frame's
///                               instant, with von Mises stress where a structure carries it
///                               (layout: touchdown/io/frame_meshes.hpp)
///     /time_history             attr columns (names in order); one extendible 1-D double
///                               dataset per column, attr unit
///
/// Every frame and every history row is flushed to disk (H5Fflush) as soon as it is written,
/// and the XDMF file is rewritten (atomically, by rename) after each frame, so a run that is
/// killed leaves every frame written so far readable.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "touchdown/backend.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/frame_meshes.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::io {

inline constexpr int run_file_format_version = 1;
/// The layout of a frame's clumps group (its own version, like the meshes group's: files without
/// clumps are unchanged and the run file's format_version stays 1).
inline constexpr int clumps_layout_version = 1;
/// The layout of a frame's contact_history group (its own version: format_version stays 1).
inline constexpr int contact_history_layout_version = 1;

/// What the run file records about how it was made.
struct RunMetadata {
  std::string scene_file;
  std::string scene_text;
  std::string backend;
  std::string precision;
  int threads = 0;
  double time_step = 0.0;
  double end_time = 0.0;
  std::vector<std::string> material_names;
  std::vector<std::string> plane_names;
};

/// One column of the time history.
struct HistoryColumn {
  std::string name;
  std::string unit;
};

/// Where a run's files are.
struct RunPaths {
  std::filesystem::path hdf5;
  std::filesystem::path xdmf;
  std::filesystem::path history_csv;
};

/// The paths of the run named `stem` in folder `directory`: STEM.h5, STEM.xdmf, STEM_history.csv.
RunPaths run_paths(const std::filesystem::path& directory, const std::string& stem);

/// Writes one run. Creating it truncates existing files of the same name. Throws
/// touchdown::Error (OutputError) when a file cannot be created or written.
class RunWriter {
 public:
  RunWriter(const RunPaths& paths, const RunMetadata& metadata, const FrameFields& fields,
            std::vector<HistoryColumn> columns);
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  /// Writes one particle frame, flushes the file and rewrites the XDMF sidecar.
  void write_frame(double time, std::int64_t step, const ParticleSnapshot& snapshot);
  /// The same with the backend's bonds (Backend::read_bonds(), all of them, ascending): the frame
  /// gets the intact ones with their state and the broken count, the sidecar a line grid. An
  /// empty list writes no bonds group (a scene without bonds).
  void write_frame(double time, std::int64_t step, const ParticleSnapshot& snapshot,
                   const std::vector<BondSnapshot>& bonds);
  /// The same with surface meshes and beam lines (a landing's lander at this instant): a meshes
  /// group in the frame and one temporal collection per mesh name in the sidecar. An empty list
  /// writes no meshes group (the frame is then exactly as without meshes). Throws OutputError for
  /// a mesh with a bad name, index or stress count.
  void write_frame(double time, std::int64_t step, const ParticleSnapshot& snapshot,
                   const std::vector<BondSnapshot>& bonds, const std::vector<FrameMesh>& meshes);
  /// The same with the scene's rigid clumps: `clumps` holds the templates and
  /// integration_columns of the scene and the bodies as the backend has them now
  /// (Backend::read_clumps, each with its body_state from Backend::read_clump_body_states where
  /// the backend gives one: all bodies or none). The frame gets a clumps group; no bodies: none.
  /// Throws OutputError for a body whose template or members are not in the frame.
  void write_frame(double time, std::int64_t step, const ParticleSnapshot& snapshot,
                   const std::vector<BondSnapshot>& bonds, const std::vector<FrameMesh>& meshes,
                   const ClumpSet& clumps);
  /// The same with the contacts' state (Backend::read_contact_history: every particle's force and
  /// torque of the last step given): a contact_history group; none: no group. Throws
  /// OutputError for forces of another count than the frame's particles or a pair out of range.
  void write_frame(double time, std::int64_t step, const ParticleSnapshot& snapshot,
                   const std::vector<BondSnapshot>& bonds, const std::vector<FrameMesh>& meshes,
                   const ClumpSet& clumps, const std::optional<ContactHistory>& contact_history);
  /// Appends one time-history row (one value per column, in column order), to HDF5 and CSV.
  void append_history(const std::vector<double>& row);
  /// Records how the run ended ("completed", "interrupted", "blew_up", "failed") and closes.
  void close(const std::string& status, const std::string& message);

  const RunPaths& paths() const { return paths_; }
  std::int64_t frames_written() const;
  std::int64_t history_rows_written() const;

 private:
  struct Impl;
  RunPaths paths_;
  std::unique_ptr<Impl> impl_;
};

/// What a frame stores of the clumps now: the scene's templates and integration_columns, the
/// backend's bodies (read_clumps) with their exact state (read_clump_body_states, where the
/// backend gives one per body). Empty bodies for a scene without clumps.
ClumpSet clumps_now(const Backend& backend, const ClumpSet& scene_clumps);

/// An error while writing output (disk full, folder not writable).
class OutputError : public Error {
 public:
  using Error::Error;
};

/// One frame read back from a run file.
struct RunFrame {
  double time = 0.0;
  std::int64_t step = 0;
  std::int64_t index = 0;        ///< frame number in the file
  std::int64_t frame_count = 0;  ///< frames in the file
  ParticleArrays particles;      ///< velocities zero when the file has none
  std::vector<std::string> material_names;
  bool has_bonds = false;             ///< the frame has a bonds group
  std::vector<BondSnapshot> bonds;    ///< its intact bonds with their state, ascending (i, j)
  std::int64_t broken_bonds = 0;      ///< bonds broken by the time of the frame
  std::vector<FrameMesh> meshes;      ///< the frame's meshes group (empty without one)
  /// The frame's clumps group (false in files without one: every file written before clumps
  /// were stored, and every run without clumps).
  bool has_clumps = false;
  /// Its templates (by name, in the run's order), integration_columns and the bodies: records
  /// with their body_state where the file has them (has_body_states).
  ClumpSet clumps;
  std::vector<std::int32_t> member_clump;  ///< per particle: its clump, -1 for a free sphere
  /// The frame's contact_history group (none in files written before run files kept it, and
  /// from backends without it), indices of the frame, `source` "FILE, frame K".
  std::optional<ContactHistory> contact_history;
};

/// Reads frame `index` of a run file (negative: from the end, -1 = last). Throws OutputError
/// naming the file and what is wrong (missing, not a touchdown run, no such frame).
RunFrame read_run_frame(const std::filesystem::path& path, std::int64_t index);

/// The metadata of a run file (the /metadata group).
struct RunInfo {
  std::string status;  ///< running (never closed: killed), completed, interrupted, blew_up, failed
  std::string status_message;
  std::string touchdown_version;
  std::string git_revision;
  std::string backend;
  std::string precision;
  std::int64_t threads = 0;
  std::string scene_file;
  std::string scene_text;
  double time_step = 0.0;
  double end_time = 0.0;
  std::int64_t frame_count = 0;
  std::vector<std::string> material_names;
  std::vector<std::string> plane_names;
};
RunInfo read_run_info(const std::filesystem::path& path);

/// Reads the whole time history: column names and values (values[c][row]).
struct RunHistory {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;
};
RunHistory read_run_history(const std::filesystem::path& path);

}  // namespace touchdown::io
