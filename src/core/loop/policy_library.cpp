#include "dtpp/core/loop/policy_library.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <stdexcept>

#include "dtpp/core/task_synthesis.hpp"

namespace dtpp {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Erases the entries whose policy only the map holds; returns how many.
template <class Map>
int eraseUnheld(Map& policies) {
  int n = 0;
  for (auto it = policies.begin(); it != policies.end();) {
    if (it->second.use_count() == 1) {
      it = policies.erase(it);
      ++n;
    } else {
      ++it;
    }
  }
  return n;
}

}  // namespace

PolicyLibrary::PolicyLibrary(const Momdp& planning_model, const GridWorld& world,
                             SynthesisOptions options)
    : model_(planning_model), world_(world), options_(options), prior_(priorBelief(world)) {}

PolicyLibrary::~PolicyLibrary() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    jobs_.clear();  // queued jobs are abandoned (nobody waits once the library goes)
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

PolicyLibrary::Key PolicyLibrary::keyOf(const TaskSpec& task) {
  std::vector<Cell> cells = task.goal;
  std::sort(cells.begin(), cells.end());
  std::vector<int> candidates = task.goal_candidates;
  std::sort(candidates.begin(), candidates.end());
  return {cells, candidates, static_cast<int>(task.secondary)};
}

TaskPolicyPtr PolicyLibrary::synthesize(const Key& key, int horizon) const {
  TaskSpec task;
  std::tie(task.goal, task.goal_candidates, std::ignore) = key;
  task.secondary = static_cast<SecondaryObjective>(std::get<2>(key));
  task.tf = horizon;
  return synthesizeTaskPolicy(model_, world_, task, prior_, {}, options_);
}

TaskPolicyPtr PolicyLibrary::storedFor(const Key& key, int horizon) const {
  auto it = cache_.find(key);
  return it != cache_.end() && it->second->horizon() >= horizon ? it->second : nullptr;
}

void PolicyLibrary::store(const Key& key, const TaskPolicyPtr& p) {
  TaskPolicyPtr& slot = cache_[key];
  if (!slot || slot->horizon() < p->horizon()) slot = p;
  peak_stored_ = std::max(peak_stored_, static_cast<int>(cache_.size()));
}

// Takes the worker's result for `key` (waiting for it without the lock): its pending entry holds
// the result, and so keeps it from eviction, until the task claims it.
TaskPolicyPtr PolicyLibrary::claimPending(const Key& key, std::unique_lock<std::mutex>& lock) {
  std::shared_future<TaskPolicyPtr> result = pending_.at(key).result;
  pending_.erase(key);
  lock.unlock();
  TaskPolicyPtr p = result.get();  // the step waits when the worker is late
  lock.lock();
  if (storedFor(key, 0) != p) {
    ++new_policies_;
    ++from_worker_;
  }
  store(key, p);
  return p;
}

TaskPolicyPtr PolicyLibrary::policy(const TaskSpec& task) {
  const Key key = keyOf(task);
  const int horizon = task.horizon();
  std::unique_lock<std::mutex> lock(mutex_);
  const auto t0 = std::chrono::steady_clock::now();
  auto pend = pending_.find(key);
  if (pend != pending_.end() && pend->second.horizon >= horizon) {
    TaskPolicyPtr p = claimPending(key, lock);
    synthesis_seconds_ += secondsSince(t0);
    return p;
  }
  if (TaskPolicyPtr p = storedFor(key, horizon)) return p;
  ++new_policies_;
  lock.unlock();
  TaskPolicyPtr p = synthesize(key, horizon);
  lock.lock();
  synthesis_seconds_ += secondsSince(t0);
  ++synthesized_;
  store(key, p);
  return p;
}

TaskPolicyPtr PolicyLibrary::policy(const std::vector<Cell>& goal, int horizon) {
  TaskSpec task;
  task.goal = goal;
  task.tf = horizon;
  task.secondary = options_.secondary;
  return policy(task);
}

void PolicyLibrary::startWorker(int lookahead_steps) {
  if (lookahead_steps < 1) throw std::invalid_argument("PolicyLibrary: lookahead below 1");
  std::lock_guard<std::mutex> lock(mutex_);
  if (worker_.joinable()) throw std::logic_error("PolicyLibrary: worker started twice");
  lookahead_ = lookahead_steps;
  worker_ = std::thread([this] { workerLoop(); });
}

void PolicyLibrary::prefetch(const TaskSpec& task) {
  const Key key = keyOf(task);
  const int horizon = task.horizon();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!worker_.joinable()) return;
  auto pend = pending_.find(key);
  if (pend != pending_.end() && pend->second.horizon >= horizon) return;
  if (TaskPolicyPtr stored = storedFor(key, horizon)) {
    // Stored: reserved (a ready result), so that eviction keeps it until the task claims it.
    std::promise<TaskPolicyPtr> ready;
    ready.set_value(stored);
    pending_[key] = {stored->horizon(), ready.get_future().share()};
    return;
  }
  Job job{key, horizon, {}};
  pending_[key] = {horizon, job.result.get_future().share()};
  jobs_.push_back(std::move(job));
  wake_.notify_one();
}

void PolicyLibrary::workerLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
    if (stop_) return;
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    lock.unlock();
    const auto t0 = std::chrono::steady_clock::now();
    TaskPolicyPtr p;
    std::exception_ptr error;  // e.g. SynthesisBudgetExceeded: rethrown by policy() on the step
    try {
      p = synthesize(job.key, job.horizon);
    } catch (...) {
      error = std::current_exception();
    }
    const double seconds = secondsSince(t0);
    lock.lock();
    worker_seconds_ += seconds;
    if (error) {
      job.result.set_exception(error);
      continue;
    }
    ++synthesized_;
    job.result.set_value(p);  // policy() stores it when the task claims it
  }
}

int PolicyLibrary::evictUnused() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (keep_all_) return 0;
  const int n = eraseUnheld(cache_);
  evicted_ += n;
  return n;
}

int PolicyLibrary::synthesized() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return synthesized_;
}
double PolicyLibrary::synthesisSeconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return synthesis_seconds_;
}
double PolicyLibrary::workerSeconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return worker_seconds_;
}
int PolicyLibrary::newPolicies() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return new_policies_;
}
int PolicyLibrary::fromWorker() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return from_worker_;
}
int PolicyLibrary::evicted() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return evicted_;
}
int PolicyLibrary::stored() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(cache_.size());
}
int PolicyLibrary::peakStored() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return peak_stored_;
}

}  // namespace dtpp
