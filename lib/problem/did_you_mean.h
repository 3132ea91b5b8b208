#pragma once
#include <string>
#include <vector>

namespace towr {

/// Edit distance with adjacent transpositions (optimal string alignment), case-insensitive:
/// "hqy" -> "hyq" is 1.
int EditDistance(const std::string& a, const std::string& b);

/// The candidate nearest to `got` if it is near enough to be a typo of it
/// (distance <= max(1, length / 3)), else an empty string. Ties go to the earlier candidate.
std::string ClosestName(const std::string& got, const std::vector<std::string>& candidates);

/// "unknown WHAT 'got'; did you mean 'x'?" if a candidate is near, otherwise
/// "unknown WHAT 'got'; valid: a, b, c". With `always_list` the valid names are appended
/// after a suggestion too: "unknown WHAT 'got'; did you mean 'x'? (valid: a, b, c)".
std::string UnknownNameMessage(const std::string& what, const std::string& got,
                               const std::vector<std::string>& valid, bool always_list = false);

/// "a, b, c".
std::string JoinNames(const std::vector<std::string>& names, const std::string& separator = ", ");

std::string ToLower(const std::string& s);
bool EqualsIgnoreCase(const std::string& a, const std::string& b);

}  // namespace towr
