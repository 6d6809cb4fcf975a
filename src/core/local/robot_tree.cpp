#include "robot_tree.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>
#include <unordered_map>

namespace dtpp {
namespace detail {
namespace {

// Distributions are merged when their supports agree and their probabilities agree to 2^-40:
// differences that small only come from summation order and do not change any decision.
constexpr double kKeyScale = 1099511627776.0;  // 2^40

void appendKey(std::string& key, int state, double p) {
  const int64_t q = std::llround(p * kKeyScale);
  char buf[sizeof(int) + sizeof(int64_t)];
  std::memcpy(buf, &state, sizeof(int));
  std::memcpy(buf + sizeof(int), &q, sizeof(int64_t));
  key.append(buf, sizeof(buf));
}

// Appends a node: its belief over states (sorted) and its state bitset.
void addNode(RobotTree& t, const std::vector<int>& states, const std::vector<double>& probs) {
  for (size_t k = 0; k < states.size(); ++k) {
    t.dist_state.push_back(states[k]);
    t.dist_prob.push_back(probs[k]);
  }
  t.dist_begin.push_back(static_cast<int>(t.dist_state.size()));
  t.bits.resize(t.bits.size() + t.words, 0);
  uint64_t* b = &t.bits[t.bits.size() - t.words];
  for (int s : states) b[s >> 6] |= uint64_t{1} << (s & 63);
}

// Bounds backwards; nodes of a deeper level have larger ids, so a reverse sweep works.
void computeBounds(RobotTree& t) {
  const int na = t.num_actions;
  t.bound.assign(t.numNodes(), 0.0);
  t.order.resize(static_cast<size_t>(t.numInner()) * na);
  for (int n = t.numInner() - 1; n >= 0; --n) {
    ActionId* ord = &t.order[static_cast<size_t>(n) * na];
    std::iota(ord, ord + na, 0);
    std::stable_sort(ord, ord + na, [&](ActionId l, ActionId r) { return t.q(n, l) > t.q(n, r); });
    t.bound[n] = t.q(n, ord[0]);
  }
}

}  // namespace

RobotTree buildRobotTree(const LocalSpace& sp, int start, int lookahead, int terminal_depth,
                         const std::function<double(int)>& terminal, ActionId idle) {
  RobotTree t;
  const int na = sp.num_actions;
  t.num_actions = na;
  t.words = sp.words;
  t.lookahead = lookahead;
  t.idle = idle;

  t.dist_begin.push_back(0);
  addNode(t, {start}, {1.0});
  t.level_begin = {0, 1};
  t.root_terminal = terminal_depth == 0 ? terminal(start) : 0.0;

  std::vector<double> acc(sp.size(), 0.0);
  std::vector<char> mark(sp.size(), 0);
  std::vector<int> touched, states;
  std::vector<double> probs;
  std::string key;
  for (int d = 0; d < lookahead; ++d) {
    std::unordered_map<std::string, int> level;
    const bool scored = d + 1 == terminal_depth;
    for (int n = t.level_begin[d]; n < t.level_begin[d + 1]; ++n) {
      for (ActionId a = 0; a < na; ++a) {
        double cost = 0.0;
        t.move_begin.push_back(static_cast<int>(t.moves.size()));
        for (int k = t.dist_begin[n]; k < t.dist_begin[n + 1]; ++k) {
          const int x = t.dist_state[k];
          const double p = t.dist_prob[k];
          const int row = x * na + a;
          cost += p * sp.cost[row];
          for (int r = sp.row_begin[row]; r < sp.row_begin[row + 1]; ++r) {
            const int y = sp.succ[r];
            if (!mark[y]) {
              mark[y] = 1;
              touched.push_back(y);
            }
            acc[y] += p * sp.prob[r];
            // x increases over k and y over r, so the moves come out sorted.
            if (y != x)
              t.moves.push_back((static_cast<uint64_t>(x) << 32) | static_cast<uint32_t>(y));
          }
        }
        std::sort(touched.begin(), touched.end());
        states.assign(touched.begin(), touched.end());
        probs.clear();
        key.clear();
        for (int y : touched) {
          probs.push_back(acc[y]);
          appendKey(key, y, acc[y]);
          acc[y] = 0.0;
          mark[y] = 0;
        }
        touched.clear();
        auto [it, inserted] = level.emplace(key, t.numNodes());
        if (inserted) addNode(t, states, probs);
        const int c = it->second;
        double r = -cost;
        if (scored) {
          double term = 0.0;
          for (int k = t.dist_begin[c]; k < t.dist_begin[c + 1]; ++k)
            term += t.dist_prob[k] * terminal(t.dist_state[k]);
          r += term;
        }
        t.child.push_back(c);
        t.reward.push_back(r);
      }
    }
    t.level_begin.push_back(t.numNodes());
  }
  t.move_begin.push_back(static_cast<int>(t.moves.size()));

  computeBounds(t);
  return t;
}

bool edgesConflict(const RobotTree& ti, int ni, ActionId ai, const RobotTree& tj, int nj,
                   ActionId aj) {
  const int ei = ni * ti.num_actions + ai, ej = nj * tj.num_actions + aj;
  const int ci = ti.child[ei], cj = tj.child[ej];
  const int w = ti.words;
  if (bitsIntersect(ti.support(ci), tj.support(cj), w)) return true;
  // A swap x -> y, y -> x needs y possible for j before and for i after, and x the other way.
  if (!bitsIntersect(ti.support(ci), tj.support(nj), w) ||
      !bitsIntersect(tj.support(cj), ti.support(ni), w))
    return false;
  const uint64_t* mj_begin = tj.moves.data() + tj.move_begin[ej];
  const uint64_t* mj_end = tj.moves.data() + tj.move_begin[ej + 1];
  for (int k = ti.move_begin[ei]; k < ti.move_begin[ei + 1]; ++k) {
    const uint64_t m = ti.moves[k];
    const uint64_t reversed = (m << 32) | (m >> 32);
    if (std::binary_search(mj_begin, mj_end, reversed)) return true;
  }
  return false;
}

}  // namespace detail
}  // namespace dtpp
