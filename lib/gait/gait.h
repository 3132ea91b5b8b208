#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace towr {

/// One foot's alternating contact/swing phases (thesis 5.4.1).
struct FootPhases {
  bool contact_at_start = true;   ///< phase 0 is stance if true, swing otherwise
  std::vector<double> durations;  ///< [s] alternating stance/swing durations, sum = horizon

  /// Phase k is a stance (the phases alternate from contact_at_start).
  bool IsStance(size_t k) const { return contact_at_start == (k % 2 == 0); }
  /// The last phase is a stance (contact_at_start if there are no phases).
  bool EndsInStance() const {
    return durations.empty() ? contact_at_start : IsStance(durations.size() - 1);
  }
};

/// Per foot, in robot foot order.
using ContactSchedule = std::vector<FootPhases>;

/// A named gait pattern and the foot counts it exists for.
struct GaitPatternInfo {
  std::string name;         ///< e.g. "trot"
  std::vector<int> n_feet;  ///< robots it applies to (1 monoped, 2 biped, 4 quadruped)
  std::string description;
};

/// All named patterns (the one name table, used by YAML, `list` and errors).
const std::vector<GaitPatternInfo>& GaitPatterns();

/// Builds the schedule of a named pattern: an initial stand, cycles such that each foot
/// swings `steps_per_foot` times, a final stand; all durations scaled so each foot sums to
/// `horizon`. Quadruped patterns assume feet ordered LF, RF, LH, RH; biped L, R.
/// Throws std::invalid_argument if the pattern does not exist for n_feet or values are bad.
ContactSchedule MakeGait(const std::string& pattern, int n_feet, int steps_per_foot,
                         double horizon);

/// Number of swings (maximal runs of non-contact) of one foot.
int CountSwings(const FootPhases& foot);

/// Checks an explicit schedule: n_feet entries, durations > 0, each foot sums to horizon
/// within 1e-6. Returns an empty string if fine, otherwise what is wrong.
std::string CheckSchedule(const ContactSchedule& schedule, int n_feet, double horizon);

}  // namespace towr
