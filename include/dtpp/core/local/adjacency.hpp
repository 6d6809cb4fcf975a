#pragma once
// State adjacency and the robot partition of the local path planning (paper Section IV,
// Definition of adjacency and procedure Obtain_partition of Algorithm 4 "multi-robot system
// planning").
//
// Two states s, s' are adjacent when there are actions a, a' and one environment e under which
// their possible successor sets intersect: T_s(s, a, e, s'') > 0 and T_s(s', a', e, s'') > 0.
// Robots whose current states are not adjacent can neither end in the same state nor swap states
// in one step whatever they do (a swap s -> s', s' -> s needs s' as a successor of s, and s' is its
// own successor under IDLE), so each connected component of the robot adjacency graph can be
// resolved on its own.

#include <vector>

#include "dtpp/core/momdp.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

/// The adjacency relation of a Momdp's states, computed once from the sparse transitions
/// (nothing here assumes a grid). Cost O(|E| * sum over s'' of |pre(s'')|^2) time, where pre(s'')
/// is the set of states that can reach s'' in one step, and O(sum of adjacency lists) memory.
class StateAdjacency {
 public:
  /// Precomputes the relation. The Momdp must be finalized; it is not referenced afterwards.
  explicit StateAdjacency(const Momdp& m);

  int numStates() const { return static_cast<int>(neighbors_.size()); }
  /// Whether s and t are adjacent (every state is adjacent to itself). Throws std::out_of_range
  /// for states outside [0, numStates()).
  bool adjacent(StateId s, StateId t) const;
  /// The states adjacent to s, s included, in increasing order.
  const std::vector<StateId>& neighbors(StateId s) const;

 private:
  std::vector<std::vector<StateId>> neighbors_;
};

/// Obtain_partition: connected components of the robot adjacency graph (robots i, j connected
/// when states[i] and states[j] are adjacent; robots sharing a state are connected too).
/// Returns groups of indices into `states`, each in increasing order, groups ordered by their
/// first index. Throws std::out_of_range for a state outside the model.
std::vector<std::vector<int>> obtainPartition(const StateAdjacency& adjacency,
                                              const std::vector<StateId>& states);

}  // namespace dtpp
