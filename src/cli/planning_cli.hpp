#pragma once
// Internal helpers shared by `fourws plan` and `fourws bench plan`.

#include <optional>
#include <string>
#include <vector>

#include "fourws/planning/path_planner.hpp"

namespace fourws::cli {

/// `--repeatable` (the library's PlanWork counts) or `--work POLLS,EVALS` (these counts, and
/// repeatable): the counts of repeatable planning, or none (every stage by the clock).
/// @throws std::invalid_argument naming --work and the bad text.
std::optional<planning::PlanWork> planWorkFromArgs(bool repeatable, const std::string& work);

/// The planning budget: `time` when --time was given, else 1 s, or kRepeatableGuard with
/// counted work (the budget is then only the guard; a tight guard would make it the clock).
inline constexpr double kRepeatableGuard = 10.0;
double planningBudget(bool time_given, double time, bool counted);

/// Help texts of the two flags (`fourws plan`, `fourws bench plan`; the demo words its own).
inline constexpr const char* kRepeatableHelp =
    "plan by work counts instead of the clock (the same path for a seed however fast or busy the "
    "machine); --time becomes the guard, 10 s unless given";
inline constexpr const char* kWorkHelp =
    "POLLS,EVALS: the counts of --repeatable (planner polls, refinement references; implies it)";

/// Runs a program (argv[0] is its path) without a shell; returns its exit status, or -1 when
/// it could not be started.
int runProgramNoShell(const std::vector<std::string>& argv);

/// Splits "a,b,c" into its non-empty parts.
std::vector<std::string> splitList(const std::string& text);

}  // namespace fourws::cli
