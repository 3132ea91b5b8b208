#include "output/writers.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "verify/verify.h"

namespace towr {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ----------------------------------------------------------------------------------------
// Formatting

/// printf("%.9g") without the locale: std::to_chars is specified to produce the same text.
void AppendNumber(std::string& out, double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 9);
  out.append(buf, res.ptr);
}

void AppendRow(std::string& out, const std::vector<double>& values) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    AppendNumber(out, values[i]);
  }
  out += '\n';
}

void AppendHeader(std::string& out, const std::vector<std::string>& cols) {
  for (size_t i = 0; i < cols.size(); ++i) {
    if (i > 0) out += ',';
    out += cols[i];
  }
  out += '\n';
}

// ----------------------------------------------------------------------------------------
// Reading

std::string ReadFileOrThrow(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot open '" + path + "': " + std::strerror(errno));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read '" + path + "'");
  return ss.str();
}

std::string Trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  while (true) {
    size_t comma = line.find(',', start);
    if (comma == std::string::npos) {
      fields.push_back(Trim(line.substr(start)));
      return fields;
    }
    fields.push_back(Trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

/// A CSV file split into a header and rows of fields; knows its name for messages.
class CsvTable {
 public:
  CsvTable(const std::string& text, const std::string& name) : name_(name) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(line);
    }
    while (!lines.empty() && Trim(lines.back()).empty()) lines.pop_back();
    if (lines.empty()) throw std::runtime_error(name_ + ", line 1: empty file, expected a header row");
    header_ = SplitFields(lines[0]);
    for (size_t c = 0; c < header_.size(); ++c) {
      if (header_[c].empty()) Fail(1, "empty column name in field " + std::to_string(c + 1));
      if (!index_.emplace(header_[c], c).second) Fail(1, "duplicated column '" + header_[c] + "'");
    }
    for (size_t l = 1; l < lines.size(); ++l) {
      const int line_no = static_cast<int>(l) + 1;
      if (Trim(lines[l]).empty()) {
        Fail(line_no, "expected " + std::to_string(header_.size()) + " fields, got an empty line");
      }
      std::vector<std::string> fields = SplitFields(lines[l]);
      if (fields.size() != header_.size()) {
        Fail(line_no, "expected " + std::to_string(header_.size()) + " fields, got " +
                          std::to_string(fields.size()));
      }
      rows_.push_back(std::move(fields));
    }
  }

  const std::vector<std::string>& header() const { return header_; }
  size_t NumRows() const { return rows_.size(); }
  bool Has(const std::string& col) const { return index_.count(col) > 0; }

  /// Column index of a required column.
  size_t Column(const std::string& col) const {
    auto it = index_.find(col);
    if (it == index_.end()) Fail(1, "missing required column '" + col + "'");
    return it->second;
  }

  const std::string& Field(size_t row, size_t col) const { return rows_[row][col]; }

  double Number(size_t row, size_t col) const {
    const std::string& f = rows_[row][col];
    double v = 0;
    const char* first = f.data();
    const char* last = f.data() + f.size();
    auto res = std::from_chars(first, last, v, std::chars_format::general);
    if (f.empty() || res.ec != std::errc() || res.ptr != last) {
      FailAt(row, col, "'" + f + "' is not a number");
    }
    return v;
  }

  bool Flag(size_t row, size_t col) const {
    double v = Number(row, col);
    if (v != 0.0 && v != 1.0) FailAt(row, col, "'" + rows_[row][col] + "' is not 0 or 1");
    return v == 1.0;
  }

  int NonNegativeInt(size_t row, size_t col) const {
    double v = Number(row, col);
    if (!(v >= 0) || v != std::floor(v) || v > std::numeric_limits<int>::max()) {
      FailAt(row, col, "'" + rows_[row][col] + "' is not a non-negative integer");
    }
    return static_cast<int>(v);
  }

  [[noreturn]] void FailAt(size_t row, size_t col, const std::string& what) const {
    throw std::runtime_error(name_ + ", line " + std::to_string(row + 2) + ", column '" +
                             header_[col] + "': " + what);
  }

 private:
  [[noreturn]] void Fail(int line_no, const std::string& what) const {
    throw std::runtime_error(name_ + ", line " + std::to_string(line_no) + ": " + what);
  }

  std::string name_;
  std::vector<std::string> header_;
  std::map<std::string, size_t> index_;
  std::vector<std::vector<std::string>> rows_;
};

const std::vector<std::string>& PhaseColumns() {
  static const std::vector<std::string> kCols = {"foot",  "phase", "contact",    "t_start",
                                                 "t_end", "foothold_x", "foothold_y",
                                                 "foothold_z"};
  return kCols;
}

// ----------------------------------------------------------------------------------------
// JSON

Json Num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

[[noreturn]] void JsonFail(const std::string& file, const std::string& key,
                           const std::string& what) {
  throw std::runtime_error(file + ": key '" + key + "': " + what);
}

const Json& Key(const Json& obj, const std::string& key, const std::string& file,
                const std::string& prefix) {
  auto it = obj.find(key);
  if (it == obj.end()) JsonFail(file, prefix + key, "missing");
  return *it;
}

double GetNumber(const Json& obj, const std::string& key, const std::string& file,
                 const std::string& prefix = "") {
  const Json& v = Key(obj, key, file, prefix);
  if (v.is_null()) return kNaN;
  if (!v.is_number()) JsonFail(file, prefix + key, "expected a number, got " + v.dump());
  return v.get<double>();
}

int GetInt(const Json& obj, const std::string& key, const std::string& file,
           const std::string& prefix = "") {
  const Json& v = Key(obj, key, file, prefix);
  if (!v.is_number_integer()) JsonFail(file, prefix + key, "expected an integer, got " + v.dump());
  return v.get<int>();
}

bool GetBool(const Json& obj, const std::string& key, const std::string& file,
             const std::string& prefix = "") {
  const Json& v = Key(obj, key, file, prefix);
  if (!v.is_boolean()) JsonFail(file, prefix + key, "expected true or false, got " + v.dump());
  return v.get<bool>();
}

std::string GetString(const Json& obj, const std::string& key, const std::string& file,
                      const std::string& prefix = "") {
  const Json& v = Key(obj, key, file, prefix);
  if (!v.is_string()) JsonFail(file, prefix + key, "expected a string, got " + v.dump());
  return v.get<std::string>();
}

}  // namespace

// ------------------------------------------------------------------------------------------

void WriteFileAtomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw std::runtime_error("cannot write '" + tmp + "': " + std::strerror(errno));
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      const int err = errno;
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write '" + tmp + "': " + std::strerror(err));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " +
                             std::strerror(err));
  }
}

std::string TrajectoryToCsv(const Trajectory& traj) {
  const bool with_cop = !traj.samples.empty() && traj.samples.front().has_cop;
  const bool with_zmp = !traj.samples.empty() && traj.samples.front().has_zmp;
  const std::vector<std::string> cols = TrajectoryColumns(traj.foot_names, with_cop, with_zmp);
  std::string out;
  out.reserve(cols.size() * 14 * (traj.samples.size() + 1));
  AppendHeader(out, cols);
  std::vector<double> row;
  row.reserve(cols.size());
  for (const auto& s : traj.samples) {
    if (s.feet.size() != traj.foot_names.size()) {
      throw std::invalid_argument("TrajectoryToCsv: sample at t = " + std::to_string(s.t) +
                                  " has " + std::to_string(s.feet.size()) + " feet, expected " +
                                  std::to_string(traj.foot_names.size()));
    }
    row.clear();
    row.push_back(s.t);
    for (const Eigen::Vector3d* v : {&s.base_pos, &s.base_rpy, &s.base_lin_vel, &s.base_ang_vel,
                                     &s.base_lin_acc, &s.base_ang_acc}) {
      row.insert(row.end(), v->data(), v->data() + 3);
    }
    for (const auto& f : s.feet) {
      for (const Eigen::Vector3d* v : {&f.pos, &f.vel, &f.force}) {
        row.insert(row.end(), v->data(), v->data() + 3);
      }
      row.push_back(f.contact ? 1.0 : 0.0);
    }
    if (with_cop) {
      row.push_back(s.cop.x());
      row.push_back(s.cop.y());
    }
    if (with_zmp) {
      row.push_back(s.zmp.x());
      row.push_back(s.zmp.y());
    }
    AppendRow(out, row);
  }
  return out;
}

std::string PhasesToCsv(const Trajectory& traj) {
  std::string out;
  AppendHeader(out, PhaseColumns());
  for (const auto& p : traj.phases) {
    if (p.foot < 0 || p.foot >= static_cast<int>(traj.foot_names.size())) {
      throw std::out_of_range("PhasesToCsv: foot index " + std::to_string(p.foot) +
                              " has no name (" + std::to_string(traj.foot_names.size()) +
                              " feet)");
    }
    out += traj.foot_names[p.foot];
    out += ',' + std::to_string(p.index) + ',' + (p.contact ? "1" : "0") + ',';
    AppendNumber(out, p.t_start);
    out += ',';
    AppendNumber(out, p.t_end);
    for (int k = 0; k < 3; ++k) {
      out += ',';
      if (p.contact) AppendNumber(out, p.foothold[k]);
    }
    out += '\n';
  }
  return out;
}

std::string SummaryToJson(const SolveSummary& s, const VerifyReport* v) {
  Json j;
  j["status"] = s.status;
  j["converged"] = s.converged;
  j["iterations"] = s.iterations;
  j["objective"] = Num(s.objective);
  j["solve_time_s"] = Num(s.solve_time_s);
  j["n_variables"] = s.n_variables;
  j["n_constraints"] = s.n_constraints;
  j["max_constraint_violation"] = Num(s.max_constraint_violation);
  j["n_jacobian_nonzeros"] = s.n_jacobian_nonzeros;
  j["eval_time_s"] = Num(s.eval_time_s);
  j["formulation"] = s.formulation;
  j["robot"] = s.robot;
  j["terrain"] = s.terrain;
  j["towr_cli_version"] = s.towr_cli_version;
  j["ipopt_version"] = s.ipopt_version;
  j["message"] = s.message;
  Json solves = Json::array();
  for (const SolveStageSummary& stage : s.solves) {
    Json e;
    e["stage"] = stage.stage;
    e["status"] = stage.status;
    e["iterations"] = stage.iterations;
    e["solve_time_s"] = Num(stage.solve_time_s);
    e["n_constraints"] = stage.n_constraints;
    e["n_jacobian_nonzeros"] = stage.n_jacobian_nonzeros;
    solves.push_back(std::move(e));
  }
  j["solves"] = std::move(solves);
  if (v == nullptr) {
    j["verify"] = nullptr;
  } else {
    Json r;
    r["passed"] = v->passed;
    r["failures"] = v->failures;
    r["n_samples"] = v->n_samples;
    r["lin_residual_rms"] = Num(v->lin_residual_rms);
    r["lin_residual_max"] = Num(v->lin_residual_max);
    r["ang_residual_rms"] = Num(v->ang_residual_rms);
    r["ang_residual_max"] = Num(v->ang_residual_max);
    r["max_penetration"] = Num(v->max_penetration);
    r["max_penetration_t"] = Num(v->max_penetration_t);
    r["max_penetration_foot"] = v->max_penetration_foot;
    r["max_pulling_force"] = Num(v->max_pulling_force);
    r["max_friction_violation"] = Num(v->max_friction_violation);
    r["max_normal_force_excess"] = Num(v->max_normal_force_excess);
    r["max_swing_force"] = Num(v->max_swing_force);
    r["max_stance_slip"] = Num(v->max_stance_slip);
    r["max_stance_height_error"] = Num(v->max_stance_height_error);
    r["max_range_of_motion_violation"] = Num(v->max_range_of_motion_violation);
    r["goal_error"] = Num(v->goal_error);
    r["omega_inconsistency"] = Num(v->omega_inconsistency);
    r["acceleration_inconsistency"] = Num(v->acceleration_inconsistency);
    r["sim_pos_drift"] = Num(v->sim_pos_drift);
    r["sim_rot_drift"] = Num(v->sim_rot_drift);
    j["verify"] = std::move(r);
  }
  return j.dump(2) + "\n";
}

Trajectory ReadTrajectoryCsv(const std::string& path) {
  return ParseTrajectoryCsv(ReadFileOrThrow(path), path);
}

Trajectory ParseTrajectoryCsv(const std::string& text, const std::string& display_name) {
  const CsvTable table(text, display_name);
  Trajectory traj;
  static const std::string kContact = "_contact";
  for (const auto& col : table.header()) {
    if (col.size() > kContact.size() &&
        col.compare(col.size() - kContact.size(), kContact.size(), kContact) == 0) {
      traj.foot_names.push_back(col.substr(0, col.size() - kContact.size()));
    }
  }
  const bool with_cop = table.Has("cop_x");
  const bool with_zmp = table.Has("zmp_x");
  const std::vector<std::string> cols = TrajectoryColumns(traj.foot_names, with_cop, with_zmp);
  std::vector<size_t> idx;
  idx.reserve(cols.size());
  for (const auto& c : cols) idx.push_back(table.Column(c));

  const size_t n_feet = traj.foot_names.size();
  traj.samples.resize(table.NumRows());
  for (size_t r = 0; r < table.NumRows(); ++r) {
    TrajectorySample& s = traj.samples[r];
    size_t k = 0;
    auto next = [&]() { return table.Number(r, idx[k++]); };
    auto next3 = [&](Eigen::Vector3d& v) {
      for (int i = 0; i < 3; ++i) v[i] = next();
    };
    s.t = next();
    next3(s.base_pos);
    next3(s.base_rpy);
    next3(s.base_lin_vel);
    next3(s.base_ang_vel);
    next3(s.base_lin_acc);
    next3(s.base_ang_acc);
    s.feet.resize(n_feet);
    for (auto& f : s.feet) {
      next3(f.pos);
      next3(f.vel);
      next3(f.force);
      f.contact = table.Flag(r, idx[k++]);
    }
    s.has_cop = with_cop;
    if (with_cop) {
      s.cop.x() = next();
      s.cop.y() = next();
    }
    s.has_zmp = with_zmp;
    if (with_zmp) {
      s.zmp.x() = next();
      s.zmp.y() = next();
    }
  }
  return traj;
}

std::vector<PhaseRecord> ReadPhasesCsv(const std::string& path,
                                       const std::vector<std::string>& foot_names) {
  return ParsePhasesCsv(ReadFileOrThrow(path), path, foot_names);
}

std::vector<PhaseRecord> ParsePhasesCsv(const std::string& text, const std::string& display_name,
                                        const std::vector<std::string>& foot_names) {
  const CsvTable table(text, display_name);
  std::vector<size_t> idx;
  for (const auto& c : PhaseColumns()) idx.push_back(table.Column(c));
  std::vector<PhaseRecord> phases(table.NumRows());
  for (size_t r = 0; r < table.NumRows(); ++r) {
    PhaseRecord& p = phases[r];
    const std::string& name = table.Field(r, idx[0]);
    p.foot = -1;
    for (size_t i = 0; i < foot_names.size(); ++i) {
      if (foot_names[i] == name) p.foot = static_cast<int>(i);
    }
    if (p.foot < 0) {
      std::string known;
      for (const auto& n : foot_names) known += (known.empty() ? "" : ", ") + n;
      table.FailAt(r, idx[0], "unknown foot '" + name + "' (feet: " + known + ")");
    }
    p.index = table.NonNegativeInt(r, idx[1]);
    p.contact = table.Flag(r, idx[2]);
    p.t_start = table.Number(r, idx[3]);
    p.t_end = table.Number(r, idx[4]);
    for (int k = 0; k < 3; ++k) {
      const size_t c = idx[5 + k];
      if (!p.contact && table.Field(r, c).empty()) {
        p.foothold[k] = 0.0;  // swing: no foothold
      } else {
        p.foothold[k] = table.Number(r, c);
      }
    }
  }
  return phases;
}

SolveSummary ReadSummaryJson(const std::string& path, VerifyReport* verify) {
  const std::string text = ReadFileOrThrow(path);
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(path + ": expected a JSON object");
  SolveSummary s;
  s.status = GetString(j, "status", path);
  s.converged = GetBool(j, "converged", path);
  s.iterations = GetInt(j, "iterations", path);
  s.objective = GetNumber(j, "objective", path);
  s.solve_time_s = GetNumber(j, "solve_time_s", path);
  s.n_variables = GetInt(j, "n_variables", path);
  s.n_constraints = GetInt(j, "n_constraints", path);
  s.max_constraint_violation = GetNumber(j, "max_constraint_violation", path);
  // Added after the first results were written: optional when reading.
  if (j.contains("n_jacobian_nonzeros")) s.n_jacobian_nonzeros = GetInt(j, "n_jacobian_nonzeros", path);
  s.eval_time_s = j.contains("eval_time_s") ? GetNumber(j, "eval_time_s", path) : kNaN;
  s.formulation = GetString(j, "formulation", path);
  s.robot = GetString(j, "robot", path);
  s.terrain = GetString(j, "terrain", path);
  s.towr_cli_version = GetString(j, "towr_cli_version", path);
  s.ipopt_version = GetString(j, "ipopt_version", path);
  s.message = GetString(j, "message", path);
  if (const auto found = j.find("solves"); found != j.end()) {  // session 21: optional
    const Json& solves = *found;
    if (!solves.is_array()) JsonFail(path, "solves", "expected an array of objects");
    for (size_t k = 0; k < solves.size(); ++k) {
      const Json& e = solves[k];
      const std::string at = "solves[" + std::to_string(k) + "]";
      if (!e.is_object()) JsonFail(path, at, "expected an object");
      const std::string prefix = at + ".";
      SolveStageSummary stage;
      stage.stage = GetString(e, "stage", path, prefix);
      stage.status = GetString(e, "status", path, prefix);
      stage.iterations = GetInt(e, "iterations", path, prefix);
      stage.solve_time_s = GetNumber(e, "solve_time_s", path, prefix);
      stage.n_constraints = GetInt(e, "n_constraints", path, prefix);
      stage.n_jacobian_nonzeros = GetInt(e, "n_jacobian_nonzeros", path, prefix);
      s.solves.push_back(std::move(stage));
    }
  }

  if (verify != nullptr) {
    const Json& r = Key(j, "verify", path, "");
    if (r.is_object()) {
      const std::string p = "verify.";
      VerifyReport& v = *verify;
      v.passed = GetBool(r, "passed", path, p);
      const Json& failures = Key(r, "failures", path, p);
      if (!failures.is_array()) JsonFail(path, p + "failures", "expected an array of strings");
      v.failures.clear();
      for (const auto& f : failures) {
        if (!f.is_string()) JsonFail(path, p + "failures", "expected an array of strings");
        v.failures.push_back(f.get<std::string>());
      }
      v.n_samples = GetInt(r, "n_samples", path, p);
      v.lin_residual_rms = GetNumber(r, "lin_residual_rms", path, p);
      v.lin_residual_max = GetNumber(r, "lin_residual_max", path, p);
      v.ang_residual_rms = GetNumber(r, "ang_residual_rms", path, p);
      v.ang_residual_max = GetNumber(r, "ang_residual_max", path, p);
      v.max_penetration = GetNumber(r, "max_penetration", path, p);
      v.max_penetration_t = GetNumber(r, "max_penetration_t", path, p);
      v.max_penetration_foot = GetString(r, "max_penetration_foot", path, p);
      v.max_pulling_force = GetNumber(r, "max_pulling_force", path, p);
      v.max_friction_violation = GetNumber(r, "max_friction_violation", path, p);
      v.max_normal_force_excess = GetNumber(r, "max_normal_force_excess", path, p);
      v.max_swing_force = GetNumber(r, "max_swing_force", path, p);
      v.max_stance_slip = GetNumber(r, "max_stance_slip", path, p);
      v.max_stance_height_error = GetNumber(r, "max_stance_height_error", path, p);
      v.max_range_of_motion_violation = GetNumber(r, "max_range_of_motion_violation", path, p);
      v.goal_error = GetNumber(r, "goal_error", path, p);
      v.omega_inconsistency = GetNumber(r, "omega_inconsistency", path, p);
      if (r.contains("acceleration_inconsistency"))  // added 2026-12-13; optional when read
        v.acceleration_inconsistency = GetNumber(r, "acceleration_inconsistency", path, p);
      v.sim_pos_drift = GetNumber(r, "sim_pos_drift", path, p);
      v.sim_rot_drift = GetNumber(r, "sim_rot_drift", path, p);
    } else if (!r.is_null()) {
      JsonFail(path, "verify", "expected an object or null");
    }
  }
  return s;
}

}  // namespace towr
