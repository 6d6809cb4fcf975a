#pragma once
// JSON instance files for dtpp_allocate and tests (format in docs/allocation.md):
//   {"agents": [1, 2, 3],
//    "tasks": [{"id": 1, "reward": [0, 10, 18], "arrived": [],
//               "candidates": [{"agent": 1, "reach_probability": 0.7, "expected_cost": 3.5}]}]}
// "arrived" is optional. expected_cost = -V_J >= 0. Unknown fields are errors (typos fail loudly).

#include <string>

#include "dtpp/core/allocation/allocation_problem.hpp"
#include "dtpp/core/allocation/allocation_result.hpp"

namespace dtpp {

/// Parses and validates (validateProblem) instance text; `source` names it in errors. The
/// result is in canonical form. Throws InputError naming source, field and value.
AllocationProblem parseAllocationInstance(const std::string& json_text, const std::string& source);
/// Reads `path` and parses it. Throws InputError (also when the file cannot be read).
AllocationProblem loadAllocationInstance(const std::string& path);
/// Instance JSON of `problem` (expected_cost written as -value_cost). parse(write(p)) == p.
std::string writeAllocationInstance(const AllocationProblem& problem);

/// {"solver": ..., "assignment": {"1": 2, "2": null}, "objective": x, "iterations": n,
///  "converged": b, "status": "...", "upper_bound": u (only when set)}; every agent of `problem`
/// appears in the assignment.
std::string allocationResultToJson(const AllocationProblem& problem, const AllocationResult& result,
                                   const std::string& solver);

}  // namespace dtpp
