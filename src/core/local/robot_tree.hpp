#pragma once
// One robot's forward tree of the local resolution (paper Algorithm 3): every open-loop action
// sequence of length <= T from the robot's state, with sequences that lead to the same state
// distribution at the same depth merged into one node. The joint search combines one node per
// robot; merging here is what lets it recognize equal joint distributions.

#include <cstdint>
#include <functional>
#include <vector>

#include "local_space.hpp"

namespace dtpp {
namespace detail {

struct RobotTree {
  int num_actions = 0;
  int words = 0;
  int lookahead = 0;
  /// Nodes of depth d are [level_begin[d], level_begin[d + 1]); d = 0..lookahead.
  std::vector<int> level_begin;
  std::vector<uint64_t> bits;   ///< Support bitset of node n at [n * words, (n + 1) * words).
  std::vector<int> dist_begin;  ///< Distribution of node n: [dist_begin[n], dist_begin[n+1]).
  std::vector<int> dist_state;  ///< Local states, increasing.
  std::vector<double> dist_prob;
  /// Edge (n, a) = n * num_actions + a, for nodes of depth < lookahead.
  std::vector<int> child;
  std::vector<double> reward;   ///< -expected cost, plus the terminal reward at depth D.
  std::vector<int> move_begin;  ///< Possible moves x -> y (x != y) of edge e are
  std::vector<uint64_t> moves;  ///< moves[move_begin[e] .. move_begin[e+1]), as x << 32 | y.
  std::vector<double> bound;    ///< Best own reward to go from node n (others ignored).
  std::vector<ActionId> order;  ///< Per inner node: actions by reward + bound(child), desc.
  double root_terminal = 0.0;   ///< Terminal reward when it falls at depth 0.
  ActionId idle = 0;

  int numNodes() const { return static_cast<int>(dist_begin.size()) - 1; }
  int numInner() const { return level_begin[lookahead]; }
  const uint64_t* support(int node) const { return &bits[static_cast<size_t>(node) * words]; }
  double q(int node, ActionId a) const {
    const int e = node * num_actions + a;
    return reward[e] + bound[child[e]];
  }
};

/// Builds the tree of a robot starting in local state `start`. `terminal(x)` is the terminal
/// reward in local state x, added when the node depth equals `terminal_depth` (pass -1 for a
/// robot without a task).
RobotTree buildRobotTree(const LocalSpace& space, int start, int lookahead, int terminal_depth,
                         const std::function<double(int)>& terminal, ActionId idle);

inline bool bitsIntersect(const uint64_t* a, const uint64_t* b, int words) {
  for (int w = 0; w < words; ++w)
    if (a[w] & b[w]) return true;
  return false;
}

/// Whether robot i taking a_i at node n_i and robot j taking a_j at node n_j (same depth) can
/// collide: a state possible for both after the step, or a possible swap x -> y, y -> x.
bool edgesConflict(const RobotTree& ti, int ni, ActionId ai, const RobotTree& tj, int nj,
                   ActionId aj);

}  // namespace detail
}  // namespace dtpp
