#include "dtpp/runtime/kinematic_world.hpp"

namespace dtpp {

KinematicWorld::KinematicWorld(const Scenario& scenario, std::uint64_t seed)
    : sim_(scenario.world, scenario.model, seed) {
  for (const AgentSpec& a : scenario.agents) {
    members_.insert(a.id);
    cells_[a.id] = a.start;
  }
}

void KinematicWorld::submit(AgentId id, Time t, ActionId action) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (t != t_ || !members_.count(id) || pending_.count(id)) return;
  pending_[id] = action;
  if (pending_.size() == members_.size()) completeLocked();
}

void KinematicWorld::forceStep() {
  std::lock_guard<std::mutex> lock(mutex_);
  completeLocked();
}

void KinematicWorld::setMembers(const std::set<AgentId>& members) {
  std::lock_guard<std::mutex> lock(mutex_);
  members_ = members;
}

// Same order as ClosedLoop::step: all moves, one flip, observations in robot-id order.
void KinematicWorld::completeLocked() {
  std::vector<Cell> acted_from;
  std::map<AgentId, Cell> next = cells_;
  for (const auto& [id, cell] : cells_) {
    auto it = pending_.find(id);
    const ActionId a = it == pending_.end() ? grid_action::kIdle : it->second;
    next[id] = sim_.execute(cell, a);
    acted_from.push_back(cell);
  }
  sim_.flip(acted_from);
  auto& out = arrivals_[t_];
  for (const auto& [id, cell] : next) out[id] = {t_, cell, sim_.observe(cell)};
  cells_ = next;
  pending_.clear();
  arrivals_.erase(t_ - 8);  // keep a few steps for late readers
  ++t_;
}

std::optional<RobotArrival> KinematicWorld::arrival(AgentId id, Time t) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto step = arrivals_.find(t);
  if (step == arrivals_.end()) return std::nullopt;
  auto it = step->second.find(id);
  if (it == step->second.end()) return std::nullopt;
  return it->second;
}

Time KinematicWorld::step() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return t_;
}

std::map<AgentId, Cell> KinematicWorld::cells() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cells_;
}

EnvId KinematicWorld::trueEnv() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sim_.trueEnv();
}

}  // namespace dtpp
