#include "dtpp/runtime/admission.hpp"

#include <algorithm>
#include <string>

#include "dtpp/runtime/planner_runtime.hpp"

namespace dtpp {

Admission::Admission(AgentId self, const std::vector<AgentId>& agents, MessageStore& store,
                     RuntimeClock::Duration member_timeout)
    : self_(self), agents_(agents), store_(store), member_timeout_(seconds(member_timeout)) {}

void Admission::onJoinRequest(const Peer& from, const JoinRequestMessage& m) {
  // Not a sign of life of a member: a restarted robot's old place must time out.
  Request& r = requests_[from.id];
  r.cell_known = m.cell.has_value();
  if (m.cell) r.cell = *m.cell;
  r.heard = store_.waited();
}

void Admission::onTransferAck(const Peer& from, const TransferAck& m) {
  if (outgoing_ && from.id == outgoing_->receiver && m.step == outgoing_->step)
    outgoing_->acked = true;
}

std::optional<AgentId> Admission::choose(const std::set<AgentId>& v,
                                         const RuntimeTeamState& state) const {
  if (*v.begin() != self_) return std::nullopt;
  const std::map<AgentId, Cell> live = state.aliveCells();
  for (const auto& [r, j] : requests_) {
    if (v.count(r) || state.alive().count(r) || !j.cell_known) continue;
    if (store_.waited() - j.heard > member_timeout_) continue;
    if (!state.cells().count(r)) continue;
    const std::vector<Cell> possible = state.possibleCells(r);
    if (std::find(possible.begin(), possible.end(), j.cell) == possible.end()) continue;
    bool free = true;
    for (const auto& [id, c] : live) free = free && c != j.cell;
    if (free) return r;
  }
  return std::nullopt;
}

std::optional<AgentId> Admission::admitted(const ReadyMessage* lowest_ready,
                                           const std::set<AgentId>& v) const {
  if (!lowest_ready || !lowest_ready->admitted) return std::nullopt;
  const AgentId joiner = *lowest_ready->admitted;
  if (v.count(joiner) || std::find(agents_.begin(), agents_.end(), joiner) == agents_.end())
    return std::nullopt;
  return joiner;
}

void Admission::commit(Time t, const std::optional<AgentId>& admitted, const std::set<AgentId>& v,
                       const RuntimeTeamState& state, const Assignment& assignment) {
  if (outgoing_ && outgoing_->step <= t) outgoing_.reset();
  if (admitted && *v.begin() == self_)
    outgoing_ =
        Outgoing{*admitted, t + 1, encodeStateTransfer(state, assignment, *admitted), false};
}

void Admission::republish() {
  if (outgoing_ && !outgoing_->acked)
    for (const auto& p : outgoing_->parts) store_.wire().publish(p);
}

Joiner::Joiner(AgentId self, MessageStore& store, const Membership& membership, Options options)
    : self_(self), store_(store), membership_(membership), options_(std::move(options)) {}

void Joiner::onTransfer(const StateTransferPart& part) {
  if (joining_) {
    changed_ = assembler_.add(part) || changed_;
  } else if (part.step == joined_step_ && part.sender == transfer_sender_) {
    store_.wire().publish(TransferAck{part.step, part.sender});  // our ack was lost
  }
}

void Joiner::begin() {
  joining_ = true;
  assembler_.clear();
}

Time Joiner::join(Time total_steps, RuntimeTeamState& state, Assignment& assignment) {
  RuntimeClock& clock = store_.clock();
  const auto start = clock.now();
  auto next_join = clock.now();
  while (true) {
    if (options_.join_timeout.count() > 0 && clock.now() - start > options_.join_timeout)
      throw TeamTimeout("robot " + std::to_string(self_) + " was not admitted within " +
                        std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(
                                           options_.join_timeout)
                                           .count()) +
                        " ms");
    if (clock.now() >= next_join) {
      const std::optional<Cell> cell =
          options_.current_cell ? options_.current_cell() : std::nullopt;
      if (cell) store_.wire().publish(JoinRequestMessage{cell});
      next_join = clock.now() + options_.join_period;
    }
    store_.pollOnce(2);
    if (membership_.maxHeardStep() > total_steps) return total_steps + 1;  // the team finished
    if (!changed_) continue;
    changed_ = false;
    if (assembler_.tryRestore(state, assignment)) break;
  }
  joined_step_ = assembler_.step();
  transfer_sender_ = assembler_.sender();
  store_.wire().publish(TransferAck{joined_step_, transfer_sender_});
  joining_ = false;
  return joined_step_;
}

}  // namespace dtpp
