// Authentication of the vehicle link (opt-in): a pre-shared key and an HMAC-SHA256 tag on every
// sentence, "$<body>*hh*<64 hex digits>" (docs/vehicle-protocol.md, "Authentication"). The key
// as bytes and the tag computation: no I/O (the key file is read by link_config).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace auv::link {

constexpr std::size_t kTagBytes = 32;                 // HMAC-SHA256
constexpr std::size_t kTagHexDigits = 2 * kTagBytes;  // on the wire
constexpr std::size_t kMinKeyBytes = 16;              // 128 bits; scripts/make_link_key.sh makes 32
constexpr std::size_t kMaxKeyBytes = 1024;

// The pre-shared key. Its bytes are wiped when it goes.
class LinkKey {
 public:
  // From hex digits (either case, no separators): throws std::invalid_argument saying why.
  static LinkKey from_hex(std::string_view hex);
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

}  // namespace auv::link
