#include "dtpp/core/scenario_models.hpp"

#include <algorithm>

namespace dtpp {

int defaultSteps(const Scenario& s) {
  if (s.task_generator) return 100;  // generated tasks never end: a round number of steps
  int steps = 1;
  for (const TaskSpec& t : s.tasks) steps = std::max(steps, t.tf);
  return steps;
}

}  // namespace dtpp
