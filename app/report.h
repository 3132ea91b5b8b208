#pragma once
// Text reports shared by several subcommands.
#include <ostream>
#include <string>

#include "problem/problem.h"
#include "verify/verify.h"

namespace towr::app {

/// "<name> (<formulation>, robot <robot> with N feet, terrain <type>, T = <duration> s)".
std::string DescribeProblem(const Problem& problem);

/// Every metric of the independent check with its value, unit and (where checked) its limit,
/// then "PASS" or "FAIL" and the failure lines. `problem` supplies the robot mass for the
/// force limits.
void PrintVerifyReport(std::ostream& out, const Problem& problem, const VerifyReport& report);

/// "PASS" or "FAIL" followed by one indented line per failure, after `label`.
void PrintVerifyVerdict(std::ostream& out, const std::string& label, const VerifyReport& report);

}  // namespace towr::app
