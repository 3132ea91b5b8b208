// Problem YAML -> towr::Problem: parsing, defaults, validation and the resolved-YAML writer.
// The only file of the project that includes yaml-cpp.
#include "problem/problem_loader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "formulations/zmp_footholds/phase_planner.h"
#include "gait/gait.h"
#include "problem/did_you_mean.h"
#include "robots/builtin_meshes.h"
#include "robots/robot_presets.h"
#include "terrain/heightmap.h"

namespace towr {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Where a node comes from, and how an error at it is located.

/// One --set override as applied to the document, kept to locate errors inside it.
struct OverrideSite {
  int index = 0;     ///< 0-based position among the overrides
  std::string path;  ///< key path it sets, e.g. "gait.phases.LF.durations[2]"
  /// Each prefix of `path` (the last is `path` itself) and the 1-based column in the
  /// "key=value" text where its last segment starts.
  std::vector<std::pair<std::string, int>> prefixes;
  int value_column = 1;  ///< 1-based column of the value in "key=value"
};

/// A document: the file (as the user named it), its directory for relative paths, and the
/// overrides applied to it.
struct Source {
  std::string file;
  std::string base_dir;
  std::vector<OverrideSite> overrides;
};

/// A node with its key path. `key_mark` is the mark of the key for mapping children, the mark
/// of the container otherwise; `present` is false for an absent key.
struct At {
  At(const Source* source, YAML::Node n, std::string key_path, YAML::Mark mark, bool map_child,
     bool is_present = true)
      : src(source),
        node(n),
        path(std::move(key_path)),
        key_mark(mark),
        is_map_child(map_child),
        present(is_present) {}
  At(const At&) = default;
  At& operator=(const At&) = delete;  // YAML::Node assignment writes through: never assign

  const Source* src;
  YAML::Node node;
  std::string path;
  YAML::Mark key_mark;
  bool is_map_child;
  bool present;
};

std::string JoinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

/// True if `path` is `root` or lies below it ("a.b" is within "a", "a[0]" too; "ab" is not).
bool IsWithin(const std::string& path, const std::string& root) {
  if (path.size() < root.size() || path.compare(0, root.size(), root) != 0) return false;
  return path.size() == root.size() || path[root.size()] == '.' || path[root.size()] == '[';
}

using Location = Problem::Spot;

/// The location of `mark` at `path`: in the file, or in a --set override if the node was set
/// there (line = override number, column = position in its "key=value" text).
Location Locate(const Source& src, const std::string& path, const YAML::Mark& mark,
                bool mark_is_key) {
  for (auto o = src.overrides.rbegin(); o != src.overrides.rend(); ++o) {
    if (!IsWithin(path, o->path)) continue;
    Location loc{"--set", o->index + 1, o->value_column};
    if (mark_is_key && path == o->path) {
      loc.column = o->prefixes.back().second;
    } else if (!mark.is_null() && mark.line == 0) {
      loc.column = o->value_column + mark.column;
    }
    return loc;
  }
  if (mark.is_null()) {
    // A mapping created by an override ("--set gait.x=1" without a gait key in the file).
    for (auto o = src.overrides.rbegin(); o != src.overrides.rend(); ++o) {
      for (const auto& prefix : o->prefixes) {
        if (prefix.first == path) return {"--set", o->index + 1, prefix.second};
      }
    }
    return {src.file, 0, 0};
  }
  return {src.file, mark.line + 1, mark.column + 1};
}

/// Where the value of `at` is (its key if the value is empty or absent).
Location ValueLocation(const At& at) {
  const bool use_value = at.present && at.node.IsDefined() && !at.node.IsNull() &&
                         !at.node.Mark().is_null();
  return use_value ? Locate(*at.src, at.path, at.node.Mark(), false)
                   : Locate(*at.src, at.path, at.key_mark, at.is_map_child);
}

/// Bad input at the value of `at` (its key if the value is empty or absent).
[[noreturn]] void Fail(const At& at, const std::string& message) {
  const Location loc = ValueLocation(at);
  throw InputError(loc.file, loc.line, loc.column, at.path, message);
}

/// Bad input at the key of `at`.
[[noreturn]] void FailAtKey(const At& at, const std::string& message) {
  const Location loc = Locate(*at.src, at.path, at.key_mark, at.is_map_child);
  throw InputError(loc.file, loc.line, loc.column, at.path, message);
}

/// "a mapping", "a list of 2", "'abc'", "an empty value".
std::string Describe(const At& at) {
  if (!at.present) return "nothing";
  const YAML::Node& n = at.node;
  if (!n.IsDefined() || n.IsNull()) return "an empty value";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  return "a mapping";
}

/// The value as the user wrote it, for "got ..." in range messages.
std::string Got(const At& at) {
  return at.node.IsScalar() ? at.node.Scalar() : Describe(at);
}

// ---------------------------------------------------------------------------------------------
// Mappings and lists.

/// The mark to use for things inside `at` (its value if it has one, else its key).
YAML::Mark InnerMark(const At& at) {
  if (at.present && at.node.IsDefined() && !at.node.IsNull() && !at.node.Mark().is_null()) {
    return at.node.Mark();
  }
  return at.key_mark;
}

/// The child `key` of a mapping (absent if `map` is empty or does not hold the key).
At Child(const At& map, const std::string& key) {
  const YAML::Node& n = map.node;
  if (map.present && n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) {
        return At(map.src, it->second, JoinPath(map.path, key), it->first.Mark(), true);
      }
    }
  }
  return At(map.src, YAML::Node(), JoinPath(map.path, key), InnerMark(map), false, false);
}

/// A present key whose value is not empty.
bool Given(const At& at) { return at.present && at.node.IsDefined() && !at.node.IsNull(); }

At Element(const At& list, size_t i) {
  return At(list.src, list.node[i], list.path + "[" + std::to_string(i) + "]", InnerMark(list),
            false);
}

At Required(const At& map, const std::string& key, const std::string& description) {
  At child = Child(map, key);
  if (!child.present) Fail(child, "missing required key '" + key + "' (" + description + ")");
  return child;
}

std::string UnknownKeyMessage(const std::string& key, const std::vector<std::string>& valid) {
  const std::string suggestion = ClosestName(key, valid);
  if (!suggestion.empty()) return "unknown key '" + key + "'; did you mean '" + suggestion + "'?";
  return "unknown key '" + key + "'; valid keys here: " + JoinNames(valid);
}

/// `at` must be a mapping (or empty) whose keys are all in `allowed`, each once. `what`
/// names the keys in messages ("key", "foot").
void CheckMap(const At& at, const std::vector<std::string>& allowed,
              const std::string& what = "key") {
  if (!Given(at)) return;
  if (!at.node.IsMap()) {
    Fail(at, "expected a mapping with " + what + "s " + JoinNames(allowed) + ", got " +
                 Describe(at));
  }
  std::vector<std::string> seen;
  for (auto it = at.node.begin(); it != at.node.end(); ++it) {
    if (!it->first.IsScalar()) {
      FailAtKey(At(at.src, it->second, at.path, it->first.Mark(), false),
                "expected a " + what + " name, got a " +
                    std::string(it->first.IsMap() ? "mapping" : "list") + " as key");
    }
    const std::string key = it->first.Scalar();
    const At child(at.src, it->second, JoinPath(at.path, key), it->first.Mark(), true);
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      FailAtKey(child, "duplicate " + what + " '" + key + "'");
    }
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      if (what == "key") FailAtKey(child, UnknownKeyMessage(key, allowed));
      FailAtKey(child, UnknownNameMessage(what, key, allowed, true));
    }
    seen.push_back(key);
  }
}

// ---------------------------------------------------------------------------------------------
// Scalars.

double ReadNumber(const At& at) {
  double v = 0;
  if (!at.node.IsScalar() || !YAML::convert<double>::decode(at.node, v)) {
    Fail(at, "expected a number, got " + Describe(at));
  }
  if (!std::isfinite(v)) Fail(at, "expected a finite number, got " + Got(at));
  return v;
}

double ReadPositive(const At& at) {
  const double v = ReadNumber(at);
  if (!(v > 0)) Fail(at, "must be > 0, got " + Got(at));
  return v;
}

double ReadNonNegative(const At& at) {
  const double v = ReadNumber(at);
  if (!(v >= 0)) Fail(at, "must be >= 0, got " + Got(at));
  return v;
}

int ReadInt(const At& at, int lo, int hi = INT_MAX) {
  int v = 0;
  if (!at.node.IsScalar() || !YAML::convert<int>::decode(at.node, v)) {
    Fail(at, "expected an integer, got " + Describe(at));
  }
  if (v < lo || v > hi) {
    if (hi == INT_MAX) Fail(at, "must be >= " + std::to_string(lo) + ", got " + Got(at));
    Fail(at, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " +
                 Got(at));
  }
  return v;
}

bool ReadBool(const At& at) {
  bool v = false;
  if (!at.node.IsScalar() || !YAML::convert<bool>::decode(at.node, v)) {
    Fail(at, "expected true or false, got " + Describe(at));
  }
  return v;
}

std::string ReadText(const At& at, const std::string& what = "a name") {
  if (!at.node.IsScalar() || at.node.Scalar().empty()) {
    Fail(at, "expected " + what + ", got " + Describe(at));
  }
  return at.node.Scalar();
}

/// Case-insensitive match against a name table; returns the index.
size_t ReadChoice(const At& at, const std::vector<std::string>& names, const std::string& what) {
  const std::string got = ReadText(at, "a " + what + " (" + JoinNames(names) + ")");
  for (size_t i = 0; i < names.size(); ++i) {
    if (EqualsIgnoreCase(got, names[i])) return i;
  }
  Fail(at, UnknownNameMessage(what, got, names, true));
}

template <class Enum>
Enum ReadEnum(const At& at, const std::vector<std::pair<Enum, std::string>>& table,
              const std::string& what) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.push_back(entry.second);
  return table[ReadChoice(at, names, what)].first;
}

// ---------------------------------------------------------------------------------------------
// Lists of numbers.

/// A list of `n` numbers (any length >= 1 if n < 0); `shape` describes it for messages.
std::vector<double> ReadNumbers(const At& at, int n, const std::string& shape,
                                double (*read)(const At&) = ReadNumber) {
  if (!at.node.IsSequence() || (n >= 0 && static_cast<int>(at.node.size()) != n) ||
      at.node.size() == 0) {
    Fail(at, "expected " + shape + ", got " + Describe(at));
  }
  std::vector<double> values;
  for (size_t i = 0; i < at.node.size(); ++i) values.push_back(read(Element(at, i)));
  return values;
}

Eigen::Vector3d ReadVector3(const At& at, double (*read)(const At&) = ReadNumber) {
  const auto v = ReadNumbers(at, 3, "a list of 3 numbers [x, y, z]", read);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector2d ReadVector2(const At& at, const std::string& shape,
                            double (*read)(const At&) = ReadNumber) {
  const auto v = ReadNumbers(at, 2, shape, read);
  return Eigen::Vector2d(v[0], v[1]);
}

// ---------------------------------------------------------------------------------------------
// Files.

std::string LowerExtension(const std::string& path) {
  return ToLower(fs::path(path).extension().string());
}

/// A robot or terrain given as a string is a file if it has a path separator or an extension.
bool LooksLikePath(const std::string& s) {
  return s.find('/') != std::string::npos || s.find('\\') != std::string::npos ||
         !fs::path(s).extension().empty();
}

/// `path` relative to the directory of the document that names it.
fs::path ResolvePath(const Source& src, const std::string& path) {
  fs::path p(path);
  if (p.is_relative() && !src.base_dir.empty()) p = fs::path(src.base_dir) / p;
  return p.lexically_normal();
}

/// The text of a file; on failure false and `why` says why.
bool ReadFileText(const fs::path& path, std::string* text, std::string* why) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    *why = "no such file";
    return false;
  }
  if (fs::is_directory(path, ec)) {
    *why = "it is a directory";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "cannot open it for reading";
    return false;
  }
  // A YAML task is kilobytes; a bigger file is a mistake (and yaml-cpp needs seconds per
  // 10 MB). Read at most one byte more than the limit, so /dev/zero or a pipe ends too.
  constexpr std::streamsize kMaxYamlBytes = 4 << 20;
  std::string buffer(static_cast<size_t>(kMaxYamlBytes) + 1, '\0');
  in.read(buffer.data(), kMaxYamlBytes + 1);
  buffer.resize(static_cast<size_t>(in.gcount()));
  if (static_cast<std::streamsize>(buffer.size()) > kMaxYamlBytes) {
    *why = "larger than the 4 MiB limit of a YAML file";
    return false;
  }
  // An empty file is a failed write far more often than a wish for all defaults ({} is that).
  std::istringstream lines(buffer);
  std::string line;
  bool content = false;
  while (!content && std::getline(lines, line)) {
    const size_t first = line.find_first_not_of(" \t\r\f\v");
    content = first != std::string::npos && line[first] != '#';
  }
  if (!content) {
    *why = "it holds no YAML (empty, or only blanks and comments); write {} for all defaults";
    return false;
  }
  *text = std::move(buffer);
  return true;
}

/// An existing regular file named at `at`, as an absolute path.
std::string ReadExistingFile(const At& at, const std::string& what) {
  const std::string given = ReadText(at, "a file path");
  const fs::path resolved = ResolvePath(*at.src, given);
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) {
    Fail(at, what + " not found: '" + resolved.string() + "'" +
                 (given != resolved.string() ? " (resolved from '" + given + "')" : ""));
  }
  return fs::absolute(resolved, ec).lexically_normal().string();
}

/// visual.mesh: "builtin:NAME" (a mesh compiled into the binary) or an existing file.
std::string ReadMeshPath(const At& at) {
  const std::string given = ReadText(at, "a mesh file path or builtin:NAME");
  const std::string kPrefix = "builtin:";
  if (given.compare(0, kPrefix.size(), kPrefix) != 0) return ReadExistingFile(at, "mesh file");
  if (FindBuiltinMesh(given.substr(kPrefix.size())) == nullptr) {
    Fail(at, "no built-in mesh '" + given.substr(kPrefix.size()) + "' (built in: " +
                 BuiltinMeshNames() + ")");
  }
  return given;
}

/// Records where each document starts (the parser's events are otherwise ignored).
class DocumentStarts : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { last = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    last_scalar = mark;
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

  YAML::Mark last = YAML::Mark::null_mark();
  YAML::Mark last_scalar = YAML::Mark::null_mark();
};

/// True if a quoted scalar starts at `pos` of `text` and has no closing quote. yaml-cpp 0.7
/// accepts such a scalar and lets it swallow the rest of the file ("name: \"x" and every line
/// after it becomes the name); only the last scalar of a document can be one.
bool UnterminatedQuote(const std::string& text, int pos) {
  if (pos < 0 || pos >= static_cast<int>(text.size())) return false;
  const char quote = text[pos];
  if (quote != '"' && quote != '\'') return false;
  for (size_t i = static_cast<size_t>(pos) + 1; i < text.size(); ++i) {
    if (quote == '"' && text[i] == '\\') {
      ++i;  // escaped character
    } else if (text[i] == quote) {
      if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
        ++i;  // '' is a quote inside a single-quoted scalar
      } else {
        return false;
      }
    }
  }
  return true;
}

/// Parses one YAML document; syntax errors become InputError with the parser's position.
YAML::Node ParseYaml(const std::string& text, const std::string& file) {
  const auto where = [&](const YAML::Mark& m, const std::string& message) {
    const bool known = !m.is_null();
    return InputError(file, known ? m.line + 1 : 0, known ? m.column + 1 : 0, "", message);
  };
  try {
    // Count documents first. yaml-cpp 0.7 never gets past a stray flow indicator at the start
    // of a document (",a: 1" is an endless stream of empty documents; YAML::LoadAll runs out
    // of memory), so a second document that starts where the first did is that syntax error.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    if (!parser.HandleNextDocument(starts)) return YAML::Node();  // empty or comments only
    const YAML::Mark first = starts.last;
    if (UnterminatedQuote(text, starts.last_scalar.pos)) {
      throw where(starts.last_scalar, "invalid YAML: quoted text without its closing quote");
    }
    if (parser.HandleNextDocument(starts)) {
      const YAML::Mark second = starts.last;
      if (second.pos == first.pos) {
        const std::string token =
            second.pos >= 0 && second.pos < static_cast<int>(text.size())
                ? std::string(1, text[second.pos])
                : std::string("?");
        throw where(second, "invalid YAML: unexpected '" + token + "'");
      }
      throw where(second, "expected one YAML document, found a second one here");
    }
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for its nesting limit is "bad file".
    throw where(e.mark, "invalid YAML: lists/mappings nested " + std::to_string(e.depth()) +
                            " levels deep, the YAML reader's limit");
  } catch (const YAML::ParserException& e) {
    throw where(e.mark, "invalid YAML: " + e.msg);
  }
}

// ---------------------------------------------------------------------------------------------
// Robot.

const std::vector<std::string> kRobotKeys = {"name",          "mass",
                                             "inertia",       "feet",
                                             "range_of_motion", "max_normal_force",
                                             "foot_vertices", "visual"};
const std::vector<std::string> kFootKeys = {"name", "nominal", "range_of_motion"};
const std::vector<std::string> kVisualKeys = {"leg_lengths", "body_size", "mesh", "mesh_scale",
                                              "mesh_offset"};
const char* const kDefaultRobot = "anymal";

std::string FormatNumber(double v);

Eigen::Matrix3d ReadInertia(const At& at) {
  const std::string shape =
      "a 3x3 matrix [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]] or a diagonal "
      "[Ixx, Iyy, Izz]";
  if (!at.node.IsSequence() || at.node.size() != 3) {
    Fail(at, "expected " + shape + ", got " + Describe(at));
  }
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  if (at.node[0].IsScalar()) {
    const Eigen::Vector3d diagonal = ReadVector3(at);
    inertia = diagonal.asDiagonal();
  } else {
    for (int r = 0; r < 3; ++r) {
      const At row = Element(at, r);
      const auto v = ReadNumbers(row, 3, "a matrix row of 3 numbers");
      for (int c = 0; c < 3; ++c) inertia(r, c) = v[c];
    }
  }
  const double scale = std::max(1.0, inertia.cwiseAbs().maxCoeff());
  for (int r = 0; r < 3; ++r) {
    for (int c = r + 1; c < 3; ++c) {
      if (std::abs(inertia(r, c) - inertia(c, r)) > 1e-9 * scale) {
        Fail(at, "must be symmetric, got [" + std::to_string(r) + "][" + std::to_string(c) +
                     "] = " + FormatNumber(inertia(r, c)) + " but [" + std::to_string(c) + "][" +
                     std::to_string(r) + "] = " + FormatNumber(inertia(c, r)));
      }
    }
  }
  inertia = (0.5 * (inertia + inertia.transpose())).eval();
  const double min_eigenvalue =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia, Eigen::EigenvaluesOnly)
          .eigenvalues()
          .minCoeff();
  if (!(min_eigenvalue > 0)) {
    Fail(at, "must be positive definite, got smallest eigenvalue " + FormatNumber(min_eigenvalue));
  }
  return inertia;
}

std::string ReadFootName(const At& at) {
  const std::string name = ReadText(at, "a foot name");
  for (unsigned char c : name) {
    if (!std::isalnum(c) && c != '_') {
      Fail(at, "foot names may hold letters, digits and '_' only (they prefix CSV columns), "
               "got '" + name + "'");
    }
  }
  return name;
}

RobotModel ReadRobotMap(const At& at, const std::string& default_name) {
  if (!at.node.IsMap()) {
    Fail(at, "expected a robot mapping with keys " + JoinNames(kRobotKeys) + ", got " +
                 Describe(at));
  }
  CheckMap(at, kRobotKeys);
  RobotModel robot;
  robot.name = default_name;
  if (const At name = Child(at, "name"); name.present) robot.name = ReadText(name);
  robot.mass = ReadPositive(Required(at, "mass", "body mass [kg]"));
  robot.inertia_B = ReadInertia(Required(at, "inertia", "3x3 inertia at the CoM [kg m^2]"));

  Eigen::Vector3d range_all = FootModel().range_of_motion;
  if (const At range = Child(at, "range_of_motion"); range.present) {
    range_all = ReadVector3(range, ReadPositive);
  }
  const At feet = Required(at, "feet", "list of {name, nominal: [x, y, z]}");
  if (!feet.node.IsSequence() || feet.node.size() == 0) {
    Fail(feet, "expected a non-empty list of feet {name: LF, nominal: [x, y, z]}, got " +
                   Describe(feet));
  }
  for (size_t i = 0; i < feet.node.size(); ++i) {
    const At entry = Element(feet, i);
    if (!entry.node.IsMap()) {
      Fail(entry, "expected a foot mapping {name: LF, nominal: [x, y, z]}, got " +
                      Describe(entry));
    }
    CheckMap(entry, kFootKeys);
    FootModel foot;
    const At name = Required(entry, "name", "foot name, e.g. LF");
    foot.name = ReadFootName(name);
    for (size_t k = 0; k < robot.feet.size(); ++k) {
      if (robot.feet[k].name == foot.name) {
        Fail(name, "duplicate foot name '" + foot.name + "' (also " + feet.path + "[" +
                       std::to_string(k) + "])");
      }
    }
    foot.nominal_B = ReadVector3(Required(entry, "nominal", "[x, y, z] in the base frame [m]"));
    foot.range_of_motion = range_all;
    if (const At range = Child(entry, "range_of_motion"); range.present) {
      foot.range_of_motion = ReadVector3(range, ReadPositive);
    }
    robot.feet.push_back(foot);
  }
  if (const At force = Child(at, "max_normal_force"); force.present) {
    robot.max_normal_force = ReadPositive(force);
  }
  if (const At vertices = Child(at, "foot_vertices"); vertices.present) {
    if (!vertices.node.IsSequence() || vertices.node.size() == 0) {
      Fail(vertices, "expected a non-empty list of [x, y] vertices, got " + Describe(vertices));
    }
    robot.foot_vertices.clear();
    for (size_t i = 0; i < vertices.node.size(); ++i) {
      robot.foot_vertices.push_back(
          ReadVector2(Element(vertices, i), "a vertex [x, y] in the foot frame [m]"));
    }
  }
  if (const At visual = Child(at, "visual"); Given(visual)) {
    CheckMap(visual, kVisualKeys);
    RobotVisual& v = robot.visual;
    if (const At a = Child(visual, "leg_lengths"); a.present) {
      v.leg_lengths = ReadVector2(a, "a list of 2 numbers [thigh, shank] [m]", ReadPositive);
    }
    if (const At a = Child(visual, "body_size"); a.present) {
      v.body_size = ReadVector3(a, ReadPositive);
    }
    if (const At a = Child(visual, "mesh"); Given(a)) v.mesh = ReadMeshPath(a);
    if (const At a = Child(visual, "mesh_scale"); a.present) v.mesh_scale = ReadPositive(a);
    if (const At a = Child(visual, "mesh_offset"); a.present) v.mesh_offset = ReadVector3(a);
  }
  return robot;
}

const RobotPresetText* FindRobotPreset(const std::string& name) {
  for (const auto& preset : RobotPresetTexts()) {
    if (EqualsIgnoreCase(preset.name, name)) return &preset;
  }
  return nullptr;
}

RobotModel ParseRobotPreset(const RobotPresetText& preset, const std::string& key_path) {
  const Source src{"lib/robots/presets/" + preset.name + ".yaml (built in)", "", {}};
  const YAML::Node doc = ParseYaml(preset.yaml, src.file);
  return ReadRobotMap(At(&src, doc, key_path, YAML::Mark::null_mark(), false), preset.name);
}

std::string RobotChoices() {
  return "presets: " + JoinNames(RobotPresetNames()) +
         "; or a path to a robot YAML file, or an inline mapping";
}

/// `robot:` as a preset name, a path to a robot YAML file, or an inline mapping.
RobotModel ReadRobot(const At& at) {
  if (!Given(at)) {
    return ParseRobotPreset(*FindRobotPreset(kDefaultRobot), at.path);
  }
  if (at.node.IsMap()) return ReadRobotMap(at, "custom");
  if (!at.node.IsScalar()) {
    Fail(at, "expected a robot preset name, a path to a robot YAML file or a mapping (" +
                 RobotChoices() + "), got " + Describe(at));
  }
  const std::string given = at.node.Scalar();
  if (!LooksLikePath(given)) {
    if (const RobotPresetText* preset = FindRobotPreset(given)) {
      return ParseRobotPreset(*preset, at.path);
    }
    const std::string suggestion = ClosestName(given, RobotPresetNames());
    Fail(at, "unknown robot preset '" + given + "'" +
                 (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?") + " (" +
                 RobotChoices() + ")");
  }
  const fs::path resolved = ResolvePath(*at.src, given);
  std::string text;
  std::string why;
  if (!ReadFileText(resolved, &text, &why)) {
    Fail(at, "cannot read robot file '" + resolved.string() + "': " + why);
  }
  const Source src{resolved.string(), resolved.parent_path().string(), {}};
  const YAML::Node doc = ParseYaml(text, src.file);
  return ReadRobotMap(At(&src, doc, at.path, YAML::Mark::null_mark(), false),
                      resolved.stem().string());
}

// ---------------------------------------------------------------------------------------------
// Terrain.

/// The parameters (besides `type` and `friction`) of each terrain type.
const std::vector<std::string>& TerrainParams(TerrainType t) {
  static const std::vector<std::string> kFlat = {"height"};
  static const std::vector<std::string> kBlock = {"start", "length", "height", "ramp"};
  static const std::vector<std::string> kStairs = {"start", "step_width", "step_heights",
                                                   "top_width"};
  static const std::vector<std::string> kGap = {"start", "width", "depth"};
  static const std::vector<std::string> kSlope = {"start", "up_length", "down_length", "height"};
  static const std::vector<std::string> kChimney = {"start", "length", "y_start", "slope"};
  static const std::vector<std::string> kHeightmap = {"file", "origin", "resolution", "z_scale",
                                                      "z_offset"};
  switch (t) {
    case TerrainType::kFlat: return kFlat;
    case TerrainType::kBlock: return kBlock;
    case TerrainType::kStairs: return kStairs;
    case TerrainType::kGap: return kGap;
    case TerrainType::kSlope: return kSlope;
    case TerrainType::kChimney:
    case TerrainType::kChimneyLR: return kChimney;
    case TerrainType::kHeightmap: return kHeightmap;
  }
  throw std::invalid_argument("TerrainParams: unknown terrain type");
}

void ReadTerrainParam(const At& at, const std::string& key, TerrainConfig* c) {
  if (key == "height") c->height = ReadNumber(at);
  else if (key == "start") c->start = ReadNumber(at);
  else if (key == "length") c->length = ReadPositive(at);
  else if (key == "width") c->width = ReadPositive(at);
  else if (key == "depth") c->depth = ReadNonNegative(at);
  else if (key == "ramp") c->ramp = ReadNonNegative(at);
  else if (key == "step_width") c->step_width = ReadPositive(at);
  else if (key == "step_heights") c->step_heights = ReadNumbers(at, -1, "a list of heights [m]");
  else if (key == "top_width") c->top_width = ReadPositive(at);
  else if (key == "up_length") c->up_length = ReadPositive(at);
  else if (key == "down_length") c->down_length = ReadPositive(at);
  else if (key == "y_start") c->y_start = ReadNumber(at);
  else if (key == "slope") c->slope = ReadNumber(at);
  else if (key == "file") c->file = ReadExistingFile(at, "height-map file");
  else if (key == "origin") c->origin = ReadVector2(at, "a list of 2 numbers [x0, y0] [m]");
  else if (key == "resolution") c->resolution = ReadPositive(at);
  else if (key == "z_scale") c->z_scale = ReadNumber(at);
  else if (key == "z_offset") c->z_offset = ReadNumber(at);
  else throw std::logic_error("ReadTerrainParam: no reader for " + key);
}

std::vector<std::string> TerrainTypeNameList() {
  std::vector<std::string> names;
  for (const auto& entry : TerrainTypeNames()) names.push_back(entry.second);
  return names;
}

std::vector<std::string> TerrainPresetNames() {
  std::vector<std::string> names;
  for (const auto& entry : TerrainTypeNames()) {
    if (entry.first != TerrainType::kHeightmap) names.push_back(entry.second);
  }
  return names;
}

TerrainConfig ReadTerrainMap(const At& at) {
  if (!at.node.IsMap()) {
    Fail(at, "expected a terrain mapping {type: ..., parameters..., friction}, got " +
                 Describe(at));
  }
  const At type_at = Required(at, "type", JoinNames(TerrainTypeNameList(), " | "));
  const TerrainType type = ReadEnum(type_at, TerrainTypeNames(), "terrain type");
  const std::string type_name = TerrainTypeName(type);
  std::vector<std::string> allowed = {"type", "friction"};
  for (const auto& p : TerrainParams(type)) allowed.push_back(p);

  // Unknown keys; a parameter of another type gets a pointed hint.
  for (auto it = at.node.begin(); it != at.node.end(); ++it) {
    if (!it->first.IsScalar()) continue;  // CheckMap below reports it
    const std::string key = it->first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    const At child(at.src, it->second, JoinPath(at.path, key), it->first.Mark(), true);
    std::vector<std::string> owners;
    for (const auto& entry : TerrainTypeNames()) {
      const auto& params = TerrainParams(entry.first);
      if (std::find(params.begin(), params.end(), key) != params.end()) {
        owners.push_back(entry.second);
      }
    }
    if (!owners.empty()) {
      FailAtKey(child, "key '" + key + "' is not a parameter of terrain type '" + type_name +
                           "' (it belongs to " + JoinNames(owners) + "); " + type_name +
                           " takes: " + JoinNames(allowed));
    }
    FailAtKey(child, UnknownKeyMessage(key, allowed));
  }
  CheckMap(at, allowed);

  TerrainConfig config = DefaultTerrainConfig(type);
  if (const At friction = Child(at, "friction"); friction.present) {
    config.friction = ReadPositive(friction);
  }
  for (const auto& key : TerrainParams(type)) {
    if (const At param = Child(at, key); param.present) ReadTerrainParam(param, key, &config);
  }
  if (type == TerrainType::kHeightmap && config.file.empty()) {
    Fail(Child(at, "file"), "missing required key 'file' (height-map CSV or 16-bit PNG)");
  }
  if (type == TerrainType::kBlock && config.ramp > config.length) {
    Fail(Child(at, "ramp"), "must be <= length (" + FormatNumber(config.length) + "), got " +
                                FormatNumber(config.ramp));
  }
  return config;
}

/// `terrain:` as a preset name, a terrain YAML file, a height-map file, or an inline mapping.
TerrainConfig ReadTerrain(const At& at) {
  if (!Given(at)) return DefaultTerrainConfig(TerrainType::kFlat);
  if (at.node.IsMap()) return ReadTerrainMap(at);
  const std::string choices = "presets: " + JoinNames(TerrainPresetNames()) +
                              "; or a path to a terrain YAML or height-map (.csv/.png) file, "
                              "or an inline mapping {type: ...}";
  if (!at.node.IsScalar()) {
    Fail(at, "expected a terrain preset name, file or mapping (" + choices + "), got " +
                 Describe(at));
  }
  const std::string given = at.node.Scalar();
  const std::string extension = LowerExtension(given);
  if (extension == ".csv" || extension == ".png") {
    TerrainConfig config = DefaultTerrainConfig(TerrainType::kHeightmap);
    config.file = ReadExistingFile(at, "height-map file");
    return config;
  }
  if (!LooksLikePath(given)) {
    for (const auto& entry : TerrainTypeNames()) {
      if (!EqualsIgnoreCase(entry.second, given)) continue;
      if (entry.first == TerrainType::kHeightmap) {
        Fail(at, "terrain 'heightmap' needs a file: give the .csv/.png path, or "
                 "{type: heightmap, file: PATH, origin: [x0, y0], resolution: R}");
      }
      return DefaultTerrainConfig(entry.first);
    }
    const std::string suggestion = ClosestName(given, TerrainPresetNames());
    Fail(at, "unknown terrain preset '" + given + "'" +
                 (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?") + " (" +
                 choices + ")");
  }
  const fs::path resolved = ResolvePath(*at.src, given);
  std::string text;
  std::string why;
  if (!ReadFileText(resolved, &text, &why)) {
    Fail(at, "cannot read terrain file '" + resolved.string() + "': " + why);
  }
  const Source src{resolved.string(), resolved.parent_path().string(), {}};
  const YAML::Node doc = ParseYaml(text, src.file);
  return ReadTerrainMap(At(&src, doc, at.path, YAML::Mark::null_mark(), false));
}

/// Lets the terrain factory check what it needs. A height map is read here too (milliseconds),
/// so a bad file is reported by `validate`: at the height-map file's own line and column, with
/// the place in the problem that names it.
void CheckTerrainBuilds(const At& at, const TerrainConfig& config) {
  try {
    MakeTerrain(config);
  } catch (const std::invalid_argument& e) {
    Fail(at, e.what());
  } catch (const InputError& e) {
    const At named = at.node.IsMap() && Child(at, "file").present ? Child(at, "file") : at;
    const Location loc = Locate(*named.src, named.path, named.node.Mark(), false);
    std::string where = loc.file;
    if (loc.line > 0) where += ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column);
    throw InputError(e.file(), e.line(), e.column(), named.path,
                     e.message() + " (height map named by " + named.path +
                         (where.empty() ? "" : " at " + where) + ")");
  }
}

// ---------------------------------------------------------------------------------------------
// Task: states, gait, numerics.

const std::vector<std::string> kTopKeys = {"name",    "formulation",    "robot", "terrain",
                                           "duration", "initial",       "goal",  "gait",
                                           "discretization", "solver", "output",
                                           "zmp_vertex", "zmp_footholds", "verify",
                                           "swing_clearance"};
const std::vector<std::string> kBaseKeys = {"pos", "rpy", "lin_vel", "ang_vel"};
const std::vector<std::string> kFreeCoords = {"x", "y", "z", "roll", "pitch", "yaw"};
const std::vector<std::string> kGaitKeys = {"pattern", "steps_per_foot", "optimize_timing",
                                            "phase_duration_bounds", "switch_time_window",
                                            "fallback_pattern", "phases"};
const std::vector<std::string> kPhaseKeys = {"contact_at_start", "durations"};
const std::vector<std::string> kDiscretizationKeys = {"base_poly_duration", "dt_dynamics",
                                                      "dt_range_of_motion", "polys_per_swing",
                                                      "polys_per_stance_force"};
const std::vector<std::string> kZmpVertexKeys = {"poly_duration", "cop_dt",
                                                  "robustness_weight", "swing_height",
                                                  "max_foot_yaw"};
const std::vector<std::string> kSolverKeys = {"max_iter", "max_cpu_time", "tol",
                                              "hessian",  "linear_solver", "print_level"};
const std::vector<std::string> kHessianNames = {"limited-memory", "exact"};
const std::vector<std::string> kLinearSolverNames = {"mumps"};
const std::vector<std::string> kOutputKeys = {"sample_dt", "render"};
const std::vector<std::string> kRenderKeys = {"frames", "video", "fps", "width", "height"};
const int kMaxStepsPerFoot = 100;

/// A number for a message, to 6 significant digits: 0.7, not 0.7000000000000001.
std::string ShortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return std::string(text);
}

/// On a height map, the start and goal base xy (`pos` under `initial.base` / `goal.base`) must
/// lie on the grid: beyond it the terrain is the clamped border height, not the ground the map
/// describes. A coordinate the goal leaves free is not checked.
void CheckOnHeightMap(const At& root, const Problem& p) {
  if (p.terrain.type != TerrainType::kHeightmap) return;
  const std::unique_ptr<Terrain> terrain = MakeTerrain(p.terrain);  // built before: cannot throw
  const auto* map = dynamic_cast<const HeightMapTerrain*>(terrain.get());
  if (!map) return;
  const Eigen::Vector2d lo = map->origin(), hi = map->max_corner();
  const auto check = [&](const char* part, const BaseState& base,
                         const std::vector<std::string>& free) {
    const At pos = Child(Child(Child(root, part), "base"), "pos");
    for (int k = 0; k < 2; ++k) {
      if (std::find(free.begin(), free.end(), k == 0 ? "x" : "y") != free.end()) continue;
      const double v = base.pos[k];
      if (v >= lo[k] && v <= hi[k]) continue;
      Fail(pos.present ? pos : Child(root, part),
           std::string(part) + " base " + (k == 0 ? "x" : "y") + " = " + ShortNumber(v) +
               " m is outside the height map, which covers x " + ShortNumber(lo.x()) + " .. " +
               ShortNumber(hi.x()) + " m, y " + ShortNumber(lo.y()) + " .. " +
               ShortNumber(hi.y()) + " m (" + p.terrain.file + ")");
    }
  };
  check("initial", p.initial.base, {});
  check("goal", p.goal.base, p.goal.free);
}

/// Where goal.base.pos was given (or the goal block, or nothing), for the planner's goal check.
void NoteGoalSpot(const At& root, Problem* p) {
  const At goal = Child(root, "goal");
  const At pos = Child(Child(goal, "base"), "pos");
  const At& at = pos.present ? pos : goal;
  if (!at.present) return;
  p->goal_pos_spot = ValueLocation(at);
}

std::vector<std::string> FootNames(const RobotModel& robot) {
  std::vector<std::string> names;
  for (const auto& f : robot.feet) names.push_back(f.name);
  return names;
}

/// [x, y, z] where z may be `nominal`.
void ReadBasePosition(const At& at, BaseState* base) {
  if (!at.node.IsSequence() || at.node.size() != 3) {
    Fail(at, "expected a list of 3 numbers [x, y, z] (z may be 'nominal'), got " + Describe(at));
  }
  base->pos.x() = ReadNumber(Element(at, 0));
  base->pos.y() = ReadNumber(Element(at, 1));
  const At z = Element(at, 2);
  if (z.node.IsScalar() && EqualsIgnoreCase(z.node.Scalar(), "nominal")) {
    base->z_nominal = true;
    base->pos.z() = 0;
    return;
  }
  double v = 0;
  if (!z.node.IsScalar() || !YAML::convert<double>::decode(z.node, v)) {
    Fail(z, "expected a number or 'nominal', got " + Describe(z));
  }
  base->pos.z() = ReadNumber(z);  // finite
  base->z_nominal = false;
}

void ReadBase(const At& at, BaseState* base) {
  CheckMap(at, kBaseKeys);
  if (const At a = Child(at, "pos"); a.present) ReadBasePosition(a, base);
  if (const At a = Child(at, "rpy"); a.present) base->rpy = ReadVector3(a);
  if (const At a = Child(at, "lin_vel"); a.present) base->lin_vel = ReadVector3(a);
  if (const At a = Child(at, "ang_vel"); a.present) base->ang_vel = ReadVector3(a);
}

void ReadInitialFeet(const At& at, const RobotModel& robot, InitialState* initial) {
  const std::vector<std::string> names = FootNames(robot);
  const std::string expected = "'nominal', a list of one [x, y, z] per foot (" +
                               JoinNames(names) + ") or a mapping foot name -> [x, y, z]";
  if (!Given(at)) return;
  if (at.node.IsScalar()) {
    if (!EqualsIgnoreCase(at.node.Scalar(), "nominal")) {
      Fail(at, "expected " + expected + ", got " + Describe(at));
    }
    initial->feet_nominal = true;
    initial->feet.clear();
    return;
  }
  std::vector<Eigen::Vector3d> feet;
  if (at.node.IsSequence()) {
    if (static_cast<int>(at.node.size()) != robot.NumFeet()) {
      Fail(at, "expected " + std::to_string(robot.NumFeet()) + " foot positions, one [x, y, z] "
               "per foot (" + JoinNames(names) + "), got " + Describe(at));
    }
    for (size_t i = 0; i < at.node.size(); ++i) feet.push_back(ReadVector3(Element(at, i)));
  } else {
    CheckMap(at, names, "foot");
    for (const auto& name : names) {
      const At foot = Child(at, name);
      if (!foot.present) {
        Fail(at, "missing foot '" + name + "': give one [x, y, z] per foot (" +
                     JoinNames(names) + ")");
      }
      feet.push_back(ReadVector3(foot));
    }
  }
  initial->feet_nominal = false;
  initial->feet = feet;
}

std::vector<std::string> ReadFree(const At& at) {
  if (!Given(at)) return {};
  if (!at.node.IsSequence()) {
    Fail(at, "expected a list of coordinates from " + JoinNames(kFreeCoords) + ", got " +
                 Describe(at));
  }
  std::vector<std::string> free;
  for (size_t i = 0; i < at.node.size(); ++i) {
    const At coord = Element(at, i);
    const std::string name = kFreeCoords[ReadChoice(coord, kFreeCoords, "goal coordinate")];
    if (std::find(free.begin(), free.end(), name) != free.end()) {
      Fail(coord, "coordinate '" + name + "' is listed twice");
    }
    free.push_back(name);
  }
  return free;
}

std::string SumText(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return FormatNumber(sum);
}

ContactSchedule ReadPhases(const At& at, const RobotModel& robot, double duration) {
  const std::vector<std::string> names = FootNames(robot);
  if (!at.node.IsMap()) {
    Fail(at, "expected a mapping foot name -> {contact_at_start: bool, durations: [...]} for "
             "every foot (" + JoinNames(names) + "), got " + Describe(at));
  }
  CheckMap(at, names, "foot");
  ContactSchedule schedule;
  for (const auto& name : names) {
    const At foot = Child(at, name);
    if (!foot.present) {
      Fail(at, "missing foot '" + name + "': gait.phases needs one entry per foot (" +
                   JoinNames(names) + ")");
    }
    if (!foot.node.IsMap()) {
      Fail(foot, "expected {contact_at_start: bool, durations: [s, ...]}, got " + Describe(foot));
    }
    CheckMap(foot, kPhaseKeys);
    FootPhases phases;
    if (const At contact = Child(foot, "contact_at_start"); contact.present) {
      phases.contact_at_start = ReadBool(contact);
    }
    const At durations = Required(foot, "durations", "alternating stance/swing durations [s]");
    phases.durations =
        ReadNumbers(durations, -1, "a non-empty list of phase durations [s]", ReadPositive);
    double sum = 0;
    for (double d : phases.durations) sum += d;
    if (std::abs(sum - duration) > 1e-6) {
      Fail(durations, "must sum to duration = " + FormatNumber(duration) + " [s], got " +
                          SumText(phases.durations));
    }
    schedule.push_back(phases);
  }
  const std::string problem = CheckSchedule(schedule, robot.NumFeet(), duration);
  if (!problem.empty()) Fail(at, problem);
  return schedule;
}

const GaitPatternInfo* FindPattern(const std::string& name) {
  for (const auto& info : GaitPatterns()) {
    if (EqualsIgnoreCase(info.name, name)) return &info;
  }
  return nullptr;
}

bool PatternFits(const GaitPatternInfo& info, int n_feet) {
  return std::find(info.n_feet.begin(), info.n_feet.end(), n_feet) != info.n_feet.end();
}

std::vector<std::string> PatternsFor(int n_feet) {
  std::vector<std::string> names;
  for (const auto& info : GaitPatterns()) {
    if (PatternFits(info, n_feet)) names.push_back(info.name);
  }
  return names;
}

/// The default pattern: walk, else the first moving pattern for the robot's foot count
/// (monoped: hop), else stand.
std::string DefaultPattern(int n_feet) {
  const GaitConfig defaults;
  const GaitPatternInfo* walk = FindPattern(defaults.pattern);
  if (walk && PatternFits(*walk, n_feet)) return walk->name;
  const auto fits = PatternsFor(n_feet);
  for (const auto& name : fits) {
    if (name != "stand") return name;
  }
  return fits.empty() ? defaults.pattern : fits.front();
}

/// Reads gait.fallback_pattern: auto, none or a moving pattern for the robot other than the
/// pattern itself (read before). Kept as written (lower case); ResolveFallbackPattern says
/// what "auto" is.
void ReadFallbackPattern(const At& at, const RobotModel& robot, GaitConfig* gait) {
  const int n_feet = robot.NumFeet();
  gait->fallback_pattern = "auto";
  if (!at.present) return;
  std::vector<std::string> choices = {"auto", "none"};
  for (const auto& name : PatternsFor(n_feet))
    if (name != "stand") choices.push_back(name);
  const std::string got = ReadText(at, "a gait pattern name, auto or none (" +
                                           JoinNames(choices) + ")");
  if (EqualsIgnoreCase(got, "auto") || EqualsIgnoreCase(got, "none")) {
    gait->fallback_pattern = EqualsIgnoreCase(got, "auto") ? "auto" : "none";
    return;
  }
  const GaitPatternInfo* info = FindPattern(got);
  if (!info || !PatternFits(*info, n_feet) || info->name == "stand") {
    Fail(at, "expected auto, none or a moving gait pattern for robot '" + robot.name +
                 "' with " + std::to_string(n_feet) + " feet (" + JoinNames(choices) +
                 "), got '" + got + "'");
  }
  if (info->name == gait->pattern) {
    Fail(at, "the fallback is the pattern itself ('" + got +
                 "'); give another pattern, or none for no second try");
  }
  gait->fallback_pattern = info->name;
}

void ReadGait(const At& at, const RobotModel& robot, double duration, GaitConfig* gait) {
  CheckMap(at, kGaitKeys);
  const int n_feet = robot.NumFeet();
  if (const At a = Child(at, "steps_per_foot"); a.present) {
    gait->steps_per_foot = ReadInt(a, 0, kMaxStepsPerFoot);
  }
  if (const At a = Child(at, "optimize_timing"); a.present) gait->optimize_timing = ReadBool(a);
  if (const At a = Child(at, "phase_duration_bounds"); a.present) {
    if (!a.node.IsSequence() || a.node.size() != 2) {
      Fail(a, "expected a list of 2 numbers [min, max] [s], got " + Describe(a));
    }
    const double lo = ReadPositive(Element(a, 0));
    const At hi_at = Element(a, 1);
    const double hi = ReadNumber(hi_at);
    if (!(hi >= lo)) {
      Fail(hi_at, "must be >= the minimum " + FormatNumber(lo) + ", got " + Got(hi_at));
    }
    gait->phase_duration_bounds = Eigen::Vector2d(lo, hi);
  }
  if (const At a = Child(at, "switch_time_window"); a.present) {
    gait->switch_time_window = ReadPositive(a);
  }
  const At pattern = Child(at, "pattern");
  const At phases = Child(at, "phases");
  if (Given(phases)) {
    if (pattern.present && !(pattern.node.IsScalar() &&
                             EqualsIgnoreCase(pattern.node.Scalar(), "explicit"))) {
      Fail(pattern, "give either gait.pattern or gait.phases, not both (explicit phases make the "
                    "pattern 'explicit')");
    }
    gait->pattern = "explicit";
    gait->phases = ReadPhases(phases, robot, duration);
    ReadFallbackPattern(Child(at, "fallback_pattern"), robot, gait);
    return;
  }
  gait->phases.clear();
  if (pattern.present) {
    std::vector<std::string> names;
    for (const auto& info : GaitPatterns()) names.push_back(info.name);
    const std::string got = ReadText(pattern, "a gait pattern name (" + JoinNames(names) + ")");
    if (EqualsIgnoreCase(got, "explicit")) {
      Fail(pattern, "pattern 'explicit' needs gait.phases: one {contact_at_start, durations} "
                    "per foot (" + JoinNames(FootNames(robot)) + ")");
    }
    const GaitPatternInfo* info = FindPattern(got);
    if (!info) Fail(pattern, UnknownNameMessage("gait pattern", got, names, true));
    gait->pattern = info->name;
  } else {
    gait->pattern = DefaultPattern(n_feet);
  }
  const GaitPatternInfo* info = FindPattern(gait->pattern);
  const auto fits = PatternsFor(n_feet);
  if (!info || !PatternFits(*info, n_feet)) {
    std::vector<std::string> counts;
    if (info) {
      for (int n : info->n_feet) counts.push_back(std::to_string(n));
    }
    Fail(pattern, "gait pattern '" + gait->pattern + "'" +
                    (pattern.present ? "" : " (the default)") + " is for robots with " +
                    (counts.empty() ? "other numbers of" : JoinNames(counts, " or ")) +
                    " feet; robot '" + robot.name + "' has " + std::to_string(n_feet) + "; " +
                    (fits.empty() ? "give explicit gait.phases"
                                  : "patterns for it: " + JoinNames(fits) +
                                        " (or explicit gait.phases)"));
  }
  try {
    MakeGait(gait->pattern, n_feet, gait->steps_per_foot, duration);
  } catch (const std::invalid_argument& e) {
    Fail(pattern, e.what());
  }
  ReadFallbackPattern(Child(at, "fallback_pattern"), robot, gait);
}

void ReadDiscretization(const At& at, Discretization* d) {
  CheckMap(at, kDiscretizationKeys);
  if (const At a = Child(at, "base_poly_duration"); a.present) {
    d->base_poly_duration = ReadPositive(a);
  }
  if (const At a = Child(at, "dt_dynamics"); a.present) d->dt_dynamics = ReadPositive(a);
  if (const At a = Child(at, "dt_range_of_motion"); a.present) {
    d->dt_range_of_motion = ReadPositive(a);
  }
  if (const At a = Child(at, "polys_per_swing"); a.present) d->polys_per_swing = ReadInt(a, 1);
  if (const At a = Child(at, "polys_per_stance_force"); a.present) {
    d->polys_per_stance_force = ReadInt(a, 1);
  }
}

void ReadZmpVertex(const At& at, ZmpVertexConfig* z) {
  CheckMap(at, kZmpVertexKeys);
  if (const At a = Child(at, "poly_duration"); a.present) z->poly_duration = ReadPositive(a);
  if (const At a = Child(at, "cop_dt"); a.present) z->cop_dt = ReadPositive(a);
  if (const At a = Child(at, "robustness_weight"); a.present) {
    z->robustness_weight = ReadNonNegative(a);
  }
  if (const At a = Child(at, "swing_height"); a.present) z->swing_height = ReadNonNegative(a);
  if (const At a = Child(at, "max_foot_yaw"); a.present) z->max_foot_yaw = ReadNonNegative(a);
}

void ReadSolver(const At& at, SolverConfig* s) {
  CheckMap(at, kSolverKeys);
  if (const At a = Child(at, "max_iter"); a.present) s->max_iter = ReadInt(a, 1);
  if (const At a = Child(at, "max_cpu_time"); a.present) s->max_cpu_time = ReadPositive(a);
  if (const At a = Child(at, "tol"); a.present) s->tol = ReadPositive(a);
  if (const At a = Child(at, "hessian"); a.present) {
    s->hessian = kHessianNames[ReadChoice(a, kHessianNames, "hessian approximation")];
  }
  if (const At a = Child(at, "linear_solver"); a.present) {
    s->linear_solver = kLinearSolverNames[ReadChoice(a, kLinearSolverNames, "linear solver")];
  }
  if (const At a = Child(at, "print_level"); a.present) s->print_level = ReadInt(a, 0, 12);
}

int ReadEvenSize(const At& at) {
  const int v = ReadInt(at, 1);
  if (v % 2 != 0) Fail(at, "must be a positive even number (video encoding), got " + Got(at));
  return v;
}

/// The `verify:` limits: one table for the key check, the reader and the writer. Every
/// limit is a positive number; range_of_motion may also be null (= reported only).
struct VerifyLimitKey {
  const char* key;
  double VerifyLimits::*value;
};
constexpr VerifyLimitKey kVerifyLimitKeys[] = {
    {"lin_residual_rms", &VerifyLimits::lin_residual_rms},
    {"ang_residual_rms", &VerifyLimits::ang_residual_rms},
    {"force_violation_rel", &VerifyLimits::force_violation_rel},
    {"penetration", &VerifyLimits::penetration},
    {"slip", &VerifyLimits::slip},
    {"stance_height", &VerifyLimits::stance_height},
    {"goal_tolerance", &VerifyLimits::goal_tolerance},
    {"omega_consistency", &VerifyLimits::omega_consistency},
    {"acceleration_consistency", &VerifyLimits::acceleration_consistency},
    {"range_of_motion", &VerifyLimits::range_of_motion}};
constexpr const char* kNullableVerifyKey = "range_of_motion";

void ReadVerify(const At& at, VerifyLimits* v) {
  std::vector<std::string> keys;
  for (const VerifyLimitKey& k : kVerifyLimitKeys) keys.push_back(k.key);
  CheckMap(at, keys);
  for (const VerifyLimitKey& k : kVerifyLimitKeys) {
    const At a = Child(at, k.key);
    if (!a.present) continue;
    const bool nullable = std::string(k.key) == kNullableVerifyKey;
    v->*k.value = (nullable && !Given(a)) ? std::numeric_limits<double>::infinity()
                                          : ReadPositive(a);
  }
}

const std::vector<std::string> kSwingClearanceKeys = {"enabled", "height", "samples"};

void ReadSwingClearance(const At& at, SwingClearanceConfig* c) {
  CheckMap(at, kSwingClearanceKeys);
  if (const At a = Child(at, "enabled"); a.present) {
    if (a.node.IsScalar() && EqualsIgnoreCase(a.node.Scalar(), "auto")) {
      c->mode = SwingClearanceConfig::Mode::kAuto;
    } else {
      bool on = false;
      if (!a.node.IsScalar() || !YAML::convert<bool>::decode(a.node, on)) {
        Fail(a, "expected auto, true or false, got " + Describe(a));
      }
      c->mode = on ? SwingClearanceConfig::Mode::kOn : SwingClearanceConfig::Mode::kOff;
    }
  }
  if (const At a = Child(at, "height"); a.present) c->height = ReadNonNegative(a);
  if (const At a = Child(at, "samples"); a.present) c->samples = ReadInt(a, 1, 20);
}

void ReadOutput(const At& at, OutputConfig* o) {
  CheckMap(at, kOutputKeys);
  if (const At a = Child(at, "sample_dt"); a.present) o->sample_dt = ReadPositive(a);
  const At render = Child(at, "render");
  CheckMap(render, kRenderKeys);
  RenderConfig& r = o->render;
  if (const At a = Child(render, "frames"); a.present) r.frames = ReadBool(a);
  if (const At a = Child(render, "video"); a.present) r.video = ReadBool(a);
  if (const At a = Child(render, "fps"); a.present) r.fps = ReadPositive(a);
  if (const At a = Child(render, "width"); a.present) r.width = ReadEvenSize(a);
  if (const At a = Child(render, "height"); a.present) r.height = ReadEvenSize(a);
}

// zmp_footholds block (formulation zmp_footholds only; docs/yaml-reference.md).
const std::vector<std::string> kZmpFootholdsKeys = {
    "max_step_length", "max_body_shift", "initial_stance_duration", "step_duration", "margin",
    "dt_zmp", "dt_reachability", "reach_radius", "walking_height", "swing_height",
    "step_sequence"};

/// A positive number [m], or `nominal` (sets *nominal).
void ReadPositiveOrNominal(const At& at, double* value, bool* nominal) {
  if (at.node.IsScalar() && at.node.Scalar() == "nominal") {
    *nominal = true;
    return;
  }
  if (!at.node.IsScalar()) Fail(at, "expected a number > 0 or 'nominal', got " + Describe(at));
  double v = 0;
  if (!YAML::convert<double>::decode(at.node, v)) {
    Fail(at, "expected a number > 0 or 'nominal', got " + Describe(at));
  }
  *value = ReadPositive(at);
  *nominal = false;
}

void ReadZmpFootholds(const At& at, const Problem& p, ZmpFootholdsConfig* c) {
  if (!at.present) return;
  if (p.formulation != Formulation::kZmpFootholds) {
    FailAtKey(at, "applies only to formulation zmp_footholds; this task uses " +
                      FormulationName(p.formulation));
  }
  CheckMap(at, kZmpFootholdsKeys);
  if (const At a = Child(at, "max_step_length"); a.present) c->max_step_length = ReadPositive(a);
  if (const At a = Child(at, "max_body_shift"); a.present) c->max_body_shift = ReadNonNegative(a);
  if (const At a = Child(at, "initial_stance_duration"); a.present) {
    c->initial_stance_duration = ReadPositive(a);
  }
  if (const At a = Child(at, "step_duration"); a.present) c->step_duration = ReadPositive(a);
  if (const At a = Child(at, "margin"); a.present) c->margin = ReadNonNegative(a);
  if (const At a = Child(at, "dt_zmp"); a.present) c->dt_zmp = ReadPositive(a);
  if (const At a = Child(at, "dt_reachability"); a.present) c->dt_reachability = ReadPositive(a);
  if (const At a = Child(at, "reach_radius"); a.present) {
    ReadPositiveOrNominal(a, &c->reach_radius, &c->reach_radius_nominal);
  }
  if (const At a = Child(at, "walking_height"); a.present) {
    ReadPositiveOrNominal(a, &c->walking_height, &c->walking_height_nominal);
  }
  if (const At a = Child(at, "swing_height"); a.present) c->swing_height = ReadNonNegative(a);
  if (const At a = Child(at, "step_sequence"); a.present) {
    if (!a.node.IsSequence() || a.node.size() == 0) {
      Fail(a, "expected a list of foot names (e.g. [LH, LF, RH, RF]), got " + Describe(a));
    }
    const std::vector<std::string> names = FootNames(p.robot);
    c->step_sequence.clear();
    for (size_t i = 0; i < a.node.size(); ++i) {
      const At e = Element(a, i);
      const std::string name = names[ReadChoice(e, names, "foot")];
      if (std::find(c->step_sequence.begin(), c->step_sequence.end(), name) !=
          c->step_sequence.end()) {
        Fail(e, "foot '" + name + "' appears twice; each foot steps once per cycle");
      }
      c->step_sequence.push_back(name);
    }
  }
}

/// A problem name also names its result directory: no path separators, not "." or "..".
std::string ReadProblemName(const At& at) {
  const std::string name = ReadText(at);
  const bool control = std::any_of(name.begin(), name.end(),
                                   [](unsigned char c) { return std::iscntrl(c) != 0; });
  if (name.find_first_of("/\\") != std::string::npos || name == "." || name == ".." || control) {
    Fail(at, "must not contain '/', '\\' or control characters, nor be '.' or '..' (it names "
             "the result directory), got '" + name + "'");
  }
  return name;
}

/// srbd_phase: a horizon the discretization and, with optimized timing, the phase-duration
/// bounds can hold. A horizon shorter than one base polynomial or one dynamics interval is
/// below the discretization the problem asks for (a policy: such a task is not a motion;
/// a horizon of 1e-12 s was accepted and ran to max_iter). A foot whose K phases cannot sum
/// to the horizon within [K min, K max] makes the phase_durations rows infeasible whatever
/// the solver does.
void CheckHorizon(const At& root, const Problem& p) {
  if (p.formulation != Formulation::kSrbdPhase) return;
  const At duration = Child(root, "duration");
  const Discretization& d = p.discretization;
  const struct {
    const char* key;
    double value;
    const char* what;
  } steps[] = {{"base_poly_duration", d.base_poly_duration, "one base polynomial"},
               {"dt_dynamics", d.dt_dynamics, "one dynamics interval"}};
  for (const auto& step : steps) {
    if (p.duration < step.value) {
      // At the duration if the file (or --set) gives it, else at the step that is too long.
      const At step_at = Child(Child(root, "discretization"), step.key);
      if (!duration.present && step_at.present) {
        Fail(step_at, "must be at most duration = " + FormatNumber(p.duration) + " s (" +
                          step.what + " within the horizon), got " + FormatNumber(step.value));
      }
      Fail(duration, "must be at least discretization." + std::string(step.key) + " = " +
                         FormatNumber(step.value) + " s (" + step.what + "), got " +
                         FormatNumber(p.duration));
    }
  }
  if (!p.gait.optimize_timing) return;
  const ContactSchedule schedule = ResolveSchedule(p);
  const double lo = p.gait.phase_duration_bounds[0], hi = p.gait.phase_duration_bounds[1];
  for (size_t f = 0; f < schedule.size(); ++f) {
    const size_t k = schedule[f].durations.size();
    if (k < 2) continue;  // a foot that never switches has no timing variables
    if (p.duration < k * lo - 1e-9 || p.duration > k * hi + 1e-9) {
      const At gait = Child(root, "gait");
      const At bounds = Child(gait, "phase_duration_bounds");
      Fail(bounds.present ? bounds : gait,
           "foot " + p.robot.feet[f].name + " has " + std::to_string(k) +
               " phases; with each phase's duration within [" + FormatNumber(lo) + ", " +
               FormatNumber(hi) + "] s they take " + ShortNumber(k * lo) + " to " +
               ShortNumber(k * hi) + " s, but duration = " + FormatNumber(p.duration) +
               " s (change duration, " +
               (p.gait.pattern == "explicit" ? "gait.phases" : "gait.steps_per_foot") +
               " or gait.phase_duration_bounds)");
    }
  }
}

Problem ReadProblem(const YAML::Node& doc, const Source& src, const std::string& default_name) {
  const At root(&src, doc, "", YAML::Mark::null_mark(), false);
  if (Given(root) && !doc.IsMap()) {
    Fail(root, "expected a mapping of problem keys (" + JoinNames(kTopKeys) + "), got " +
                   Describe(root));
  }
  CheckMap(root, kTopKeys);
  Problem p;
  p.name = default_name;
  p.source_file = src.file;
  if (const At a = Child(root, "name"); a.present) p.name = ReadProblemName(a);
  if (const At a = Child(root, "formulation"); a.present) {
    p.formulation = ReadEnum(a, FormulationNames(), "formulation");
  }
  p.robot = ReadRobot(Child(root, "robot"));
  const At terrain = Child(root, "terrain");
  p.terrain = ReadTerrain(terrain);
  CheckTerrainBuilds(terrain, p.terrain);
  if (const At a = Child(root, "duration"); a.present) p.duration = ReadPositive(a);

  const At initial = Child(root, "initial");
  CheckMap(initial, {"base", "feet"});
  ReadBase(Child(initial, "base"), &p.initial.base);
  ReadInitialFeet(Child(initial, "feet"), p.robot, &p.initial);

  const At goal = Child(root, "goal");
  CheckMap(goal, {"base", "free"});
  ReadBase(Child(goal, "base"), &p.goal.base);
  if (const At a = Child(goal, "free"); a.present) p.goal.free = ReadFree(a);
  CheckOnHeightMap(root, p);

  ReadGait(Child(root, "gait"), p.robot, p.duration, &p.gait);
  ReadDiscretization(Child(root, "discretization"), &p.discretization);
  ReadZmpVertex(Child(root, "zmp_vertex"), &p.zmp_vertex);
  ReadSolver(Child(root, "solver"), &p.solver);
  ReadOutput(Child(root, "output"), &p.output);
  ReadVerify(Child(root, "verify"), &p.verify);
  ReadSwingClearance(Child(root, "swing_clearance"), &p.swing_clearance);
  ReadZmpFootholds(Child(root, "zmp_footholds"), p, &p.zmp_footholds);
  CheckHorizon(root, p);
  // zmp_footholds: the phase planner sets the horizon (docs/formulation-zmp-footholds.md).
  if (p.formulation == Formulation::kZmpFootholds) p.duration = PlannedHorizon(p);
  NoteGoalSpot(root, &p);
  return p;
}

// ---------------------------------------------------------------------------------------------
// Writer: Problem -> YAML nodes.

/// Shortest of %.15g / %.16g / %.17g that reads back to exactly `v`.
std::string FormatNumber(double v) {
  char buffer[64];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", precision, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

YAML::Node Num(double v) { return YAML::Node(FormatNumber(v)); }

YAML::Node Flow(YAML::Node node) {
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

template <class Vector>
YAML::Node NumList(const Vector& v) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (int i = 0; i < static_cast<int>(v.size()); ++i) list.push_back(Num(v[i]));
  return Flow(list);
}

YAML::Node RobotToNode(const RobotModel& robot) {
  YAML::Node n(YAML::NodeType::Map);
  n["name"] = robot.name;
  n["mass"] = Num(robot.mass);
  YAML::Node inertia(YAML::NodeType::Sequence);
  for (int r = 0; r < 3; ++r) inertia.push_back(NumList(Eigen::Vector3d(robot.inertia_B.row(r))));
  n["inertia"] = Flow(inertia);
  bool same_range = true;
  for (const auto& f : robot.feet) {
    same_range = same_range && f.range_of_motion == robot.feet.front().range_of_motion;
  }
  YAML::Node feet(YAML::NodeType::Sequence);
  for (const auto& f : robot.feet) {
    YAML::Node foot(YAML::NodeType::Map);
    foot["name"] = f.name;
    foot["nominal"] = NumList(f.nominal_B);
    if (!same_range) foot["range_of_motion"] = NumList(f.range_of_motion);
    feet.push_back(Flow(foot));
  }
  n["feet"] = feet;
  if (same_range && !robot.feet.empty()) {
    n["range_of_motion"] = NumList(robot.feet.front().range_of_motion);
  }
  n["max_normal_force"] = Num(robot.max_normal_force);
  YAML::Node vertices(YAML::NodeType::Sequence);
  for (const auto& v : robot.foot_vertices) vertices.push_back(NumList(v));
  n["foot_vertices"] = Flow(vertices);
  YAML::Node visual(YAML::NodeType::Map);
  visual["leg_lengths"] = NumList(robot.visual.leg_lengths);
  visual["body_size"] = NumList(robot.visual.body_size);
  visual["mesh"] = robot.visual.mesh.empty() ? YAML::Node() : YAML::Node(robot.visual.mesh);
  visual["mesh_scale"] = Num(robot.visual.mesh_scale);
  visual["mesh_offset"] = NumList(robot.visual.mesh_offset);
  n["visual"] = Flow(visual);
  return n;
}

YAML::Node TerrainParamToNode(const TerrainConfig& c, const std::string& key) {
  if (key == "height") return Num(c.height);
  if (key == "start") return Num(c.start);
  if (key == "length") return Num(c.length);
  if (key == "width") return Num(c.width);
  if (key == "depth") return Num(c.depth);
  if (key == "ramp") return Num(c.ramp);
  if (key == "step_width") return Num(c.step_width);
  if (key == "step_heights") return NumList(c.step_heights);
  if (key == "top_width") return Num(c.top_width);
  if (key == "up_length") return Num(c.up_length);
  if (key == "down_length") return Num(c.down_length);
  if (key == "y_start") return Num(c.y_start);
  if (key == "slope") return Num(c.slope);
  if (key == "file") return YAML::Node(c.file);
  if (key == "origin") return NumList(c.origin);
  if (key == "resolution") return Num(c.resolution);
  if (key == "z_scale") return Num(c.z_scale);
  if (key == "z_offset") return Num(c.z_offset);
  throw std::logic_error("TerrainParamToNode: no writer for " + key);
}

YAML::Node TerrainToNode(const TerrainConfig& c) {
  YAML::Node n(YAML::NodeType::Map);
  n["type"] = TerrainTypeName(c.type);
  for (const auto& key : TerrainParams(c.type)) n[key] = TerrainParamToNode(c, key);
  n["friction"] = Num(c.friction);
  return n;
}

YAML::Node BaseToNode(const BaseState& base) {
  YAML::Node n(YAML::NodeType::Map);
  YAML::Node pos(YAML::NodeType::Sequence);
  pos.push_back(Num(base.pos.x()));
  pos.push_back(Num(base.pos.y()));
  pos.push_back(base.z_nominal ? YAML::Node(std::string("nominal")) : Num(base.pos.z()));
  n["pos"] = Flow(pos);
  n["rpy"] = NumList(base.rpy);
  n["lin_vel"] = NumList(base.lin_vel);
  n["ang_vel"] = NumList(base.ang_vel);
  return Flow(n);
}

YAML::Node ProblemToNode(const Problem& p) {
  YAML::Node n(YAML::NodeType::Map);
  n["name"] = p.name;
  n["formulation"] = FormulationName(p.formulation);
  n["robot"] = RobotToNode(p.robot);
  n["terrain"] = TerrainToNode(p.terrain);
  n["duration"] = Num(p.duration);

  YAML::Node initial(YAML::NodeType::Map);
  initial["base"] = BaseToNode(p.initial.base);
  if (p.initial.feet_nominal) {
    initial["feet"] = std::string("nominal");
  } else {
    YAML::Node feet(YAML::NodeType::Map);
    for (size_t i = 0; i < p.initial.feet.size() && i < p.robot.feet.size(); ++i) {
      feet[p.robot.feet[i].name] = NumList(p.initial.feet[i]);
    }
    initial["feet"] = feet;
  }
  n["initial"] = initial;

  YAML::Node goal(YAML::NodeType::Map);
  goal["base"] = BaseToNode(p.goal.base);
  YAML::Node free(YAML::NodeType::Sequence);
  for (const auto& c : p.goal.free) free.push_back(c);
  goal["free"] = Flow(free);
  n["goal"] = goal;

  YAML::Node gait(YAML::NodeType::Map);
  if (p.gait.pattern == "explicit") {
    YAML::Node phases(YAML::NodeType::Map);
    for (size_t i = 0; i < p.gait.phases.size() && i < p.robot.feet.size(); ++i) {
      YAML::Node foot(YAML::NodeType::Map);
      foot["contact_at_start"] = p.gait.phases[i].contact_at_start;
      foot["durations"] = NumList(p.gait.phases[i].durations);
      phases[p.robot.feet[i].name] = Flow(foot);
    }
    gait["phases"] = phases;
  } else {
    gait["pattern"] = p.gait.pattern;
  }
  gait["steps_per_foot"] = p.gait.steps_per_foot;
  gait["optimize_timing"] = p.gait.optimize_timing;
  gait["phase_duration_bounds"] = NumList(p.gait.phase_duration_bounds);
  gait["switch_time_window"] = Num(p.gait.switch_time_window);
  gait["fallback_pattern"] = p.gait.fallback_pattern;
  n["gait"] = gait;

  YAML::Node d(YAML::NodeType::Map);
  d["base_poly_duration"] = Num(p.discretization.base_poly_duration);
  d["dt_dynamics"] = Num(p.discretization.dt_dynamics);
  d["dt_range_of_motion"] = Num(p.discretization.dt_range_of_motion);
  d["polys_per_swing"] = p.discretization.polys_per_swing;
  d["polys_per_stance_force"] = p.discretization.polys_per_stance_force;
  n["discretization"] = d;

  if (p.formulation == Formulation::kZmpVertex) {
    YAML::Node z(YAML::NodeType::Map);
    z["poly_duration"] = Num(p.zmp_vertex.poly_duration);
    z["cop_dt"] = Num(p.zmp_vertex.cop_dt);
    z["robustness_weight"] = Num(p.zmp_vertex.robustness_weight);
    z["swing_height"] = Num(p.zmp_vertex.swing_height);
    z["max_foot_yaw"] = Num(p.zmp_vertex.max_foot_yaw);
    n["zmp_vertex"] = z;
  }

  YAML::Node s(YAML::NodeType::Map);
  s["max_iter"] = p.solver.max_iter;
  s["max_cpu_time"] = Num(p.solver.max_cpu_time);
  s["tol"] = Num(p.solver.tol);
  s["hessian"] = p.solver.hessian;
  s["linear_solver"] = p.solver.linear_solver;
  s["print_level"] = p.solver.print_level;
  n["solver"] = s;

  YAML::Node output(YAML::NodeType::Map);
  output["sample_dt"] = Num(p.output.sample_dt);
  YAML::Node render(YAML::NodeType::Map);
  render["frames"] = p.output.render.frames;
  render["video"] = p.output.render.video;
  render["fps"] = Num(p.output.render.fps);
  render["width"] = p.output.render.width;
  render["height"] = p.output.render.height;
  output["render"] = Flow(render);
  n["output"] = output;
  YAML::Node clearance(YAML::NodeType::Map);
  const SwingClearanceConfig& sc = p.swing_clearance;
  clearance["enabled"] = sc.mode == SwingClearanceConfig::Mode::kAuto ? YAML::Node("auto")
                         : YAML::Node(sc.mode == SwingClearanceConfig::Mode::kOn);
  clearance["height"] = Num(sc.height);
  clearance["samples"] = sc.samples;
  n["swing_clearance"] = Flow(clearance);
  YAML::Node verify(YAML::NodeType::Map);
  for (const VerifyLimitKey& k : kVerifyLimitKeys) {
    const double value = p.verify.*k.value;
    verify[k.key] = std::isfinite(value) ? Num(value) : YAML::Node(YAML::NodeType::Null);
  }
  n["verify"] = verify;
  if (p.formulation == Formulation::kZmpFootholds) {
    const ZmpFootholdsConfig& c = p.zmp_footholds;
    YAML::Node z(YAML::NodeType::Map);
    z["max_step_length"] = Num(c.max_step_length);
    z["max_body_shift"] = Num(c.max_body_shift);
    z["initial_stance_duration"] = Num(c.initial_stance_duration);
    z["step_duration"] = Num(c.step_duration);
    z["margin"] = Num(c.margin);
    z["dt_zmp"] = Num(c.dt_zmp);
    z["dt_reachability"] = Num(c.dt_reachability);
    z["reach_radius"] = c.reach_radius_nominal ? YAML::Node(std::string("nominal"))
                                               : Num(c.reach_radius);
    z["walking_height"] = c.walking_height_nominal ? YAML::Node(std::string("nominal"))
                                                   : Num(c.walking_height);
    z["swing_height"] = Num(c.swing_height);
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& name : c.step_sequence) seq.push_back(name);
    z["step_sequence"] = Flow(seq);
    n["zmp_footholds"] = z;
  }
  return n;
}

// ---------------------------------------------------------------------------------------------
// --set overrides.

/// One step of an override key path: a mapping key, or an index into a list.
struct PathStep {
  std::string key;   ///< mapping key (empty for an index)
  int index = -1;    ///< list index (>= 0) if key is empty
  int column = 1;    ///< 1-based column in the "key=value" text
  std::string path;  ///< display path up to and including this step
};

std::vector<PathStep> ParseOverrideKey(const std::string& key, int line) {
  std::vector<PathStep> steps;
  std::string path;
  size_t pos = 0;
  while (pos <= key.size()) {
    const size_t dot = std::min(key.find('.', pos), key.size());
    const std::string segment = key.substr(pos, dot - pos);
    const size_t bracket = segment.find('[');
    const std::string name = segment.substr(0, bracket);
    if (name.empty()) {
      throw InputError("--set", line, static_cast<int>(pos) + 1, key,
                       "empty key name in '" + key + "'");
    }
    path = JoinPath(path, name);
    steps.push_back({name, -1, static_cast<int>(pos) + 1, path});
    size_t b = bracket;
    while (b != std::string::npos) {
      const size_t close = segment.find(']', b);
      const std::string digits =
          close == std::string::npos ? "" : segment.substr(b + 1, close - b - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
          digits.size() > 6 || (close + 1 < segment.size() && segment[close + 1] != '[')) {
        throw InputError("--set", line, static_cast<int>(pos + b) + 1, key,
                         "expected a list index like [2] in '" + segment + "'");
      }
      path += "[" + digits + "]";
      steps.push_back({"", std::stoi(digits), static_cast<int>(pos + b) + 1, path});
      b = close + 1 < segment.size() ? close + 1 : std::string::npos;
    }
    pos = dot + 1;
  }
  return steps;
}

/// A scalar robot/terrain (preset or file) replaced by its full mapping, so that
/// `--set robot.mass=40` edits the preset the file names.
YAML::Node Expand(const Source& src, const PathStep& step, const YAML::Node& value,
                  YAML::Mark key_mark, bool present) {
  const At at(&src, value, step.path, key_mark, true, present);
  if (step.key == "robot") return RobotToNode(ReadRobot(at));
  return TerrainToNode(ReadTerrain(at));
}

void ApplyOverride(YAML::Node& root, Source& src, const std::string& text, int index) {
  const int line = index + 1;
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", line, 1, "",
                     "expected key.path=value (e.g. goal.base.pos=[2,0,0]), got '" + text + "'");
  }
  const std::string key = text.substr(0, eq);
  const std::string value_text = text.substr(eq + 1);
  const std::vector<PathStep> steps = ParseOverrideKey(key, line);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::ParserException& e) {
    throw InputError("--set", line, static_cast<int>(eq) + 2 + std::max(0, e.mark.column), key,
                     "invalid YAML value '" + value_text + "': " + e.msg);
  }

  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) return;  // ReadProblem reports the document
  YAML::Node current;
  current.reset(root);
  for (size_t i = 0; i < steps.size(); ++i) {
    const PathStep& step = steps[i];
    const bool last = i + 1 == steps.size();
    const std::string parent_path = i == 0 ? std::string("the document") : steps[i - 1].path;
    YAML::Node child;
    if (step.index < 0) {
      if (!current.IsMap()) {
        throw InputError("--set", line, step.column, step.path,
                         "cannot set a key inside '" + parent_path + "': it is not a mapping");
      }
      YAML::Mark key_mark = YAML::Mark::null_mark();
      bool present = false;
      for (auto it = current.begin(); it != current.end(); ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == step.key) {
          key_mark = it->first.Mark();
          present = true;
        }
      }
      child.reset(current[step.key]);
      if (last) {
        child = value;
        break;
      }
      const bool expandable = i == 0 && (step.key == "robot" || step.key == "terrain");
      if (expandable && (!present || child.IsNull() || child.IsScalar())) {
        child = Expand(src, step, child, key_mark, present && !child.IsNull());
      } else if (!present || child.IsNull()) {
        child = YAML::Node(steps[i + 1].index >= 0 ? YAML::NodeType::Sequence
                                                   : YAML::NodeType::Map);
      } else if (!child.IsMap() && !(child.IsSequence() && steps[i + 1].index >= 0)) {
        throw InputError("--set", line, steps[i + 1].column, steps[i + 1].path,
                         "cannot set '" + steps[i + 1].path + "': '" + step.path +
                             "' is not a mapping");
      }
    } else {
      if (!current.IsSequence()) {
        throw InputError("--set", line, step.column, step.path,
                         "'" + parent_path + "' is not a list");
      }
      const int size = static_cast<int>(current.size());
      if (step.index > size) {
        throw InputError("--set", line, step.column, step.path,
                         "index " + std::to_string(step.index) + " is out of range: '" +
                             parent_path + "' has " + std::to_string(size) + " elements");
      }
      if (step.index == size) current.push_back(YAML::Node());
      child.reset(current[step.index]);
      if (last) {
        child = value;
        break;
      }
      if (child.IsNull()) {
        child = YAML::Node(steps[i + 1].index >= 0 ? YAML::NodeType::Sequence
                                                   : YAML::NodeType::Map);
      }
    }
    current.reset(child);
  }

  OverrideSite site;
  site.index = index;
  site.path = steps.back().path;
  for (const auto& step : steps) site.prefixes.emplace_back(step.path, step.column);
  site.value_column = static_cast<int>(eq) + 2;
  src.overrides.push_back(site);
}

std::string DefaultName(const std::string& display_name) {
  const std::string stem = fs::path(display_name).stem().string();
  return stem.empty() ? "problem" : stem;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public functions.

Problem LoadProblemFromString(const std::string& yaml, const std::string& display_name,
                              const std::string& base_dir,
                              const std::vector<std::string>& overrides) {
  Source src{display_name, base_dir, {}};
  try {
    YAML::Node doc = ParseYaml(yaml, display_name);
    for (size_t i = 0; i < overrides.size(); ++i) {
      ApplyOverride(doc, src, overrides[i], static_cast<int>(i));
    }
    return ReadProblem(doc, src, DefaultName(display_name));
  } catch (const YAML::Exception& e) {
    // Safety net: no yaml-cpp exception leaves the loader.
    const bool known = !e.mark.is_null();
    throw InputError(display_name, known ? e.mark.line + 1 : 0, known ? e.mark.column + 1 : 0,
                     "", "YAML error: " + e.msg);
  }
}

Problem LoadProblem(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text;
  std::string why;
  if (!ReadFileText(path, &text, &why)) {
    throw InputError(path, 0, 0, "", "cannot read problem file: " + why);
  }
  return LoadProblemFromString(text, path, fs::path(path).parent_path().string(), overrides);
}

RobotModel LoadRobotPreset(const std::string& name) {
  const RobotPresetText* preset = FindRobotPreset(name);
  if (!preset) {
    throw InputError("", 0, 0, "robot", UnknownNameMessage("robot preset", name,
                                                           RobotPresetNames(), true));
  }
  try {
    return ParseRobotPreset(*preset, "");
  } catch (const YAML::Exception& e) {
    throw InputError("lib/robots/presets/" + preset->name + ".yaml", 0, 0, "",
                     "YAML error: " + e.msg);
  }
}

std::vector<std::string> RobotPresetNames() {
  std::vector<std::string> names;
  for (const auto& preset : RobotPresetTexts()) names.push_back(preset.name);
  return names;
}

std::string ProblemToYaml(const Problem& problem) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << ProblemToNode(problem);
  if (!out.good()) throw std::logic_error("ProblemToYaml: " + out.GetLastError());
  return "# towr-cli problem, fully resolved: every key explicit (docs/yaml-reference.md)\n" +
         std::string(out.c_str()) + "\n";
}

}  // namespace towr
