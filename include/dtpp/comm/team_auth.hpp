#pragma once
// Authentication of team messages (issue 13) with libsodium's keyed BLAKE2b (crypto_generichash
// with the team key, 32-byte output; libsodium documents it as a MAC) under a key the team
// shares. Every message publish() sends is the LCM encoding followed by a 44-byte trailer (LCM
// tools decode the message and ignore the trailer):
//
//   "DTA2" | i64 send time (µs since the Unix epoch, big-endian) | 32-byte MAC
//
// The MAC covers the LCM channel name and its NUL, the encoded message (whose header carries
// team, sender, incarnation and per-channel sequence number) and the first 12 trailer bytes.
// Replay protection on top is ReplayFilter's job.
// Why BLAKE2b and not crypto_auth (HMAC-SHA-512-256, "DTA1" until 2026-12): every message is
// verified by every peer, and for the team's 60 to 900-byte messages keyed BLAKE2b costs a third
// of the HMAC (bench/results_auth.md).

#include <sodium.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace dtpp {

constexpr std::size_t kTeamKeyBytes = 32;  ///< crypto_generichash_KEYBYTES
constexpr std::size_t kAuthMacBytes = 32;  ///< crypto_generichash_BYTES
constexpr std::size_t kAuthTrailerBytes = 4 + 8 + kAuthMacBytes;
constexpr std::uint32_t kAuthTrailerMagic = 0x44544132u;  ///< "DTA2"
/// Environment variable naming the key file when no ~team_key_file parameter is given.
constexpr const char* kTeamKeyFileEnv = "DTPP_TEAM_KEY_FILE";

using TeamKey = std::array<std::uint8_t, kTeamKeyBytes>;

struct TeamAuthConfig {
  /// The team key; no value: messages are neither signed nor checked (as before issue 13).
  std::optional<TeamKey> key;
  /// Messages whose send time differs from the receiver's clock by more than this are dropped
  /// as stale: replayed traffic of a dead robot is refused even by a robot that never saw it.
  std::chrono::milliseconds freshness{5000};
  /// Sequence numbers accepted below the highest seen per (sender, channel), each once.
  int replay_window = 64;
  /// Wall clock in µs since the Unix epoch; empty: std::chrono::system_clock. Tests inject one.
  std::function<std::int64_t()> clock_us;

  bool enabled() const { return key.has_value(); }
  std::int64_t nowMicros() const;
};

/// Reads a key file: 64 hexadecimal characters (surrounding whitespace ignored), e.g. made by
/// `head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > team.key`. Throws InputError (file =
/// path, field "team_key") when the file cannot be read or is not such a key.
TeamKey loadTeamKeyFile(const std::string& path);

/// The key file to use: `param` when not empty, else $DTPP_TEAM_KEY_FILE, else "" (none).
std::string teamKeyFilePath(const std::string& param);

/// Signs and verifies trailers. Throws TransportError if libsodium cannot initialise.
class MessageAuthenticator {
 public:
  explicit MessageAuthenticator(const TeamKey& key);
  ~MessageAuthenticator();
  MessageAuthenticator(const MessageAuthenticator&) = delete;
  MessageAuthenticator& operator=(const MessageAuthenticator&) = delete;

  /// Appends the trailer for `channel` and the `bytes` already in `*message`.
  void sign(const std::string& channel, std::int64_t send_time_us,
            std::vector<std::uint8_t>* message) const;

  enum class Verdict : std::uint8_t { kOk, kNoTrailer, kBadMac };
  struct Result {
    Verdict verdict = Verdict::kNoTrailer;
    std::size_t message_size = 0;  ///< bytes before the trailer (kOk)
    std::int64_t send_time_us = 0;
  };
  /// Checks the trailer at the end of `data` in constant time.
  Result verify(const std::string& channel, const std::uint8_t* data, std::size_t size) const;

 private:
  void mac(const std::string& channel, const std::uint8_t* data, std::size_t size,
           const std::uint8_t* trailer_head, std::uint8_t* out) const;
  crypto_generichash_state keyed_;  // BLAKE2b state after the key, copied per message
};

}  // namespace dtpp
