#pragma once
// Random valid team messages and hostile byte buffers, for round-trip tests, fuzz tests and
// fault-injection tools (issue 6: "a fuzz test throws random and mutated bytes at every
// channel"). Everything is drawn from the generator passed in, so a seed reproduces a case.

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "dtpp/comm/message_limits.hpp"
#include "dtpp/comm/team_channel.hpp"
#include "dtpp/comm/transport_config.hpp"

namespace dtpp {

/// Fill every field except the header with random values that satisfy `lim` (ids drawn from
/// lim.agents when non-empty). Sizes stay small (a few elements) to keep tests fast.
void randomizeMessage(dtpp_lcm::barrier_t& m, const MessageLimits& lim, std::mt19937_64& rng);
void randomizeMessage(dtpp_lcm::maxsum_batch_t& m, const MessageLimits& lim, std::mt19937_64& rng);
void randomizeMessage(dtpp_lcm::resolution_t& m, const MessageLimits& lim, std::mt19937_64& rng);
void randomizeMessage(dtpp_lcm::task_announce_t& m, const MessageLimits& lim, std::mt19937_64& rng);
void randomizeMessage(dtpp_lcm::heartbeat_t& m, const MessageLimits& lim, std::mt19937_64& rng);
void randomizeMessage(dtpp_lcm::join_request_t& m, const MessageLimits& lim, std::mt19937_64& rng);
void randomizeMessage(dtpp_lcm::state_transfer_t& m, const MessageLimits& lim,
                      std::mt19937_64& rng);
void randomizeMessage(dtpp_lcm::ack_t& m, const MessageLimits& lim, std::mt19937_64& rng);
void randomizeMessage(dtpp_lcm::task_values_t& m, const MessageLimits& lim, std::mt19937_64& rng);

/// Header as TeamTransport would stamp it for `config` with `sender` and `seq`.
dtpp_lcm::header_t makeHeader(const TransportConfig& config, AgentId sender, std::int64_t seq);

/// Encoded random valid message of channel c's type, with a header for (config, sender, seq).
std::vector<std::uint8_t> randomValidBuffer(TeamChannel c, const TransportConfig& config,
                                            AgentId sender, std::int64_t seq, std::mt19937_64& rng);

/// Uniformly random bytes, length uniform in [0, max_size].
std::vector<std::uint8_t> randomBytes(std::mt19937_64& rng, std::size_t max_size);

/// One random mutation of `buf`: bit flips, byte overwrites, truncation, extension, insertion or
/// deletion, an int16/int32 field set to an extreme value (0, -1, 32767, INT_MIN, ...), or the
/// LCM hash replaced by another type's. Mostly keeps the type hash so decoding goes deep.
std::vector<std::uint8_t> mutateBytes(const std::vector<std::uint8_t>& buf, std::mt19937_64& rng);

}  // namespace dtpp
