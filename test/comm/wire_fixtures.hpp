#pragma once
// LCM messages shared by the transport tests.

#include <dtpp_lcm/ack_t.hpp>
#include "dtpp/core/types.hpp"

namespace dtpp::test {

/// A valid ack_t (transfer acknowledgement) for `addressee` about `step`.
inline dtpp_lcm::ack_t transferAck(AgentId addressee, int step) {
  dtpp_lcm::ack_t a{};
  a.kind = dtpp_lcm::ack_t::KIND_TRANSFER_ACK;
  a.step = step;
  a.addressee = addressee;
  a.admitted = a.task = a.resend_round = dtpp_lcm::ack_t::NONE;
  a.resend_channel = dtpp_lcm::ack_t::NONE;
  return a;
}

}  // namespace dtpp::test
