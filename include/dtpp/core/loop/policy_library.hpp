#pragma once
// Synthesized policies, shared by every task with the same goal set (paper: one MOMDP policy per
// task; a policy indexed by steps to go serves every task with that goal and a horizon up to its
// own). Policies are synthesized from the scenario prior with belief points reachable from every
// state, so a policy does not depend on when or in which order it was requested: every robot of a
// decentralized team builds the same library.
//
// Memory (issue 16): a warehouse policy holds ~80 MB, so the library drops the policy of a goal as
// soon as no task holds it any more (evictUnused(), called by TaskBook when tasks leave). A task
// keeps its own TaskPolicyPtr, so a policy still needed by a live task (in any copy of the team
// state) is never dropped; a goal that comes back is synthesized again, with the same values
// (synthesis is deterministic and a policy's levels do not depend on its horizon), so decisions
// do not depend on what the library happens to hold (Determinism.*, PolicyLibrary.* tests).
//
// Synthesis off the step path (issue 16 item 4): with startWorker(L), the team state announces
// the tasks that will enter in the next L steps (prefetch(); scenario tasks and the task
// generator are known ahead, see SharedTeamState) and a worker thread synthesizes them while the
// team steps. A task still enters at its t0; policy() then takes the worker's result, waiting for
// it if the worker is late. Decisions never depend on L or on timing, only the step time does.
// External tasks cannot be known ahead; the runtime prefetches them when the relay announces
// them for a later join step (RuntimeOptions::task_admission_delay).
// One cache for every kind of task: the key is the goal description (cells, candidates, objective).

#include <condition_variable>
#include <deque>
#include <future>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>
#include <vector>

#include "dtpp/core/scenario.hpp"
#include "dtpp/core/synthesis.hpp"

namespace dtpp {

class PolicyLibrary {
 public:
  /// `planning_model` must outlive the library.
  PolicyLibrary(const Momdp& planning_model, const GridWorld& world, SynthesisOptions options);
  ~PolicyLibrary();
  PolicyLibrary(const PolicyLibrary&) = delete;
  PolicyLibrary& operator=(const PolicyLibrary&) = delete;

  /// Policy of `task` (its goal cells, goal candidates and secondary objective) covering at least
  /// its horizon. A request with a longer horizon than the stored policy synthesizes a new one
  /// (levels up to the old horizon are identical). A prefetched task is taken from the worker
  /// (waiting for it if needed). Tasks with the same goal description share one policy.
  TaskPolicyPtr policy(const TaskSpec& task);
  /// The same for certain goal cells and the library's objective (benches, tests).
  TaskPolicyPtr policy(const std::vector<Cell>& goal, int horizon);

  /// Starts the worker thread; the team state prefetches the tasks of the next `lookahead_steps`
  /// steps (>= 1). Call once, before the first policy().
  void startWorker(int lookahead_steps);
  int lookaheadSteps() const { return lookahead_; }
  /// Queues `task` for the worker unless its goal is stored or queued with at least its
  /// horizon. No-op without a worker.
  void prefetch(const TaskSpec& task);

  /// Drops every stored policy that nothing outside the library holds; returns how many.
  int evictUnused();
  /// keep = true: never evict (evictUnused() does nothing), the library of earlier versions;
  /// used by tests and by warmed-up libraries that must not re-synthesize.
  void keepAll(bool keep) { keep_all_ = keep; }

  /// Policies synthesized (in the step or by the worker).
  int synthesized() const;
  /// Wall seconds policy() spent synthesizing or waiting for the worker (on the step path).
  double synthesisSeconds() const;
  /// Wall seconds of the worker's syntheses (off the step path).
  double workerSeconds() const;
  /// policy() calls that did not find the goal stored (synthesized in the step or taken from
  /// the worker): the steps in which a new task entered.
  int newPolicies() const;
  /// Of those, the ones the worker had synthesized (prefetched).
  int fromWorker() const;
  int evicted() const;
  /// Policies stored now, and the most stored at once.
  int stored() const;
  int peakStored() const;

 private:
  /// What a policy depends on besides the horizon: sorted goal cells, sorted goal candidates,
  /// the secondary objective.
  using Key = std::tuple<std::vector<Cell>, std::vector<int>, int>;
  struct Pending {
    int horizon = 0;
    std::shared_future<TaskPolicyPtr> result;
  };
  struct Job {
    Key key;
    int horizon = 0;
    std::promise<TaskPolicyPtr> result;
  };
  static Key keyOf(const TaskSpec& task);
  TaskPolicyPtr synthesize(const Key& key, int horizon) const;
  /// The stored policy of `key` if it covers `horizon`, else nullptr (mutex held).
  TaskPolicyPtr storedFor(const Key& key, int horizon) const;
  void store(const Key& key, const TaskPolicyPtr& p);  // mutex held
  TaskPolicyPtr claimPending(const Key& key, std::unique_lock<std::mutex>& lock);
  void workerLoop();

  const Momdp& model_;
  const GridWorld& world_;
  SynthesisOptions options_;
  Belief prior_;
  mutable std::mutex mutex_;
  std::map<Key, TaskPolicyPtr> cache_;
  std::map<Key, Pending> pending_;  // queued or being synthesized by the worker
  std::deque<Job> jobs_;
  std::condition_variable wake_;
  std::thread worker_;
  bool stop_ = false;
  int lookahead_ = 0;
  bool keep_all_ = false;
  int synthesized_ = 0;
  int new_policies_ = 0;
  int from_worker_ = 0;
  int evicted_ = 0;
  int peak_stored_ = 0;
  double synthesis_seconds_ = 0.0;
  double worker_seconds_ = 0.0;
};

}  // namespace dtpp
