#include "dtpp/core/allocation/allocation_result.hpp"

namespace dtpp {

const char* toString(AllocationStatus status) {
  switch (status) {
    case AllocationStatus::Converged:
      return "converged";
    case AllocationStatus::IterationLimit:
      return "iteration_limit";
    case AllocationStatus::Optimal:
      return "optimal";
    case AllocationStatus::NodeLimit:
      return "node_limit";
    case AllocationStatus::Heuristic:
      return "heuristic";
  }
  return "unknown";
}

}  // namespace dtpp
