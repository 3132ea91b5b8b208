#include "gait/gait.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <iomanip>
#include <sstream>
#include <stdexcept>

// Gait patterns as sequences of whole-robot phases (duration [s], contact flag per foot), see
// docs/terrains-and-gaits.md. MakeGait() = stand + pattern body + stand, split per foot into
// alternating stance/swing durations (consecutive equal states merged), scaled to the horizon.
//
// Foot order: quadruped LF, RF, LH, RH; biped L, R; monoped the one foot.

namespace towr {

namespace {

using Contact = std::vector<bool>;  ///< per foot: true = in contact

struct Phase {
  double duration;  ///< [s] before scaling
  Contact contact;
};
using Sequence = std::vector<Phase>;

/// Builds the body of a pattern (without the initial and final stand) for `steps` swings/foot.
using Builder = std::function<Sequence(int steps)>;

struct PatternDef {
  std::string name;
  int n_feet;
  std::string description;
  Builder build;  ///< empty for "stand" (a single phase over the whole horizon)
  int held_up_foot = -1;  ///< a foot that stays in the air during the whole body (one swing)
};

// Foot indices.
constexpr int kLF = 0, kRF = 1, kLH = 2, kRH = 3;  // quadruped
constexpr int kL = 0, kR = 1;                        // biped

/// [s] initial/final stand by foot count (TOWR: monoped 0.5, biped 0.2, quadruped 0.3).
double StandDuration(int n_feet) {
  switch (n_feet) {
    case 1: return 0.5;
    case 2: return 0.2;
    default: return 0.3;
  }
}

/// Contact vector of n feet in which exactly the feet in `swinging` are in the air.
Contact Swing(int n_feet, std::initializer_list<int> swinging) {
  Contact c(n_feet, true);
  for (int f : swinging) c[f] = false;
  return c;
}

/// Contact vector of n feet in which exactly the feet in `stance` are on the ground.
Contact Stance(int n_feet, std::initializer_list<int> stance) {
  Contact c(n_feet, false);
  for (int f : stance) c[f] = true;
  return c;
}

bool NeverInContact(const Sequence& cycle, int foot) {
  return std::none_of(cycle.begin(), cycle.end(),
                      [foot](const Phase& p) { return p.contact[foot]; });
}

/// A cycle repeated so that every foot swings `steps` times. The body starts right after the
/// initial stand and is cut right before the landing that completes the last foot's
/// `steps`-th swing (that landing is the final stand); a foot that already finished its swings
/// stays in contact. With `hold_wrapped_feet`, a foot whose swing wraps around the cycle end
/// stays in contact at the start until its first touchdown of the cycle (no short first swing).
/// A foot that never touches down in the cycle (left_hop's right foot) has one long swing.
Sequence Cyclic(const Sequence& cycle, int steps, bool hold_wrapped_feet) {
  if (steps == 0) return {};
  const int n_feet = static_cast<int>(cycle.front().contact.size());
  Sequence seq;
  for (int k = 0; k < steps + 1; ++k) seq.insert(seq.end(), cycle.begin(), cycle.end());

  if (hold_wrapped_feet) {
    for (int f = 0; f < n_feet; ++f) {
      if (cycle.front().contact[f] || cycle.back().contact[f] || NeverInContact(cycle, f)) continue;
      for (size_t i = 0; i < cycle.size() && !seq[i].contact[f]; ++i) seq[i].contact[f] = true;
    }
  }

  size_t cut = 0;
  for (int f = 0; f < n_feet; ++f) {
    int swings = 0;
    bool prev = true;  // the initial stand
    for (size_t i = 0; i < seq.size(); ++i) {
      const bool c = seq[i].contact[f];
      if (prev && !c) ++swings;
      if (!prev && c && swings == steps) {  // touchdown ending the last swing
        for (size_t j = i; j < seq.size(); ++j) seq[j].contact[f] = true;
        cut = std::max(cut, i);
        break;
      }
      prev = c;
    }
  }
  seq.resize(cut);
  return seq;
}

/// Alternating single-group stances with flights in between, e.g. a run (R, flight, L, flight,
/// ...): 2*steps stance phases A, B, A, ..., B; the first (push-off from the stand) and the last
/// (landing into the stand) last stance/2, the others `stance`.
Sequence AlternatingWithFlight(const Contact& group_a, const Contact& group_b, double stance,
                               double flight, int steps) {
  Sequence seq;
  const int n_stances = 2 * steps;
  const Contact none(group_a.size(), false);
  for (int k = 0; k < n_stances; ++k) {
    const bool end = (k == 0 || k == n_stances - 1);
    seq.push_back({end ? 0.5 * stance : stance, k % 2 == 0 ? group_a : group_b});
    if (k < n_stances - 1) seq.push_back({flight, none});
  }
  return seq;
}

const std::vector<PatternDef>& PatternDefs() {
  static const std::vector<PatternDef> kDefs = [] {
    std::vector<PatternDef> d;
    auto cyclic = [](Sequence cycle, bool hold) {
      return [cycle, hold](int steps) { return Cyclic(cycle, steps, hold); };
    };
    const Contact all1(1, true), none1(1, false);
    const Contact all2(2, true), none2(2, false);
    const Contact all4(4, true), none4(4, false);

    // --- stand (every robot): all feet in contact for the whole horizon.
    for (int n : {1, 2, 4}) d.push_back({"stand", n, "all feet in contact, no steps", nullptr});

    // --- monoped
    d.push_back({"hop", 1, "stance 0.3 s, flight 0.3 s",
                 cyclic({{0.3, all1}, {0.3, none1}}, false)});

    // --- biped (L, R)
    d.push_back({"walk", 2, "R-only 0.3 s, both 0.05 s, L-only 0.3 s, both 0.05 s",
                 cyclic({{0.3, Swing(2, {kL})},
                         {0.05, all2},
                         {0.3, Swing(2, {kR})},
                         {0.05, all2}},
                        false)});
    d.push_back({"run", 2,
                 "R 0.3 s, flight 0.4 s, L 0.3 s, flight 0.4 s (half stances at the ends)",
                 [](int steps) {
                   return AlternatingWithFlight(Stance(2, {kR}), Stance(2, {kL}), 0.3, 0.4,
                                                steps);
                 }});
    d.push_back({"hop", 2, "both feet together: stance 0.15+0.15 s, flight 0.5 s",
                 cyclic({{0.15, all2}, {0.5, none2}, {0.15, all2}}, false)});
    d.push_back({"left_hop", 2,
                 "hops on the left foot (0.15+0.15 s stance, 0.4 s flight); the right foot is "
                 "held up throughout (one swing)",
                 cyclic({{0.15, Stance(2, {kL})}, {0.4, none2}, {0.15, Stance(2, {kL})}}, false),
                 kR});

    // --- quadruped (LF, RF, LH, RH)
    d.push_back({"walk", 4,
                 "overlapping lateral-sequence walk LH, LF, RH, RF: one foot swinging 0.25 s, "
                 "two feet swinging 0.13 s",
                 cyclic({{0.25, Swing(4, {kLH})},
                         {0.13, Swing(4, {kLH, kLF})},
                         {0.25, Swing(4, {kLF})},
                         {0.13, Swing(4, {kLF, kRH})},
                         {0.25, Swing(4, {kRH})},
                         {0.13, Swing(4, {kRH, kRF})},
                         {0.25, Swing(4, {kRF})},
                         {0.13, Swing(4, {kRF, kLH})}},
                        false)});
    d.push_back({"trot", 4,
                 "diagonal pairs LF+RH, RF+LH swing 0.4 s each, 0.1 s four-foot support between",
                 cyclic({{0.4, Swing(4, {kLF, kRH})},
                         {0.1, all4},
                         {0.4, Swing(4, {kRF, kLH})},
                         {0.1, all4}},
                        false)});
    d.push_back({"pace", 4,
                 "lateral pairs LF+LH, RF+RH swing 0.4 s each, 0.1 s four-foot support between",
                 cyclic({{0.4, Swing(4, {kLF, kLH})},
                         {0.1, all4},
                         {0.4, Swing(4, {kRF, kRH})},
                         {0.1, all4}},
                        false)});
    d.push_back({"bound", 4,
                 "hind pair 0.3 s, flight 0.15 s, front pair 0.3 s, flight 0.15 s (half stances "
                 "at the ends)",
                 [](int steps) {
                   return AlternatingWithFlight(Stance(4, {kLH, kRH}), Stance(4, {kLF, kRF}), 0.3,
                                                0.15, steps);
                 }});
    d.push_back({"gallop", 4,
                 "rotary gallop: touchdowns LH, RH, RF, LF 0.1 s apart, stance 0.3 s, flight 0.1 s",
                 cyclic({{0.1, Stance(4, {kLH})},
                         {0.1, Stance(4, {kLH, kRH})},
                         {0.1, Stance(4, {kLH, kRH, kRF})},
                         {0.1, Stance(4, {kRH, kRF, kLF})},
                         {0.1, Stance(4, {kRF, kLF})},
                         {0.1, Stance(4, {kLF})},
                         {0.1, none4}},
                        true)});
    d.push_back({"pronk", 4, "all four feet together: stance 0.15+0.15 s, flight 0.3 s",
                 cyclic({{0.15, all4}, {0.3, none4}, {0.15, all4}}, false)});
    d.push_back({"limp", 4,
                 "trot in which RH lands 0.1 s late and lifts 0.1 s early (stance 0.4 s vs 0.6 s)",
                 cyclic({{0.3, Swing(4, {kLF, kRH})},
                         {0.1, Swing(4, {kRH})},
                         {0.05, all4},
                         {0.3, Swing(4, {kRF, kLH})},
                         {0.05, all4},
                         {0.1, Swing(4, {kRH})}},
                        false)});
    return d;
  }();
  return kDefs;
}

std::string ToLower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string ValidPatternList(int n_feet) {
  std::string list;
  for (const auto& def : PatternDefs()) {
    if (def.n_feet != n_feet) continue;
    if (!list.empty()) list += ", ";
    list += def.name;
  }
  return list;
}

std::string Format(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

}  // namespace

int CountSwings(const FootPhases& foot) {
  int swings = 0;
  for (size_t i = 0; i < foot.durations.size(); ++i)
    if (!foot.IsStance(i)) ++swings;
  return swings;
}

const std::vector<GaitPatternInfo>& GaitPatterns() {
  static const std::vector<GaitPatternInfo> kPatterns = [] {
    std::vector<GaitPatternInfo> out;
    for (const auto& def : PatternDefs()) {
      auto it = std::find_if(out.begin(), out.end(),
                             [&](const GaitPatternInfo& p) { return p.name == def.name; });
      const std::string robot =
          def.n_feet == 1 ? "monoped" : def.n_feet == 2 ? "biped" : "quadruped";
      if (it == out.end()) {
        out.push_back({def.name, {def.n_feet}, robot + ": " + def.description});
      } else if (def.name == "stand") {
        it->n_feet.push_back(def.n_feet);  // same description for every robot
      } else {
        it->n_feet.push_back(def.n_feet);
        it->description += "; " + robot + ": " + def.description;
      }
    }
    for (auto& p : out) {
      if (p.name == "stand") p.description = "all feet in contact for the whole horizon";
    }
    return out;
  }();
  return kPatterns;
}

ContactSchedule MakeGait(const std::string& pattern, int n_feet, int steps_per_foot,
                         double horizon) {
  const std::string name = ToLower(pattern);
  const auto& defs = PatternDefs();
  const auto it = std::find_if(defs.begin(), defs.end(), [&](const PatternDef& d) {
    return d.name == name && d.n_feet == n_feet;
  });
  if (it == defs.end()) {
    const std::string valid = ValidPatternList(n_feet);
    if (valid.empty()) {
      throw std::invalid_argument("gait: no patterns for a robot with " + std::to_string(n_feet) +
                                  " feet (patterns exist for 1, 2 and 4 feet)");
    }
    throw std::invalid_argument("gait: unknown pattern '" + pattern + "' for " +
                                std::to_string(n_feet) + " feet; valid: " + valid);
  }
  if (steps_per_foot < 0) {
    throw std::invalid_argument("gait: steps_per_foot must be >= 0, got " +
                                std::to_string(steps_per_foot));
  }
  if (!(std::isfinite(horizon) && horizon > 0.0)) {
    throw std::invalid_argument("gait: horizon must be > 0, got " + Format(horizon));
  }

  // Whole-robot phase sequence.
  Sequence seq;
  const Contact all(n_feet, true);
  if (!it->build) {
    seq.push_back({horizon, all});  // stand
  } else {
    const double stand = StandDuration(n_feet);
    seq.push_back({stand, all});
    const Sequence body = it->build(steps_per_foot);
    seq.insert(seq.end(), body.begin(), body.end());
    seq.push_back({stand, all});
  }
  // The initial and final stands keep their length in seconds when they take at most a
  // quarter of the horizon (the robot needs that time to settle after its last touch-down:
  // scaled with a long body, a 0.3 s stand shrinks to ~0.1 s and the last landing must stop
  // the body within a few force pieces); only the body is scaled. Otherwise (short horizons)
  // everything is scaled alike.
  double total = 0.0;
  for (const auto& p : seq) total += p.duration;
  double scale = horizon / total;
  if (it->build && seq.size() > 2) {
    const double stands = seq.front().duration + seq.back().duration;
    if (stands <= 0.25 * horizon && total > stands) {
      scale = (horizon - stands) / (total - stands);
      seq.front().duration /= scale;
      seq.back().duration /= scale;
    }
  }

  // Per foot: merge consecutive phases with the same state, scale, make the sum exact.
  ContactSchedule schedule(n_feet);
  for (int f = 0; f < n_feet; ++f) {
    FootPhases& foot = schedule[f];
    foot.contact_at_start = seq.front().contact[f];
    bool state = foot.contact_at_start;
    foot.durations.push_back(0.0);
    for (const auto& p : seq) {
      if (p.contact[f] != state) {
        state = p.contact[f];
        foot.durations.push_back(0.0);
      }
      foot.durations.back() += p.duration * scale;
    }
    double sum_but_last = 0.0;
    for (size_t i = 0; i + 1 < foot.durations.size(); ++i) sum_but_last += foot.durations[i];
    foot.durations.back() = horizon - sum_but_last;

    // Internal consistency (a wrong pattern definition is a programming error).
    const bool held_up = (f == it->held_up_foot);
    const int expected = !it->build ? 0 : held_up ? std::min(steps_per_foot, 1) : steps_per_foot;
    if (CountSwings(foot) != expected || !foot.contact_at_start ||
        foot.durations.size() % 2 == 0 || foot.durations.back() <= 0.0) {
      throw std::logic_error("gait '" + name + "': foot " + std::to_string(f) + " has " +
                             std::to_string(CountSwings(foot)) + " swings, expected " +
                             std::to_string(expected));
    }
  }
  return schedule;
}

std::string CheckSchedule(const ContactSchedule& schedule, int n_feet, double horizon) {
  if (!(std::isfinite(horizon) && horizon > 0.0)) {
    return "horizon must be > 0, got " + Format(horizon);
  }
  if (static_cast<int>(schedule.size()) != n_feet) {
    return "expected " + std::to_string(n_feet) + " feet, got " +
           std::to_string(schedule.size());
  }
  for (int f = 0; f < n_feet; ++f) {
    const std::string foot = "foot " + std::to_string(f) + ": ";
    const auto& d = schedule[f].durations;
    if (d.empty()) return foot + "no phases";
    double sum = 0.0;
    for (size_t i = 0; i < d.size(); ++i) {
      if (!(std::isfinite(d[i]) && d[i] > 0.0)) {
        return foot + "durations[" + std::to_string(i) + "] must be > 0, got " + Format(d[i]);
      }
      sum += d[i];
    }
    if (std::abs(sum - horizon) > 1e-6) {
      return foot + "durations sum to " + Format(sum) + ", expected " + Format(horizon);
    }
  }
  return "";
}

}  // namespace towr
