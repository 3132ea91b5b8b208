#include "problem/did_you_mean.h"

#include <algorithm>
#include <cctype>

namespace towr {

std::string ToLower(const std::string& s) {
  std::string out = s;
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool EqualsIgnoreCase(const std::string& a, const std::string& b) {
  return ToLower(a) == ToLower(b);
}

int EditDistance(const std::string& a_in, const std::string& b_in) {
  const std::string a = ToLower(a_in);
  const std::string b = ToLower(b_in);
  const size_t n = a.size();
  const size_t m = b.size();
  // d[i][j]: distance between the first i characters of a and the first j of b.
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

std::string ClosestName(const std::string& got, const std::vector<std::string>& candidates) {
  const int limit = std::max<int>(1, static_cast<int>(got.size()) / 3);
  std::string best;
  int best_distance = limit + 1;
  for (const auto& c : candidates) {
    const int distance = EditDistance(got, c);
    if (distance < best_distance) {
      best = c;
      best_distance = distance;
    }
  }
  return best;
}

std::string JoinNames(const std::vector<std::string>& names, const std::string& separator) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += separator;
    out += names[i];
  }
  return out;
}

std::string UnknownNameMessage(const std::string& what, const std::string& got,
                               const std::vector<std::string>& valid, bool always_list) {
  std::string out = "unknown " + what + " '" + got + "'";
  const std::string suggestion = ClosestName(got, valid);
  if (!suggestion.empty()) {
    out += "; did you mean '" + suggestion + "'?";
    if (always_list) out += " (valid: " + JoinNames(valid) + ")";
  } else {
    out += "; valid: " + JoinNames(valid);
  }
  return out;
}

}  // namespace towr
