#include "gait/gait.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace towr {
namespace {

constexpr int kLF = 0, kRF = 1, kLH = 2, kRH = 3;
constexpr int kL = 0, kR = 1;

/// Is the foot in contact at time t [s]? (phase boundaries belong to the later phase)
bool InContact(const FootPhases& foot, double t) {
  double t_end = 0.0;
  bool contact = foot.contact_at_start;
  for (double d : foot.durations) {
    t_end += d;
    if (t < t_end) return contact;
    contact = !contact;
  }
  return !contact;  // past the end: the last phase
}

/// Swings of a foot counted from the phase parity (independent of the library's CountSwings,
/// which the schedules under test are built with).
int SwingsByParity(const FootPhases& foot) {
  int swings = 0;
  for (size_t i = 0; i < foot.durations.size(); ++i) {
    if (foot.contact_at_start != (i % 2 == 0)) ++swings;
  }
  return swings;
}

/// Sample times strictly inside the horizon, avoiding exact phase boundaries.
std::vector<double> SampleTimes(double horizon, int n = 997) {
  std::vector<double> ts;
  for (int i = 0; i < n; ++i) ts.push_back((i + 0.5) * horizon / n);
  return ts;
}

TEST(GaitPatterns, TableListsTheSpecPatterns) {
  const auto& patterns = GaitPatterns();
  auto find = [&](const std::string& name) -> const GaitPatternInfo* {
    for (const auto& p : patterns)
      if (p.name == name) return &p;
    return nullptr;
  };
  const std::vector<std::pair<std::string, int>> expected = {
      {"hop", 1},   {"walk", 2},  {"run", 2},    {"hop", 2},   {"left_hop", 2},
      {"stand", 4}, {"walk", 4},  {"trot", 4},   {"pace", 4},  {"bound", 4},
      {"gallop", 4}, {"pronk", 4}, {"limp", 4}};
  for (const auto& [name, n] : expected) {
    const GaitPatternInfo* p = find(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_NE(std::find(p->n_feet.begin(), p->n_feet.end(), n), p->n_feet.end())
        << name << " for " << n << " feet";
  }
  std::vector<std::string> names;
  for (const auto& p : patterns) {
    EXPECT_FALSE(p.description.empty()) << p.name;
    EXPECT_FALSE(p.n_feet.empty()) << p.name;
    EXPECT_EQ(std::count(names.begin(), names.end(), p.name), 0) << "duplicate " << p.name;
    names.push_back(p.name);
  }
}

TEST(MakeGait, EveryPatternIsConsistent) {
  for (const auto& p : GaitPatterns()) {
    for (int n_feet : p.n_feet) {
      for (int steps : {0, 1, 2, 3, 5}) {
        for (double horizon : {0.7, 2.4, 4.4, 13.0}) {
          const std::string where = p.name + " n_feet " + std::to_string(n_feet) + " steps " +
                                    std::to_string(steps) + " T " + std::to_string(horizon);
          const ContactSchedule s = MakeGait(p.name, n_feet, steps, horizon);
          ASSERT_EQ(static_cast<int>(s.size()), n_feet) << where;
          EXPECT_EQ(CheckSchedule(s, n_feet, horizon), "") << where;
          for (int f = 0; f < n_feet; ++f) {
            const FootPhases& foot = s[f];
            double sum = 0.0;
            for (double d : foot.durations) {
              EXPECT_GT(d, 0.0) << where << " foot " << f;
              sum += d;
            }
            EXPECT_NEAR(sum, horizon, 1e-12) << where << " foot " << f;
            EXPECT_TRUE(foot.contact_at_start) << where << " foot " << f;
            EXPECT_EQ(foot.durations.size() % 2, 1u) << where << " foot " << f << " ends in swing";
            int expected = steps;
            if (p.name == "stand") expected = 0;
            if (p.name == "left_hop" && f == kR) expected = std::min(steps, 1);
            EXPECT_EQ(SwingsByParity(foot), expected) << where << " foot " << f;
          }
        }
      }
    }
  }
}

TEST(MakeGait, StandIsOnePhase) {
  const ContactSchedule s = MakeGait("stand", 4, 3, 2.5);
  for (const auto& foot : s) {
    ASSERT_EQ(foot.durations.size(), 1u);
    EXPECT_DOUBLE_EQ(foot.durations[0], 2.5);
  }
}

TEST(MakeGait, BipedWalkDurationsBeforeScaling) {
  // Unscaled: stand 0.2, [L swing 0.3, both 0.05, R swing 0.3], stand 0.2 -> total 1.05 s.
  const ContactSchedule s = MakeGait("walk", 2, 1, 1.05);
  const std::vector<double> left = {0.2, 0.3, 0.55}, right = {0.55, 0.3, 0.2};
  ASSERT_EQ(s[kL].durations.size(), 3u);
  ASSERT_EQ(s[kR].durations.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s[kL].durations[i], left[i], 1e-12);
    EXPECT_NEAR(s[kR].durations[i], right[i], 1e-12);
  }
}

TEST(MakeGait, ShortHorizonScalesEverything) {
  // The two 0.3 s stands take more than a quarter of both horizons: all phases scale alike.
  const ContactSchedule a = MakeGait("trot", 4, 3, 1.0);
  const ContactSchedule b = MakeGait("trot", 4, 3, 2.0);
  for (int f = 0; f < 4; ++f) {
    ASSERT_EQ(a[f].durations.size(), b[f].durations.size());
    for (size_t i = 0; i < a[f].durations.size(); ++i) {
      EXPECT_NEAR(2.0 * a[f].durations[i], b[f].durations[i], 1e-12);
    }
  }
}

TEST(MakeGait, LongHorizonKeepsTheStandsAndScalesTheBody) {
  // ANYmal's walk over 2.4 s: the stands keep 0.3 s (the robot settles after its last
  // touch-down), the body is scaled into the remaining 1.8 s, ratios within it kept.
  const double T = 2.4;
  const ContactSchedule s = MakeGait("walk", 4, 4, T);
  const ContactSchedule longer = MakeGait("walk", 4, 4, 2 * T - 0.6);
  double last_touchdown = 0;
  for (int f = 0; f < 4; ++f) {
    const auto& d = s[f].durations;
    EXPECT_GE(d.front(), 0.3 - 1e-12);
    EXPECT_GE(d.back(), 0.3 - 1e-12);
    last_touchdown = std::max(last_touchdown, T - d.back());
    ASSERT_EQ(d.size(), longer[f].durations.size());
    for (size_t i = 1; i + 1 < d.size(); ++i)  // body phases: twice as long in 2T - 0.6
      EXPECT_NEAR(2 * d[i], longer[f].durations[i], 1e-12);
  }
  EXPECT_NEAR(last_touchdown, T - 0.3, 1e-12);
}

TEST(MakeGait, PairsMoveTogether) {
  const double T = 3.0;
  const auto trot = MakeGait("trot", 4, 3, T);
  const auto pace = MakeGait("pace", 4, 3, T);
  const auto bound = MakeGait("bound", 4, 3, T);
  const auto pronk = MakeGait("pronk", 4, 3, T);
  const auto hop = MakeGait("hop", 2, 3, T);
  for (double t : SampleTimes(T)) {
    EXPECT_EQ(InContact(trot[kLF], t), InContact(trot[kRH], t)) << t;
    EXPECT_EQ(InContact(trot[kRF], t), InContact(trot[kLH], t)) << t;
    EXPECT_EQ(InContact(pace[kLF], t), InContact(pace[kLH], t)) << t;
    EXPECT_EQ(InContact(pace[kRF], t), InContact(pace[kRH], t)) << t;
    EXPECT_EQ(InContact(bound[kLF], t), InContact(bound[kRF], t)) << t;
    EXPECT_EQ(InContact(bound[kLH], t), InContact(bound[kRH], t)) << t;
    for (int f = 1; f < 4; ++f) EXPECT_EQ(InContact(pronk[0], t), InContact(pronk[f], t)) << t;
    EXPECT_EQ(InContact(hop[kL], t), InContact(hop[kR], t)) << t;
    // Trot and pace keep one pair on the ground at all times (no flight).
    EXPECT_TRUE(InContact(trot[kLF], t) || InContact(trot[kRF], t)) << t;
    EXPECT_TRUE(InContact(pace[kLF], t) || InContact(pace[kRF], t)) << t;
  }
}

TEST(MakeGait, QuadrupedWalkIsLateralSequence) {
  const double T = 6.0;
  const auto s = MakeGait("walk", 4, 3, T);
  for (double t : SampleTimes(T)) {
    int in_contact = 0;
    for (const auto& foot : s) in_contact += InContact(foot, t);
    EXPECT_GE(in_contact, 2) << t;
  }
  // First lift-off times (end of the first stance): LH, LF, RH, RF.
  EXPECT_LT(s[kLH].durations[0], s[kLF].durations[0]);
  EXPECT_LT(s[kLF].durations[0], s[kRH].durations[0]);
  EXPECT_LT(s[kRH].durations[0], s[kRF].durations[0]);
}

TEST(MakeGait, BipedRunHasFlightAndNoDoubleSupport) {
  const double T = 4.0;
  const auto s = MakeGait("run", 2, 4, T);
  const double t_begin = s[kL].durations[0];                // L lifts off after the stand
  const double t_end = T - s[kL].durations.back();          // L lands into the final stand
  bool flight_seen = false;
  for (double t : SampleTimes(T)) {
    if (t <= t_begin || t >= t_end) continue;
    EXPECT_FALSE(InContact(s[kL], t) && InContact(s[kR], t)) << t;
    flight_seen |= !InContact(s[kL], t) && !InContact(s[kR], t);
  }
  EXPECT_TRUE(flight_seen);
}

TEST(MakeGait, LimpHasShorterStanceOnRH) {
  const auto s = MakeGait("limp", 4, 4, 5.0);
  // Interior stances (not the first or last): RH's are shorter than LF's.
  ASSERT_GE(s[kRH].durations.size(), 5u);
  EXPECT_LT(s[kRH].durations[2], s[kLF].durations[2]);
  EXPECT_LT(s[kRH].durations[2], s[kRF].durations[2]);
}

TEST(MakeGait, GallopIsRotary) {
  const auto s = MakeGait("gallop", 4, 3, 4.0);
  // First touchdowns after the first swing: LH, RH, RF, LF.
  auto first_touchdown = [](const FootPhases& f) { return f.durations[0] + f.durations[1]; };
  EXPECT_LT(first_touchdown(s[kLH]), first_touchdown(s[kRH]));
  EXPECT_LT(first_touchdown(s[kRH]), first_touchdown(s[kRF]));
  EXPECT_LT(first_touchdown(s[kRF]), first_touchdown(s[kLF]));
}

TEST(MakeGait, NameIsCaseInsensitive) {
  EXPECT_EQ(MakeGait("TROT", 4, 2, 2.0)[0].durations, MakeGait("trot", 4, 2, 2.0)[0].durations);
}

TEST(MakeGait, InvalidInputThrows) {
  auto message = [](const std::string& pattern, int n_feet, int steps, double horizon) {
    try {
      MakeGait(pattern, n_feet, steps, horizon);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const std::string unknown = message("moonwalk", 4, 2, 2.0);
  EXPECT_NE(unknown.find("moonwalk"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("trot"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("gallop"), std::string::npos) << unknown;
  const std::string trot_biped = message("trot", 2, 2, 2.0);
  EXPECT_NE(trot_biped.find("left_hop"), std::string::npos) << trot_biped;
  EXPECT_EQ(trot_biped.find("gallop"), std::string::npos) << trot_biped;
  EXPECT_NE(message("walk", 1, 2, 2.0).find("hop"), std::string::npos);
  EXPECT_NE(message("walk", 3, 2, 2.0), "no exception");
  EXPECT_NE(message("walk", 4, -1, 2.0).find("steps_per_foot"), std::string::npos);
  EXPECT_NE(message("walk", 4, 2, 0.0).find("horizon"), std::string::npos);
  EXPECT_NE(message("walk", 4, 2, -1.0).find("horizon"), std::string::npos);
  EXPECT_NE(message("walk", 4, 2, std::numeric_limits<double>::quiet_NaN()).find("horizon"),
            std::string::npos);
}

TEST(CheckSchedule, ReportsProblems) {
  ContactSchedule s(2);
  s[0].durations = {1.0, 0.4, 1.0};
  s[1].durations = {1.0, 0.3, 1.0};
  EXPECT_EQ(CheckSchedule(s, 2, 2.4), "foot 1: durations sum to 2.3, expected 2.4");
  s[1].durations = {1.0, 0.4, 1.0};
  EXPECT_EQ(CheckSchedule(s, 2, 2.4), "");
  EXPECT_NE(CheckSchedule(s, 4, 2.4), "");
  s[0].durations = {1.5, -0.1, 1.0};
  EXPECT_NE(CheckSchedule(s, 2, 2.4).find("foot 0: durations[1] must be > 0"), std::string::npos);
  s[0].durations.clear();
  EXPECT_NE(CheckSchedule(s, 2, 2.4), "");
  EXPECT_NE(CheckSchedule(MakeGait("trot", 4, 2, 2.0), 4, 0.0), "");
}

TEST(FootPhases, StanceAlternatesFromTheFirstPhase) {
  const FootPhases walk{true, {0.3, 0.2, 0.3}};
  EXPECT_TRUE(walk.IsStance(0));
  EXPECT_FALSE(walk.IsStance(1));
  EXPECT_TRUE(walk.IsStance(2));
  EXPECT_TRUE(walk.EndsInStance());
  const FootPhases flight{false, {0.3, 0.2, 0.3}};
  EXPECT_FALSE(flight.IsStance(0));
  EXPECT_FALSE(flight.EndsInStance());
  EXPECT_FALSE((FootPhases{true, {0.3, 0.2}}.EndsInStance()));
  EXPECT_TRUE((FootPhases{true, {}}.EndsInStance()));
}

}  // namespace
}  // namespace towr
