#include "factored_backup.hpp"

#include <algorithm>

namespace dtpp::detail {
namespace {

// T_e (w_g o alpha_k) for every observation group g and pair k of a successor's alpha set: the
// projection of the successor's value through one observation group, before weighting by T_s.
struct Projection {
  int env = 0, obs = 0;
  StateId next = 0;
  std::vector<Eigen::MatrixXd> reach, value;  // per group, E x K
  std::vector<Eigen::VectorXd> mass;          // per group, T_e w_g
};

// The alpha pair chosen at every belief point (row) for each group of one projection weighted
// by T_s; `pattern` is -1 when T_s is constant over e (then the choice is shared by all actions).
struct Selection {
  int projection = 0, pattern = -1;
  std::vector<std::vector<int>> choice;  // per group, per belief point
  bool uniform = false;                  // the same pair at every point (choice[g][0])
};

// A weighted term of an action's backed-up vector: projection group g, pair chosen by selection.
struct Term {
  const Branch* branch;
  int projection, selection, group;
};

class BackupRun {
 public:
  BackupRun(const FactoredModel& m, const Eigen::MatrixXd& points, double tol, double vtol,
            const AlphaVectorPolicy& policy, int h, StateId s)
      : m_(m), points_(points), tol_(tol), vtol_(vtol), policy_(policy), h_(h), s_(s) {}

  // Terms of action a, creating the projections and selections they need.
  std::vector<Term> terms(ActionId a) {
    std::vector<Term> out;
    const size_t i = m_.index(s_, a);
    for (const Branch& br : m_.branches[i]) {
      const int p = projection(m_.env_of[i], br.next, m_.obs_of[m_.index(br.next, a)]);
      const int sel = selection(p, br, a);
      for (size_t g = 0; g < proj_[p].reach.size(); ++g)
        out.push_back({&br, p, sel, static_cast<int>(g)});
    }
    return out;
  }
  const Projection& proj(int p) const { return proj_[p]; }
  const Selection& sel(int k) const { return sel_[k]; }

 private:
  int projection(int env, StateId next, int obs) {
    for (size_t p = 0; p < proj_.size(); ++p)
      if (proj_[p].env == env && proj_[p].next == next && proj_[p].obs == obs)
        return static_cast<int>(p);
    const AlphaSet& prev = policy_.at(h_ - 1, next);
    const Eigen::MatrixXd& t = m_.env_pool[env];
    Projection pr{env, obs, next, {}, {}, {}};
    for (const Eigen::VectorXd& w : m_.obs_pool[obs]) {
      pr.reach.push_back(t * (w.asDiagonal() * prev.reach));
      pr.value.push_back(t * (w.asDiagonal() * prev.value));
      pr.mass.push_back(t * w);
    }
    proj_.push_back(std::move(pr));
    return static_cast<int>(proj_.size()) - 1;
  }

  int selection(int p, const Branch& br, ActionId a) {
    const int pattern = br.scale > 0.0 ? -1 : a;
    for (size_t k = 0; k < sel_.size(); ++k)
      if (sel_[k].projection == p && sel_[k].pattern == pattern) return static_cast<int>(k);
    const Projection& pr = proj_[p];
    const AlphaSet& prev = policy_.at(h_ - 1, pr.next);
    Selection out{p, pattern, {}};
    if (prev.dominant >= 0) {  // the same pair wins at every belief point
      out.choice.assign(pr.reach.size(), std::vector<int>(points_.rows(), prev.dominant));
      out.uniform = true;
      sel_.push_back(std::move(out));
      return static_cast<int>(sel_.size()) - 1;
    }
    for (size_t g = 0; g < pr.reach.size(); ++g) {
      // A constant T_s scales every score and the tolerance alike: leave it out.
      const Eigen::MatrixXd wr = pattern < 0 ? pr.reach[g] : br.ts.asDiagonal() * pr.reach[g];
      const Eigen::MatrixXd wv = pattern < 0 ? pr.value[g] : br.ts.asDiagonal() * pr.value[g];
      const Eigen::VectorXd we = pattern < 0 ? pr.mass[g] : br.ts.cwiseProduct(pr.mass[g]);
      const Eigen::MatrixXd sr = points_ * wr, sv = points_ * wv;  // nb x K
      const Eigen::VectorXd mass = points_ * we;
      std::vector<int> choice(points_.rows());
      int fallback = -1;  // branch impossible at the point: the pair best on average
      for (Eigen::Index b = 0; b < points_.rows(); ++b) {
        if (mass[b] > 0.0) {
          choice[b] = selectPair(prev, sr.row(b).transpose(), sv.row(b).transpose(), tol_ * mass[b],
                                 vtol_ * mass[b]);
          continue;
        }
        if (fallback < 0)
          fallback = selectPair(prev, wr.colwise().sum().transpose(),
                                wv.colwise().sum().transpose(), tol_ * we.sum(), vtol_ * we.sum());
        choice[b] = fallback;
      }
      out.choice.push_back(std::move(choice));
    }
    sel_.push_back(std::move(out));
    return static_cast<int>(sel_.size()) - 1;
  }

  const FactoredModel& m_;
  const Eigen::MatrixXd& points_;
  double tol_, vtol_;
  const AlphaVectorPolicy& policy_;
  int h_;
  StateId s_;
  std::vector<Projection> proj_;
  std::vector<Selection> sel_;
};

// The backed-up vectors of one action: distinct columns and the column of every belief point.
struct ActionVectors {
  std::vector<Eigen::VectorXd> reach, value;
  std::vector<int> column_of;  // per belief point
};

ActionVectors actionVectors(const BackupRun& run, const std::vector<Term>& terms,
                            const Eigen::VectorXd& cost, int nb, int ne) {
  ActionVectors out;
  std::vector<std::vector<int>> tuples;
  out.column_of.assign(nb, 0);
  std::vector<int> tuple(terms.size());
  bool uniform = true;
  for (const Term& t : terms) uniform = uniform && run.sel(t.selection).uniform;
  if (uniform) nb = 1;  // every point has the tuple of point 0
  for (int b = 0; b < nb; ++b) {
    for (size_t t = 0; t < terms.size(); ++t)
      tuple[t] = run.sel(terms[t].selection).choice[terms[t].group][b];
    auto it = std::find(tuples.begin(), tuples.end(), tuple);
    if (it != tuples.end()) {
      out.column_of[b] = static_cast<int>(it - tuples.begin());
      continue;
    }
    Eigen::VectorXd r = Eigen::VectorXd::Zero(ne), v = Eigen::VectorXd::Zero(ne);
    for (size_t t = 0; t < terms.size(); ++t) {
      const Projection& p = run.proj(terms[t].projection);
      const Branch& br = *terms[t].branch;
      r += br.ts.cwiseProduct(p.reach[terms[t].group].col(tuple[t]));
      v += br.ts.cwiseProduct(p.value[terms[t].group].col(tuple[t]));
    }
    out.reach.push_back(std::move(r));
    out.value.push_back(v - cost);
    tuples.push_back(tuple);
    out.column_of[b] = static_cast<int>(tuples.size()) - 1;
  }
  return out;
}

}  // namespace

AlphaSet FactoredBackup::run(const AlphaVectorPolicy& policy, int h, StateId s) const {
  const int na = m_.num_actions, ne = m_.num_envs, nb = static_cast<int>(points_.rows());
  BackupRun run(m_, points_, tol_, vtol_, policy, h, s);
  std::vector<ActionVectors> acts;
  for (ActionId a = 0; a < na; ++a)
    acts.push_back(actionVectors(run, run.terms(a), m_.cost[m_.index(s, a)], nb, ne));
  // At each belief point the lexicographically best action; identical pairs are merged.
  bool single = true;
  for (ActionId a = 0; a < na; ++a) single = single && acts[a].reach.size() == 1;
  if (single) {
    const int a = dominantIndex(
        na, tol_, vtol_, [&](int x) { return acts[x].reach[0]; },
        [&](int x) { return acts[x].value[0]; });
    if (a >= 0) {
      AlphaSet set{acts[a].reach[0], acts[a].value[0], {a}, 0};
      return set;
    }
  }
  std::vector<Eigen::MatrixXd> reach_score(na), value_score(na);  // nb x columns, per action
  for (ActionId a = 0; a < na; ++a) {
    const int c = static_cast<int>(acts[a].reach.size());
    Eigen::MatrixXd r(ne, c), v(ne, c);
    for (int j = 0; j < c; ++j) {
      r.col(j) = acts[a].reach[j];
      v.col(j) = acts[a].value[j];
    }
    reach_score[a] = points_ * r;
    value_score[a] = points_ * v;
  }
  AlphaSet set;
  std::vector<const Eigen::VectorXd*> out_r, out_v;
  for (int b = 0; b < nb; ++b) {
    const int a = lexicographicArgmax(
        na, tol_, vtol_, [&](int x) { return reach_score[x](b, acts[x].column_of[b]); },
        [&](int x) { return value_score[x](b, acts[x].column_of[b]); });
    const Eigen::VectorXd& r = acts[a].reach[acts[a].column_of[b]];
    const Eigen::VectorXd& v = acts[a].value[acts[a].column_of[b]];
    bool duplicate = false;
    for (size_t k = 0; k < out_r.size() && !duplicate; ++k)
      duplicate = set.action[k] == a && (out_r[k] == &r || (*out_r[k] == r && *out_v[k] == v));
    if (duplicate) continue;
    out_r.push_back(&r);
    out_v.push_back(&v);
    set.action.push_back(a);
  }
  const int k = static_cast<int>(out_r.size());
  set.reach.resize(ne, k);
  set.value.resize(ne, k);
  for (int j = 0; j < k; ++j) {
    set.reach.col(j) = *out_r[j];
    set.value.col(j) = *out_v[j];
  }
  set.finish(tol_, vtol_);
  return set;
}

}  // namespace dtpp::detail
