#pragma once
/// \file
/// The landing file of a run with a lander (docs/landing.md#output): an HDF5 file and a CSV copy
/// of the landing time series, beside the run's particle file. Layout (format "touchdown-landing",
/// version 1):
///
///     /                 attrs format = "touchdown-landing", format_version = 1
///     /metadata         attrs scene_file, fidelity, status ("running" until closed),
///                       status_message, and any others given
///     /time_series      attr columns (names in order); one extendible 1-D double dataset per
///                       column, attr unit
///     /summary          attrs: peaks, depths, strokes (closed runs)
///     /ledger           attrs: E0..E4, E4/E0, the soil-side measurement, closure and the
///                       instant (closed runs); /ledger_final the same at the last step
///
/// Columns may be added within version 1 (the struts' strut{k}_force, total_strut_force and
/// strut_contacts and the summary's peak_strut{k}_force were, then the legs' buffer{k}_force and
/// cabin{k}_force... with peak_buffer{k}_force and peak_cabin{k}_force): readers find a column by name in
/// /time_series's `columns` (and the CSV's header), never by position; a renamed or removed
/// column or a changed layout raises format_version.
///
/// Every row is flushed as it is written (a killed run keeps its rows), the summary and the
/// ledgers are written when the run ends (completed, interrupted or blown up).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "touchdown/io/run_file.hpp"

namespace touchdown::io {

inline constexpr int landing_file_format_version = 1;

struct LandingPaths {
  std::filesystem::path hdf5;    ///< STEM_landing.h5
  std::filesystem::path csv;     ///< STEM_landing.csv (the time series)
  std::filesystem::path ledger;  ///< STEM_ledger.csv (quantity, value, unit)
};
LandingPaths landing_paths(const std::filesystem::path& directory, const std::string& stem);

/// A named scalar with its unit, for the summary and ledger groups.
struct LandingValue {
  std::string name;
  double value = 0.0;
  std::string unit;
};

class LandingWriter {
 public:
  /// Creates (truncates) the files. `metadata`: string attributes of /metadata. Throws OutputError.
  LandingWriter(const LandingPaths& paths, std::vector<HistoryColumn> columns,
                const std::vector<std::pair<std::string, std::string>>& metadata);
  ~LandingWriter();
  LandingWriter(const LandingWriter&) = delete;
  LandingWriter& operator=(const LandingWriter&) = delete;

  void append(const std::vector<double>& row);
  /// Writes a group of attributes (e.g. "summary", "ledger") and the same values to the ledger
  /// CSV under that group's name. String attributes in `labels`.
  void write_group(const std::string& group, const std::vector<LandingValue>& values,
                   const std::vector<std::pair<std::string, std::string>>& labels = {});
  void close(const std::string& status, const std::string& message);
  std::int64_t rows_written() const;
  const LandingPaths& paths() const { return paths_; }

 private:
  struct Impl;
  LandingPaths paths_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace touchdown::io
