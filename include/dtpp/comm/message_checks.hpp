#pragma once
// Range checks of decoded team messages against MessageLimits (issue 6, item 5) and the helper
// that fills the int16_t count fields from the vectors before publishing.
//
// checkMessage() returns nullptr when the message is acceptable, else a short static string
// naming the offending field. It checks every count against its vector (so an inconsistent
// message is never encoded), id membership, cell and action ranges, finiteness of doubles, and
// the structural rules stated in the .lcm files. It does not check the header's team,
// fingerprint or version; TeamTransport does that first and counts those separately.

#include <cstddef>
#include <cstdint>

#include "dtpp/comm/message_limits.hpp"
#include "dtpp/comm/team_channel.hpp"

namespace dtpp {

/// Largest element count an int16_t count field can hold.
constexpr int kMaxWireArray = 32767;

const char* checkMessage(const dtpp_lcm::barrier_t& m, const MessageLimits& lim);
const char* checkMessage(const dtpp_lcm::maxsum_batch_t& m, const MessageLimits& lim);
const char* checkMessage(const dtpp_lcm::resolution_t& m, const MessageLimits& lim);
const char* checkMessage(const dtpp_lcm::task_announce_t& m, const MessageLimits& lim);
const char* checkMessage(const dtpp_lcm::heartbeat_t& m, const MessageLimits& lim);
const char* checkMessage(const dtpp_lcm::join_request_t& m, const MessageLimits& lim);
const char* checkMessage(const dtpp_lcm::state_transfer_t& m, const MessageLimits& lim);
const char* checkMessage(const dtpp_lcm::ack_t& m, const MessageLimits& lim);
const char* checkMessage(const dtpp_lcm::task_values_t& m, const MessageLimits& lim);
/// Checks of the nested types, used by the above and exposed for tests.
const char* checkTask(const dtpp_lcm::task_t& t, const MessageLimits& lim);
const char* checkCell(const dtpp_lcm::cell_t& c, const MessageLimits& lim);
/// True when `id` is an allowed robot id.
bool agentAllowed(AgentId id, const MessageLimits& lim);

/// Sets every count field from the size of its vector (index-aligned arrays take the first
/// vector's size; checkMessage then catches a mismatch). A vector longer than kMaxWireArray sets
/// the count to -1 so that checkMessage rejects it.
void normalizeCounts(dtpp_lcm::barrier_t& m);
void normalizeCounts(dtpp_lcm::maxsum_batch_t& m);
void normalizeCounts(dtpp_lcm::resolution_t& m);
void normalizeCounts(dtpp_lcm::task_announce_t& m);
void normalizeCounts(dtpp_lcm::heartbeat_t& m);
void normalizeCounts(dtpp_lcm::join_request_t& m);
void normalizeCounts(dtpp_lcm::state_transfer_t& m);
void normalizeCounts(dtpp_lcm::ack_t& m);
void normalizeCounts(dtpp_lcm::task_values_t& m);
void normalizeCounts(dtpp_lcm::task_t& t);

}  // namespace dtpp
