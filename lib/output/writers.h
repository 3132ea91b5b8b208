#pragma once
#include <string>
#include <vector>

#include "output/summary.h"
#include "output/trajectory.h"

namespace towr {

struct VerifyReport;  // verify/verify.h

/// Writes `content` to `path` atomically: first to `path + ".tmp.<pid>"`, then std::rename.
/// An interrupted run never leaves a half-written file under `path`. No fsync.
/// Throws std::runtime_error (naming the path and the system error) on failure; the temporary
/// file is removed in that case.
void WriteFileAtomic(const std::string& path, const std::string& content);

/// trajectory.csv text: header row TrajectoryColumns(traj.foot_names, with_cop) where
/// with_cop = the first sample has_cop; one row per sample; numbers as printf "%.9g"
/// (locale independent, deterministic); contact as 0/1; '\n' line ends.
/// Throws std::invalid_argument if a sample's foot count differs from foot_names.
std::string TrajectoryToCsv(const Trajectory& traj);

/// phases.csv text: foot,phase,contact,t_start,t_end,foothold_x,foothold_y,foothold_z
/// (foot = name, contact 0/1, foothold fields empty for swing phases).
/// Throws std::out_of_range if a record's foot index has no name.
std::string PhasesToCsv(const Trajectory& traj);

/// summary.json text (2-space indent, keys in the order of SolveSummary, then "verify").
/// The "verify" object holds every field of VerifyReport (failures as an array of strings);
/// "verify" is null if `verify` is nullptr. NaN and infinities are written as null.
std::string SummaryToJson(const SolveSummary& summary, const VerifyReport* verify);

/// Reads trajectory.csv. Foot names are inferred from the `*_contact` columns in order;
/// cop is read if a `cop_x` column exists, zmp if `zmp_x` does. Columns are found by name
/// (order free, extra columns ignored). Throws std::runtime_error naming the file, line and
/// column on malformed input (wrong field count, a field that is not a number, a missing or
/// duplicated column).
Trajectory ReadTrajectoryCsv(const std::string& path);
/// Same from text; `display_name` is used in messages.
Trajectory ParseTrajectoryCsv(const std::string& text, const std::string& display_name);

/// Reads phases.csv; foot names are mapped to indices in `foot_names`. Throws
/// std::runtime_error (file, line, column) on malformed input or an unknown foot name.
std::vector<PhaseRecord> ReadPhasesCsv(const std::string& path,
                                       const std::vector<std::string>& foot_names);
std::vector<PhaseRecord> ParsePhasesCsv(const std::string& text, const std::string& display_name,
                                        const std::vector<std::string>& foot_names);

/// Reads summary.json (null numbers become NaN). If `verify` is not null and the file has a
/// verify object, it is filled as well. Throws std::runtime_error naming the file and key.
SolveSummary ReadSummaryJson(const std::string& path, VerifyReport* verify = nullptr);

}  // namespace towr
