#include "compare/compare.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "output/writers.h"
#include "problem/input_error.h"
#include "verify/verify.h"

namespace towr {
namespace {

namespace fs = std::filesystem;

std::string Trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return s.substr(b, e - b);
}

/// A CSV file as text fields (no quoting: the result files never quote).
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int Column(const std::string& name) const {
    for (size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return static_cast<int>(c);
    }
    return -1;
  }
};

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) fields.push_back(Trim(f));
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

TextTable ReadTable(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, 0, "", "cannot open the file");
  TextTable table;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (Trim(line).empty()) continue;
    std::vector<std::string> fields = Split(line);
    if (line_no == 1) {
      table.header = std::move(fields);
      continue;
    }
    if (fields.size() != table.header.size()) {
      throw InputError(path.string(), line_no, 1, "",
                       "expected " + std::to_string(table.header.size()) + " fields, got " +
                           std::to_string(fields.size()));
    }
    table.rows.push_back(std::move(fields));
  }
  if (table.header.empty()) throw InputError(path.string(), 1, 1, "", "empty file, expected a header row");
  return table;
}

bool ParseNumber(const std::string& s, double& v) {
  if (s.empty()) return false;
  if (s == "nan" || s == "NaN" || s == "-nan") {
    v = std::nan("");
    return true;
  }
  auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

class Comparer {
 public:
  Comparer(const CompareOptions& options, CompareReport& report)
      : options_(options), report_(report) {}

  /// Compares two CSV tables column by column (by name) and row by row (by index).
  void Tables(const std::string& file, const TextTable& result, const TextTable& golden) {
    for (const std::string& col : golden.header) {
      if (result.Column(col) < 0) report_.mismatches.push_back(file + ": column '" + col + "' of the golden is missing");
    }
    for (const std::string& col : result.header) {
      if (golden.Column(col) < 0) report_.mismatches.push_back(file + ": column '" + col + "' is not in the golden");
    }
    if (result.rows.size() != golden.rows.size()) {
      report_.mismatches.push_back(file + ": " + std::to_string(result.rows.size()) +
                                   " rows, golden has " + std::to_string(golden.rows.size()));
    }
    const size_t n_rows = std::min(result.rows.size(), golden.rows.size());
    std::map<std::string, size_t> stat_index;
    for (size_t gc = 0; gc < golden.header.size(); ++gc) {
      const std::string& name = golden.header[gc];
      const int rc = result.Column(name);
      if (rc < 0) continue;
      const Tolerance tol = ToleranceFor(options_.columns, name);
      for (size_t r = 0; r < n_rows; ++r) {
        const std::string& a = result.rows[r][static_cast<size_t>(rc)];
        const std::string& g = golden.rows[r][gc];
        double va = 0, vg = 0;
        double diff = 0, allowed = 0;
        bool differs = false;
        if (ParseNumber(a, va) && ParseNumber(g, vg)) {
          allowed = tol.atol + tol.rtol * std::abs(vg);
          if (std::isnan(va) || std::isnan(vg)) {
            differs = std::isnan(va) != std::isnan(vg);
            diff = differs ? INFINITY : 0;
          } else {
            diff = std::abs(va - vg);
            differs = !(diff <= allowed);
          }
        } else {
          differs = a != g;
          diff = differs ? INFINITY : 0;
        }
        if (!differs) continue;
        ++report_.n_cell_differences;
        const int line = static_cast<int>(r) + 2;
        if (static_cast<int>(report_.first_cells.size()) < options_.max_reported) {
          report_.first_cells.push_back(
              {file, line, RowLabel(result, r), name, a, g, diff, allowed});
        }
        auto [it, inserted] = stat_index.emplace(name, report_.columns.size());
        if (inserted) report_.columns.push_back({file, name, 0, 0, 0, 0});
        ColumnDifference& s = report_.columns[it->second];
        ++s.count;
        if (s.count == 1 || diff > s.max_abs_diff) {
          s.max_abs_diff = diff;
          s.max_line = line;
          s.allowed_at_max = allowed;
        }
      }
    }
  }

  void Summaries(const fs::path& result_file, const fs::path& golden_file) {
    VerifyReport rv, gv;
    rv.n_samples = gv.n_samples = -1;  // stays -1 when there is no verify block
    const SolveSummary r = ReadSummary(result_file, &rv);
    const SolveSummary g = ReadSummary(golden_file, &gv);
    auto text = [&](const char* key, const std::string& a, const std::string& b) {
      if (a != b) Mismatch(key, a, b);
    };
    text("status", r.status, g.status);
    text("converged", r.converged ? "true" : "false", g.converged ? "true" : "false");
    text("formulation", r.formulation, g.formulation);
    text("robot", r.robot, g.robot);
    text("terrain", r.terrain, g.terrain);
    text("n_variables", std::to_string(r.n_variables), std::to_string(g.n_variables));
    text("n_constraints", std::to_string(r.n_constraints), std::to_string(g.n_constraints));
    const auto verdict = [](const VerifyReport& v) {
      return v.n_samples < 0 ? std::string("none") : v.passed ? "pass" : "FAIL";
    };
    text("verify.passed", verdict(rv), verdict(gv));
    const double margin =
        std::max<double>(options_.iterations_abs, options_.iterations_rel * g.iterations);
    if (std::abs(r.iterations - g.iterations) > margin) {
      report_.mismatches.push_back("summary.json: iterations " + std::to_string(r.iterations) +
                                   ", golden " + std::to_string(g.iterations) + " (margin " +
                                   Num(margin) + ")");
    }
    const double allowed = options_.objective.atol + options_.objective.rtol * std::abs(g.objective);
    const double diff = std::abs(r.objective - g.objective);
    if (!(diff <= allowed) && !(std::isnan(r.objective) && std::isnan(g.objective))) {
      report_.mismatches.push_back("summary.json: objective " + Num(r.objective) + ", golden " +
                                   Num(g.objective) + " (|diff| " + Num(diff) + " > allowed " +
                                   Num(allowed) + ")");
    }
  }

 private:
  static std::string RowLabel(const TextTable& t, size_t r) {
    const int tc = t.Column("t");
    if (tc >= 0) return "t = " + t.rows[r][static_cast<size_t>(tc)];
    const int fc = t.Column("foot"), pc = t.Column("phase");
    if (fc >= 0 && pc >= 0) {
      return t.rows[r][static_cast<size_t>(fc)] + " phase " + t.rows[r][static_cast<size_t>(pc)];
    }
    return "row " + std::to_string(r + 1);
  }

  static SolveSummary ReadSummary(const fs::path& file, VerifyReport* verify) {
    try {
      return ReadSummaryJson(file.string(), verify);
    } catch (const std::runtime_error& e) {
      throw InputError("", 0, 0, "", e.what());
    }
  }

  void Mismatch(const std::string& key, const std::string& a, const std::string& b) {
    report_.mismatches.push_back("summary.json: " + key + " '" + a + "', golden '" + b + "'");
  }

  const CompareOptions& options_;
  CompareReport& report_;
};

}  // namespace

CompareOptions::CompareOptions() : columns(DefaultColumnTolerances()) {}

std::vector<ColumnTolerance> DefaultColumnTolerances() {
  constexpr double kPos = 2e-3;    // [m]
  constexpr double kAngle = 2e-3;  // [rad]
  constexpr double kVel = 1e-2;    // [m/s], [rad/s]
  return {
      {"t", {1e-6, 0}},                 // [s] the sample grid
      {"*_contact", {0, 0}},            // contact flags exactly
      {"contact", {0, 0}},              // phases.csv
      {"phase", {0, 0}},
      {"t_start", {1e-3, 0}},           // [s] phase boundaries
      {"t_end", {1e-3, 0}},
      {"foothold_?", {kPos, 0}},
      {"base_roll", {kAngle, 0}},
      {"base_pitch", {kAngle, 0}},
      {"base_yaw", {kAngle, 0}},
      {"base_v?", {kVel, 0}},
      {"base_wd?", {5e-2, 2e-2}},       // [rad/s^2]
      {"base_w?", {kVel, 0}},
      {"base_a?", {5e-2, 2e-2}},        // [m/s^2]
      {"*_f?", {1.0, 1e-2}},            // [N] foot forces
      {"*_v?", {kVel, 0}},              // foot velocities
      {"*_x", {kPos, 0}},               // base, foot and CoP positions
      {"*_y", {kPos, 0}},
      {"*_z", {kPos, 0}},
  };
}

bool GlobMatch(const std::string& pattern, const std::string& name) {
  // Iterative '*' backtracking.
  size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++p;
      ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

Tolerance ToleranceFor(const std::vector<ColumnTolerance>& columns, const std::string& column) {
  for (const ColumnTolerance& c : columns) {
    if (GlobMatch(c.pattern, column)) return c.tol;
  }
  return {};
}

ColumnTolerance ParseColumnTolerance(const std::string& text) {
  const size_t eq = text.find('=');
  const std::string expected =
      "expected PATTERN=ATOL or PATTERN=ATOL,RTOL (e.g. 'base_z=1e-3' or '*_f?=2,0.01'), got '" +
      text + "'";
  if (eq == std::string::npos || eq == 0) throw std::invalid_argument(expected);
  ColumnTolerance c;
  c.pattern = text.substr(0, eq);
  const std::string values = text.substr(eq + 1);
  const size_t comma = values.find(',');
  auto number = [&](const std::string& s) {
    double v = 0;
    if (!ParseNumber(Trim(s), v) || !(v >= 0) || std::isinf(v)) throw std::invalid_argument(expected);
    return v;
  };
  c.tol.atol = number(values.substr(0, comma));
  if (comma != std::string::npos) c.tol.rtol = number(values.substr(comma + 1));
  return c;
}

CompareReport CompareResultDirs(const std::string& dir, const std::string& golden_dir,
                                const CompareOptions& options) {
  std::error_code ec;
  for (const std::string& d : {dir, golden_dir}) {
    if (!fs::is_directory(d, ec)) throw InputError(d, 0, 0, "", "no such result directory");
  }
  for (const std::string& d : {dir, golden_dir}) {
    for (const char* f : {"trajectory.csv", "phases.csv", "summary.json"}) {
      if (!fs::is_regular_file(fs::path(d) / f, ec)) {
        throw InputError((fs::path(d) / f).string(), 0, 0, "", "missing");
      }
    }
  }
  CompareReport report;
  Comparer cmp(options, report);
  const TextTable traj = ReadTable(fs::path(dir) / "trajectory.csv");
  const TextTable traj_golden = ReadTable(fs::path(golden_dir) / "trajectory.csv");
  report.trajectory_rows = static_cast<int>(traj_golden.rows.size());
  report.trajectory_columns = static_cast<int>(traj_golden.header.size());
  cmp.Tables("trajectory.csv", traj, traj_golden);
  const TextTable phases = ReadTable(fs::path(dir) / "phases.csv");
  const TextTable phases_golden = ReadTable(fs::path(golden_dir) / "phases.csv");
  report.phase_rows = static_cast<int>(phases_golden.rows.size());
  cmp.Tables("phases.csv", phases, phases_golden);
  cmp.Summaries(fs::path(dir) / "summary.json", fs::path(golden_dir) / "summary.json");
  return report;
}

std::string CompareVerdict(const CompareReport& r, const std::string& dir,
                           const std::string& golden_dir) {
  if (r.Same()) {
    return "SAME: " + dir + " matches " + golden_dir + " (trajectory.csv " +
           std::to_string(r.trajectory_rows) + " rows x " + std::to_string(r.trajectory_columns) +
           " columns, phases.csv " + std::to_string(r.phase_rows) +
           " rows, summary.json within tolerance)";
  }
  std::string out = "DIFFERENT: " + dir + " vs " + golden_dir + ": ";
  if (r.n_cell_differences > 0) {
    out += std::to_string(r.n_cell_differences) + " value" +
           (r.n_cell_differences == 1 ? "" : "s") + " outside tolerance in " +
           std::to_string(r.columns.size()) + " column" + (r.columns.size() == 1 ? "" : "s") + " (";
    for (size_t i = 0; i < r.columns.size() && i < 6; ++i) {
      out += (i ? ", " : "") + r.columns[i].column;
    }
    if (r.columns.size() > 6) out += ", ...";
    out += ")";
  }
  if (!r.mismatches.empty()) {
    if (r.n_cell_differences > 0) out += ", ";
    out += std::to_string(r.mismatches.size()) + " other difference" +
           (r.mismatches.size() == 1 ? "" : "s");
  }
  return out;
}

}  // namespace towr
