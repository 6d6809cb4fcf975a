#include "dtpp/comm/team_auth.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "dtpp/comm/transport_error.hpp"
#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

void putBe(std::uint8_t* p, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i, v >>= 8) p[i] = static_cast<std::uint8_t>(v);
}
std::uint64_t getBe(const std::uint8_t* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = v << 8 | p[i];
  return v;
}

}  // namespace

std::int64_t TeamAuthConfig::nowMicros() const {
  if (clock_us) return clock_us();
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

TeamKey loadTeamKeyFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "team_key", "", "cannot read the team key file");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::size_t b = 0;
  while (b < text.size() && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  text = text.substr(b);
  TeamKey key{};
  std::size_t len = 0;
  const char* end = nullptr;
  if (text.size() != 2 * kTeamKeyBytes ||
      sodium_hex2bin(key.data(), key.size(), text.data(), text.size(), nullptr, &len, &end) != 0 ||
      len != kTeamKeyBytes || end != text.data() + text.size()) {
    // Never echo the file's content: it may be a key.
    throw InputError(path, "team_key", "(" + std::to_string(text.size()) + " characters)",
                     "must be 64 hexadecimal characters (32 random bytes), e.g. `head -c 32 "
                     "/dev/urandom | od -An -tx1 | tr -d ' \\n' > FILE`");
  }
  return key;
}

std::string teamKeyFilePath(const std::string& param) {
  if (!param.empty()) return param;
  const char* env = std::getenv(kTeamKeyFileEnv);
  return env ? std::string(env) : std::string();
}

MessageAuthenticator::MessageAuthenticator(const TeamKey& key) {
  if (sodium_init() < 0) throw TransportError("libsodium failed to initialise");
  // The keyed parameter block is set up once here, not per message.
  static_assert(kTeamKeyBytes >= crypto_generichash_KEYBYTES_MIN &&
                kTeamKeyBytes <= crypto_generichash_KEYBYTES_MAX);
  static_assert(kAuthMacBytes == crypto_generichash_BYTES);
  if (crypto_generichash_init(&keyed_, key.data(), key.size(), kAuthMacBytes) != 0) {
    throw TransportError("libsodium: crypto_generichash_init failed");
  }
}

MessageAuthenticator::~MessageAuthenticator() {
  sodium_memzero(&keyed_, sizeof(keyed_));
}

void MessageAuthenticator::mac(const std::string& channel, const std::uint8_t* data,
                               std::size_t size, const std::uint8_t* trailer_head,
                               std::uint8_t* out) const {
  crypto_generichash_state st = keyed_;  // holds the key block: zeroed below
  crypto_generichash_update(&st, reinterpret_cast<const unsigned char*>(channel.c_str()),
                            channel.size() + 1);
  crypto_generichash_update(&st, data, size);
  crypto_generichash_update(&st, trailer_head, 12);
  crypto_generichash_final(&st, out, kAuthMacBytes);
  sodium_memzero(&st, sizeof(st));
}

void MessageAuthenticator::sign(const std::string& channel, std::int64_t send_time_us,
                                std::vector<std::uint8_t>* message) const {
  const std::size_t n = message->size();
  message->resize(n + kAuthTrailerBytes);
  std::uint8_t* t = message->data() + n;
  putBe(t, kAuthTrailerMagic, 4);
  putBe(t + 4, static_cast<std::uint64_t>(send_time_us), 8);
  mac(channel, message->data(), n, t, t + 12);
}

MessageAuthenticator::Result MessageAuthenticator::verify(const std::string& channel,
                                                          const std::uint8_t* data,
                                                          std::size_t size) const {
  Result r;
  if (size < kAuthTrailerBytes) return r;
  const std::size_t n = size - kAuthTrailerBytes;
  const std::uint8_t* t = data + n;
  if (getBe(t, 4) != kAuthTrailerMagic) return r;
  std::uint8_t expected[kAuthMacBytes];
  mac(channel, data, n, t, expected);
  if (sodium_memcmp(expected, t + 12, kAuthMacBytes) != 0) {
    r.verdict = Verdict::kBadMac;
    return r;
  }
  r.verdict = Verdict::kOk;
  r.message_size = n;
  r.send_time_us = static_cast<std::int64_t>(getBe(t + 4, 8));
  return r;
}

}  // namespace dtpp
