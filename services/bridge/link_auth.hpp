// Authentication of the vehicle link (opt-in): a pre-shared key and an HMAC-SHA256 tag on every
// sentence, "$<body>*hh*<64 hex digits>" (docs/vehicle-protocol.md, "Authentication"). The key
// as bytes, the tag computation, the nonces of the handshake and the session key made from them:
// no I/O (the key file is read by link_config).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace auv::link {

constexpr std::size_t kTagBytes = 32;                 // HMAC-SHA256
constexpr std::size_t kTagHexDigits = 2 * kTagBytes;  // on the wire
constexpr std::size_t kMinKeyBytes = 16;              // 128 bits; scripts/make_link_key.sh makes 32
constexpr std::size_t kMaxKeyBytes = 1024;
constexpr std::size_t kNonceBytes = 16;  // each end's random number of one run (the handshake)
constexpr std::size_t kNonceHexDigits = 2 * kNonceBytes;
using Nonce = std::array<std::uint8_t, kNonceBytes>;

// The pre-shared key. Its bytes are wiped when it goes.
class LinkKey {
 public:
  // From hex digits (either case, no separators): throws std::invalid_argument saying why.
  static LinkKey from_hex(std::string_view hex);
  // From bytes (at least kMinKeyBytes): throws std::invalid_argument.
  static LinkKey from_bytes(const std::uint8_t* data, std::size_t size);
  ~LinkKey();
  LinkKey(const LinkKey&) = default;
  LinkKey& operator=(const LinkKey&) = default;
  LinkKey(LinkKey&&) = default;
  LinkKey& operator=(LinkKey&&) = default;
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  LinkKey() = default;
  std::vector<std::uint8_t> bytes_;
};

// HMAC-SHA256 under one key (OpenSSL). Keeps an OpenSSL context: one per thread.
class Authenticator {
 public:
  explicit Authenticator(const LinkKey& key);
  ~Authenticator();
  Authenticator(const Authenticator&) = delete;
  Authenticator& operator=(const Authenticator&) = delete;

  std::array<std::uint8_t, kTagBytes> mac(std::string_view signed_part);
  // The tag as sent: 64 upper-case hex digits.
  std::string tag_hex(std::string_view signed_part);
  // Whether tag_hex (64 hex digits, either case) is the tag of signed_part. Constant time in the
  // tag's value (CRYPTO_memcmp): a sender learns nothing from how fast a wrong tag is refused.
  bool verify(std::string_view signed_part, std::string_view tag_hex);

 private:
  struct Context;
  std::unique_ptr<Context> ctx_;
};

// A fresh nonce from OpenSSL's random generator (RAND_bytes): throws std::runtime_error when it
// has none to give.
Nonce random_nonce();
// As on the wire: 32 upper-case hex digits. nonce_from_hex takes either case, nullopt if not 32 hex digits.
std::string to_hex(const Nonce& n);
std::optional<Nonce> nonce_from_hex(std::string_view hex);

// The session key of one run: HMAC-SHA256 under the link's key of the 16 ASCII bytes
// "auv-link-session", then the vehicle's nonce, then the bridge's (16 bytes each, 48 in all).
// Every tick sentence of the run is tagged under it (docs/vehicle-protocol.md, "Authentication").
constexpr char kSessionLabel[] = "auv-link-session";
LinkKey session_key(const LinkKey& key, const Nonce& vehicle_nonce, const Nonce& bridge_nonce);

}  // namespace auv::link
