#include "factored_backup.hpp"

#include <algorithm>

namespace dtpp::detail {
namespace {

// T_e (w_g o alpha_k) for every observation group g and pair k of a successor's alpha set: the
// projection of the successor's value through one observation group, before weighting by T_s.
struct Projection {
  int env = 0, obs = 0;
  StateId next = 0;
  int groups = 0;
  std::vector<Eigen::MatrixXd> reach, value;  // per group, E x K (the first `groups` entries)
  std::vector<Eigen::VectorXd> mass;          // per group, T_e w_g
};

// The alpha pair chosen at every belief point (row) for each group of one projection weighted
// by T_s; `pattern` is -1 when T_s is constant over e (then the choice is shared by all actions).
struct Selection {
  int projection = 0, pattern = -1;
  std::vector<std::vector<int>> choice;  // per group (the first `groups`), per belief point
  bool uniform = false;                  // the same pair at every point (choice[g][0])
};

// A weighted term of an action's backed-up vector: projection group g, pair chosen by selection.
struct Term {
  const Branch* branch;
  int projection, selection, group;
};

// The backed-up vectors of one action: distinct columns and the column of every belief point.
struct ActionVectors {
  int columns = 0;
  std::vector<Eigen::VectorXd> reach, value;  // the first `columns` entries
  std::vector<int> column_of;                 // per belief point
};

// Every buffer of a backup, kept per thread from one (h, s) to the next: once the sizes have been
// seen, a backup allocates nothing but the alpha set it returns (allocation was 40 % of the CPU
// of a warehouse synthesis). Entries past the counts are stale and never read.
struct Scratch {
  std::vector<Projection> proj;
  std::vector<Selection> sel;
  size_t num_proj = 0, num_sel = 0;
  std::vector<Term> terms;
  std::vector<ActionVectors> acts;
  std::vector<int> tuples, tuple;  // distinct choice tuples, flat, terms.size() apart
  Eigen::MatrixXd weighted_reach, weighted_value, scores_reach, scores_value;
  Eigen::VectorXd weighted_mass, point_mass, mean_reach, mean_value;
  std::vector<Eigen::MatrixXd> reach_score, value_score;  // per action, nb x columns
  Eigen::MatrixXd columns_reach, columns_value;
};

Scratch& threadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

template <typename T>
T& slot(std::vector<T>& v, size_t i) {
  if (v.size() <= i) v.resize(i + 1);
  return v[i];
}

class BackupRun {
 public:
  BackupRun(const FactoredModel& m, const Eigen::MatrixXd& points, double tol, double vtol,
            const AlphaVectorPolicy& policy, int h, StateId s, Scratch& scratch)
      : m_(m),
        points_(points),
        tol_(tol),
        vtol_(vtol),
        policy_(policy),
        h_(h),
        s_(s),
        sc_(scratch) {
    sc_.num_proj = sc_.num_sel = 0;
  }

  // Terms of action a (in sc_.terms), creating the projections and selections they need.
  const std::vector<Term>& terms(ActionId a) {
    sc_.terms.clear();
    const size_t i = m_.index(s_, a);
    for (const Branch& br : m_.branches[i]) {
      const int p = projection(m_.env_of[i], br.next, m_.obs_of[m_.index(br.next, a)]);
      const int sel = selection(p, br, a);
      for (int g = 0; g < sc_.proj[p].groups; ++g) sc_.terms.push_back({&br, p, sel, g});
    }
    return sc_.terms;
  }
  const Projection& proj(int p) const { return sc_.proj[p]; }
  const Selection& sel(int k) const { return sc_.sel[k]; }

 private:
  int projection(int env, StateId next, int obs) {
    for (size_t p = 0; p < sc_.num_proj; ++p) {
      const Projection& pr = sc_.proj[p];
      if (pr.env == env && pr.next == next && pr.obs == obs) return static_cast<int>(p);
    }
    const AlphaSet& prev = policy_.at(h_ - 1, next);
    const Eigen::MatrixXd& t = m_.env_pool[env];
    const std::vector<Eigen::VectorXd>& groups = m_.obs_pool[obs];
    Projection& pr = slot(sc_.proj, sc_.num_proj);
    pr.env = env;
    pr.obs = obs;
    pr.next = next;
    pr.groups = static_cast<int>(groups.size());
    for (size_t g = 0; g < groups.size(); ++g) {
      const Eigen::VectorXd& w = groups[g];
      slot(pr.reach, g).noalias() = t * (w.asDiagonal() * prev.reach);
      slot(pr.value, g).noalias() = t * (w.asDiagonal() * prev.value);
      slot(pr.mass, g).noalias() = t * w;
    }
    return static_cast<int>(sc_.num_proj++);
  }

  int selection(int p, const Branch& br, ActionId a) {
    const int pattern = br.scale > 0.0 ? -1 : a;
    for (size_t k = 0; k < sc_.num_sel; ++k)
      if (sc_.sel[k].projection == p && sc_.sel[k].pattern == pattern) return static_cast<int>(k);
    const Projection& pr = sc_.proj[p];
    const AlphaSet& prev = policy_.at(h_ - 1, pr.next);
    Selection& out = slot(sc_.sel, sc_.num_sel);
    out.projection = p;
    out.pattern = pattern;
    out.uniform = prev.dominant >= 0;  // the same pair wins at every belief point
    for (int g = 0; g < pr.groups; ++g) {
      std::vector<int>& choice = slot(out.choice, g);
      if (out.uniform)
        choice.assign(points_.rows(), prev.dominant);
      else
        choose(pr, g, br, pattern, prev, choice);
    }
    return static_cast<int>(sc_.num_sel++);
  }

  // The pair of `prev` best at every belief point for group g of projection pr under branch br.
  void choose(const Projection& pr, int g, const Branch& br, int pattern, const AlphaSet& prev,
              std::vector<int>& choice) {
    // A constant T_s scales every score and the tolerance alike: leave it out.
    const Eigen::MatrixXd* wr = &pr.reach[g];
    const Eigen::MatrixXd* wv = &pr.value[g];
    const Eigen::VectorXd* we = &pr.mass[g];
    if (pattern >= 0) {
      sc_.weighted_reach.noalias() = br.ts.asDiagonal() * pr.reach[g];
      sc_.weighted_value.noalias() = br.ts.asDiagonal() * pr.value[g];
      sc_.weighted_mass.noalias() = br.ts.cwiseProduct(pr.mass[g]);
      wr = &sc_.weighted_reach;
      wv = &sc_.weighted_value;
      we = &sc_.weighted_mass;
    }
    sc_.scores_reach.noalias() = points_ * *wr;  // nb x K
    sc_.scores_value.noalias() = points_ * *wv;
    sc_.point_mass.noalias() = points_ * *we;
    choice.resize(points_.rows());
    int fallback = -1;  // branch impossible at the point: the pair best on average
    for (Eigen::Index b = 0; b < points_.rows(); ++b) {
      const double mass = sc_.point_mass[b];
      if (mass > 0.0) {
        choice[b] = selectPair(prev, sc_.scores_reach.row(b).transpose(),
                               sc_.scores_value.row(b).transpose(), tol_ * mass, vtol_ * mass);
        continue;
      }
      if (fallback < 0) {
        sc_.mean_reach = wr->colwise().sum().transpose();
        sc_.mean_value = wv->colwise().sum().transpose();
        fallback =
            selectPair(prev, sc_.mean_reach, sc_.mean_value, tol_ * we->sum(), vtol_ * we->sum());
      }
      choice[b] = fallback;
    }
  }

  const FactoredModel& m_;
  const Eigen::MatrixXd& points_;
  double tol_, vtol_;
  const AlphaVectorPolicy& policy_;
  int h_;
  StateId s_;
  Scratch& sc_;
};

// The index of `tuple` among the first `count` distinct tuples (flat, tuple.size() apart), or -1.
int findTuple(const std::vector<int>& tuples, int count, const std::vector<int>& tuple) {
  for (int c = 0; c < count; ++c)
    if (std::equal(tuple.begin(), tuple.end(), tuples.begin() + c * tuple.size())) return c;
  return -1;
}

void actionVectors(const BackupRun& run, const std::vector<Term>& terms,
                   const Eigen::VectorXd& cost, int nb, int ne, Scratch& sc, ActionVectors& out) {
  sc.tuples.clear();
  sc.tuple.resize(terms.size());
  out.columns = 0;
  out.column_of.assign(nb, 0);
  bool uniform = true;
  for (const Term& t : terms) uniform = uniform && run.sel(t.selection).uniform;
  if (uniform) nb = 1;  // every point has the tuple of point 0
  for (int b = 0; b < nb; ++b) {
    for (size_t t = 0; t < terms.size(); ++t)
      sc.tuple[t] = run.sel(terms[t].selection).choice[terms[t].group][b];
    const int found = findTuple(sc.tuples, out.columns, sc.tuple);
    if (found >= 0) {
      out.column_of[b] = found;
      continue;
    }
    Eigen::VectorXd& r = slot(out.reach, out.columns);
    Eigen::VectorXd& v = slot(out.value, out.columns);
    r.setZero(ne);
    v.setZero(ne);
    for (size_t t = 0; t < terms.size(); ++t) {
      const Projection& p = run.proj(terms[t].projection);
      const Branch& br = *terms[t].branch;
      r += br.ts.cwiseProduct(p.reach[terms[t].group].col(sc.tuple[t]));
      v += br.ts.cwiseProduct(p.value[terms[t].group].col(sc.tuple[t]));
    }
    v -= cost;
    sc.tuples.insert(sc.tuples.end(), sc.tuple.begin(), sc.tuple.end());
    out.column_of[b] = out.columns++;
  }
}

// At each belief point the lexicographically best action; identical pairs are merged.
AlphaSet chooseActions(const std::vector<ActionVectors>& acts, int na, int ne,
                       const Eigen::MatrixXd& points, double tol, double vtol, Scratch& sc) {
  const int nb = static_cast<int>(points.rows());
  if (static_cast<int>(sc.reach_score.size()) < na) {
    sc.reach_score.resize(na);
    sc.value_score.resize(na);
  }
  for (ActionId a = 0; a < na; ++a) {
    const int c = acts[a].columns;
    sc.columns_reach.resize(ne, c);
    sc.columns_value.resize(ne, c);
    for (int j = 0; j < c; ++j) {
      sc.columns_reach.col(j) = acts[a].reach[j];
      sc.columns_value.col(j) = acts[a].value[j];
    }
    sc.reach_score[a].noalias() = points * sc.columns_reach;  // nb x columns
    sc.value_score[a].noalias() = points * sc.columns_value;
  }
  AlphaSet set;
  std::vector<const Eigen::VectorXd*> out_r, out_v;
  for (int b = 0; b < nb; ++b) {
    const int a = lexicographicArgmax(
        na, tol, vtol, [&](int x) { return sc.reach_score[x](b, acts[x].column_of[b]); },
        [&](int x) { return sc.value_score[x](b, acts[x].column_of[b]); });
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
  set.finish(tol, vtol);
  return set;
}

}  // namespace

AlphaSet FactoredBackup::run(const AlphaVectorPolicy& policy, int h, StateId s) const {
  const int na = m_.num_actions, ne = m_.num_envs, nb = static_cast<int>(points_.rows());
  Scratch& sc = threadScratch();
  BackupRun run(m_, points_, tol_, vtol_, policy, h, s, sc);
  if (static_cast<int>(sc.acts.size()) < na) sc.acts.resize(na);
  std::vector<ActionVectors>& acts = sc.acts;
  for (ActionId a = 0; a < na; ++a)
    actionVectors(run, run.terms(a), m_.cost[m_.index(s, a)], nb, ne, sc, acts[a]);
  // One column per action and one action best at every weight: no per-point choice needed.
  bool single = true;
  for (ActionId a = 0; a < na; ++a) single = single && acts[a].columns == 1;
  if (single) {
    const int a = dominantIndex(
        na, tol_, vtol_, [&](int x) -> const Eigen::VectorXd& { return acts[x].reach[0]; },
        [&](int x) -> const Eigen::VectorXd& { return acts[x].value[0]; });
    if (a >= 0) {
      AlphaSet set{acts[a].reach[0], acts[a].value[0], {a}, 0};
      return set;
    }
  }
  return chooseActions(acts, na, ne, points_, tol_, vtol_, sc);
}

}  // namespace dtpp::detail
