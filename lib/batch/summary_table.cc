#include "batch/summary_table.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "output/writers.h"
#include "verify/verify.h"

namespace towr {
namespace {

namespace fs = std::filesystem;

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string General(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 3);
  return std::string(buf, res.ptr);
}

std::string Quote(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

/// RFC 4180 records; throws on an unterminated quote.
std::vector<std::vector<std::string>> SplitCsv(const std::string& text, const std::string& name) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool in_quotes = false, field_started = false;
  int line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && !field_started) {
      in_quotes = field_started = true;
    } else if (c == ',') {
      record.push_back(field);
      field.clear();
      field_started = false;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      record.push_back(field);
      field.clear();
      field_started = false;
      if (!(record.size() == 1 && record[0].empty())) records.push_back(record);
      record.clear();
      ++line;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (in_quotes) {
    throw std::runtime_error(name + ", line " + std::to_string(line) +
                             ": unterminated quoted field");
  }
  if (field_started || !record.empty()) {
    record.push_back(field);
    records.push_back(record);
  }
  return records;
}

template <typename T>
std::string Opt(const std::optional<T>& v) {
  return v ? std::to_string(*v) : "";
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

const std::vector<std::string>& BatchColumns() {
  static const std::vector<std::string> kColumns = {
      "name",         "formulation",   "robot",         "terrain",
      "status",       "converged",     "iterations",    "solve_time_s",
      "n_variables",  "n_constraints", "max_constraint_violation",
      "verify",       "exit_code",     "wall_time_s",   "problem",
      "result_dir",   "note"};
  return kColumns;
}

std::string BatchRowsToCsv(const std::vector<BatchRow>& rows) {
  std::string out;
  const auto& cols = BatchColumns();
  for (size_t c = 0; c < cols.size(); ++c) out += (c ? "," : "") + cols[c];
  out += '\n';
  for (const BatchRow& r : rows) {
    const std::vector<std::string> fields = {
        r.name,
        r.formulation,
        r.robot,
        r.terrain,
        r.status,
        r.converged ? (*r.converged ? "true" : "false") : "",
        Opt(r.iterations),
        r.solve_time_s ? Fixed(*r.solve_time_s, 3) : "",
        Opt(r.n_variables),
        Opt(r.n_constraints),
        r.max_constraint_violation ? General(*r.max_constraint_violation) : "",
        r.verify,
        Opt(r.exit_code),
        r.wall_time_s ? Fixed(*r.wall_time_s, 2) : "",
        r.problem,
        r.result_dir,
        r.note};
    for (size_t c = 0; c < fields.size(); ++c) out += (c ? "," : "") + Quote(fields[c]);
    out += '\n';
  }
  return out;
}

std::vector<BatchRow> ParseBatchCsv(const std::string& text, const std::string& display_name) {
  const auto records = SplitCsv(text, display_name);
  if (records.empty()) throw std::runtime_error(display_name + ", line 1: empty file, expected a header row");
  std::map<std::string, size_t> index;
  for (size_t c = 0; c < records[0].size(); ++c) index[records[0][c]] = c;
  for (const char* required : {"name", "status"}) {
    if (!index.count(required)) {
      throw std::runtime_error(display_name + ", line 1: missing required column '" +
                               std::string(required) + "'");
    }
  }
  std::vector<BatchRow> rows;
  for (size_t r = 1; r < records.size(); ++r) {
    const auto& rec = records[r];
    const std::string where = display_name + ", record " + std::to_string(r + 1);
    if (rec.size() != records[0].size()) {
      throw std::runtime_error(where + ": expected " + std::to_string(records[0].size()) +
                               " fields, got " + std::to_string(rec.size()));
    }
    auto field = [&](const char* col) -> std::string {
      auto it = index.find(col);
      return it == index.end() ? "" : rec[it->second];
    };
    auto number = [&](const char* col) -> std::optional<double> {
      const std::string f = field(col);
      if (f.empty()) return std::nullopt;
      double v = 0;
      auto res = std::from_chars(f.data(), f.data() + f.size(), v);
      if (res.ec != std::errc() || res.ptr != f.data() + f.size()) {
        throw std::runtime_error(where + ", column '" + col + "': '" + f + "' is not a number");
      }
      return v;
    };
    auto integer = [&](const char* col) -> std::optional<int> {
      const auto v = number(col);
      if (!v) return std::nullopt;
      if (*v != std::floor(*v)) {
        throw std::runtime_error(where + ", column '" + col + "': not an integer");
      }
      return static_cast<int>(*v);
    };
    BatchRow row;
    row.name = field("name");
    row.formulation = field("formulation");
    row.robot = field("robot");
    row.terrain = field("terrain");
    row.status = field("status");
    const std::string conv = field("converged");
    if (conv == "true") row.converged = true;
    else if (conv == "false") row.converged = false;
    else if (!conv.empty()) {
      throw std::runtime_error(where + ", column 'converged': expected true, false or empty, got '" + conv + "'");
    }
    row.iterations = integer("iterations");
    row.solve_time_s = number("solve_time_s");
    row.n_variables = integer("n_variables");
    row.n_constraints = integer("n_constraints");
    row.max_constraint_violation = number("max_constraint_violation");
    row.verify = field("verify");
    row.exit_code = integer("exit_code");
    row.wall_time_s = number("wall_time_s");
    row.problem = field("problem");
    row.result_dir = field("result_dir");
    row.note = field("note");
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<BatchRow> ReadBatchCsv(const std::string& path) {
  return ParseBatchCsv(ReadText(path), path);
}

std::string BatchCounts(const std::vector<BatchRow>& rows) {
  int ok = 0, verify_failed = 0, not_converged = 0;
  std::map<std::string, int> other;  // batch statuses
  for (const BatchRow& r : rows) {
    if (r.Ok()) ++ok;
    else if (r.converged.value_or(false)) ++verify_failed;
    else if (r.converged) ++not_converged;
    else ++other[r.status.empty() ? "unknown" : r.status];
  }
  std::string out = std::to_string(rows.size()) + (rows.size() == 1 ? " problem: " : " problems: ") +
                    std::to_string(ok) + " ok (converged and verified)";
  if (verify_failed) out += ", " + std::to_string(verify_failed) + " converged but failed verify";
  if (not_converged) out += ", " + std::to_string(not_converged) + " not converged";
  for (const auto& [status, n] : other) out += ", " + std::to_string(n) + " " + status;
  return out;
}

std::string BatchRowsToMarkdown(const std::vector<BatchRow>& rows, const std::string& title) {
  auto cell = [](std::string s) {
    std::string out;
    for (char c : s) {
      if (c == '|') out += "\\|";
      else if (c == '\n' || c == '\r') out += ' ';
      else out += c;
    }
    return out;
  };
  std::string out = "# " + title + "\n\n" + BatchCounts(rows) + "\n\n";
  out += "| problem | formulation | robot | terrain | status | converged | iterations | "
         "solve [s] | variables | constraints | max violation | verify | note |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const BatchRow& r : rows) {
    out += "| " + cell(r.name) + " | " + cell(r.formulation) + " | " + cell(r.robot) + " | " +
           cell(r.terrain) + " | " + cell(r.status) + " | " +
           (r.converged ? (*r.converged ? "yes" : "**no**") : "") + " | " + Opt(r.iterations) +
           " | " + (r.solve_time_s ? Fixed(*r.solve_time_s, 2) : "") + " | " +
           Opt(r.n_variables) + " | " + Opt(r.n_constraints) + " | " +
           (r.max_constraint_violation ? General(*r.max_constraint_violation) : "") + " | " +
           (r.verify == "FAIL" ? "**FAIL**" : r.verify) + " | " +
           (r.Ok() ? "" : cell(r.note)) + " |\n";
  }
  return out;
}

BatchRow RowFromSummary(const SolveSummary& s, const VerifyReport* verify) {
  BatchRow row;
  row.formulation = s.formulation;
  row.robot = s.robot;
  row.terrain = s.terrain;
  row.status = s.status;
  row.converged = s.converged;
  row.iterations = s.iterations;
  row.solve_time_s = s.solve_time_s;
  row.n_variables = s.n_variables;
  row.n_constraints = s.n_constraints;
  if (std::isfinite(s.max_constraint_violation)) {
    row.max_constraint_violation = s.max_constraint_violation;
  }
  if (verify != nullptr) row.verify = verify->passed ? "pass" : "FAIL";
  row.exit_code = row.Ok() ? 0 : 1;
  row.note = s.message;
  if (verify != nullptr && !verify->passed && !verify->failures.empty()) {
    row.note += "; verify: " + verify->failures.front();
  }
  return row;
}

bool IsCompleteResult(const std::string& dir) {
  const fs::path d(dir);
  std::error_code ec;
  for (const char* f : {"trajectory.csv", "phases.csv", "problem.yaml"}) {
    if (!fs::is_regular_file(d / f, ec)) return false;
  }
  try {
    ReadSummaryJson((d / "summary.json").string());
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

}  // namespace towr
