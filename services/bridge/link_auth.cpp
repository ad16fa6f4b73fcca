#include "link_auth.hpp"

#include <openssl/core_names.h>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/rand.h>

#include <stdexcept>

namespace auv::link {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// Upper-case hex digits of n bytes: tags and nonces as sent.
std::string upper_hex(const std::uint8_t* bytes, std::size_t n) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string s(2 * n, '0');
  for (std::size_t i = 0; i < n; ++i) {
    s[2 * i] = kHex[bytes[i] >> 4];
    s[2 * i + 1] = kHex[bytes[i] & 0xf];
  }
  return s;
}

// Exactly 2 n hex digits (either case) into n bytes; false on any other text.
bool bytes_from_hex(std::string_view hex, std::uint8_t* bytes, std::size_t n) {
  if (hex.size() != 2 * n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const int hi = hex_digit(hex[2 * i]), lo = hex_digit(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return true;
}

}  // namespace

LinkKey LinkKey::from_hex(std::string_view hex) {
  if (hex.size() % 2 != 0) throw std::invalid_argument("an odd number of hex digits");
  if (hex.size() / 2 < kMinKeyBytes)
    throw std::invalid_argument(std::to_string(hex.size() / 2) + " bytes, the minimum is " +
                                std::to_string(kMinKeyBytes) + " (" + std::to_string(2 * kMinKeyBytes) +
                                " hex digits)");
  if (hex.size() / 2 > kMaxKeyBytes)
    throw std::invalid_argument("longer than " + std::to_string(kMaxKeyBytes) + " bytes");
  LinkKey k;
  k.bytes_.reserve(hex.size() / 2);
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    const int hi = hex_digit(hex[i]), lo = hex_digit(hex[i + 1]);
    if (hi < 0 || lo < 0) {
      OPENSSL_cleanse(k.bytes_.data(), k.bytes_.size());
      throw std::invalid_argument("a character that is not a hex digit at position " +
                                  std::to_string(hi < 0 ? i + 1 : i + 2));
    }
    k.bytes_.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
  }
  return k;
}

LinkKey LinkKey::from_bytes(const std::uint8_t* data, std::size_t size) {
  if (size < kMinKeyBytes || size > kMaxKeyBytes)
    throw std::invalid_argument(std::to_string(size) + " bytes, a key has " + std::to_string(kMinKeyBytes) + " to " +
                                std::to_string(kMaxKeyBytes));
  LinkKey k;
  k.bytes_.assign(data, data + size);
  return k;
}

LinkKey::~LinkKey() {
  if (!bytes_.empty()) OPENSSL_cleanse(bytes_.data(), bytes_.size());
}

struct Authenticator::Context {
  EVP_MAC* mac = nullptr;
  EVP_MAC_CTX* ctx = nullptr;
  ~Context() {
    EVP_MAC_CTX_free(ctx);
    EVP_MAC_free(mac);
  }
};

Authenticator::Authenticator(const LinkKey& key) : ctx_(std::make_unique<Context>()) {
  ctx_->mac = EVP_MAC_fetch(nullptr, "HMAC", nullptr);
  if (ctx_->mac) ctx_->ctx = EVP_MAC_CTX_new(ctx_->mac);
  char digest[] = "SHA256";
  const OSSL_PARAM params[] = {OSSL_PARAM_construct_utf8_string(OSSL_MAC_PARAM_DIGEST, digest, 0),
                               OSSL_PARAM_construct_end()};
  // The key is set once here; every mac() re-initialises with it (EVP_MAC_init with a null key).
  if (!ctx_->ctx || EVP_MAC_init(ctx_->ctx, key.bytes().data(), key.bytes().size(), params) != 1)
    throw std::runtime_error("OpenSSL cannot set up HMAC-SHA256");
}

Authenticator::~Authenticator() = default;

std::array<std::uint8_t, kTagBytes> Authenticator::mac(std::string_view signed_part) {
  std::array<std::uint8_t, kTagBytes> out{};
  std::size_t n = 0;
  if (EVP_MAC_init(ctx_->ctx, nullptr, 0, nullptr) != 1 ||
      EVP_MAC_update(ctx_->ctx, reinterpret_cast<const unsigned char*>(signed_part.data()), signed_part.size()) != 1 ||
      EVP_MAC_final(ctx_->ctx, out.data(), &n, out.size()) != 1 || n != out.size())
    throw std::runtime_error("OpenSSL HMAC-SHA256 failed");
  return out;
}

std::string Authenticator::tag_hex(std::string_view signed_part) {
  const auto m = mac(signed_part);
  return upper_hex(m.data(), m.size());
}

bool Authenticator::verify(std::string_view signed_part, std::string_view tag) {
  std::array<std::uint8_t, kTagBytes> given{};
  // The format is public: no secret in how fast a malformed tag is refused.
  if (!bytes_from_hex(tag, given.data(), given.size())) return false;
  const auto expected = mac(signed_part);
  return CRYPTO_memcmp(given.data(), expected.data(), kTagBytes) == 0;
}

Nonce random_nonce() {
  Nonce n{};
  if (RAND_bytes(n.data(), static_cast<int>(n.size())) != 1)
    throw std::runtime_error("OpenSSL has no random bytes for the handshake's nonce (RAND_bytes)");
  return n;
}

std::string to_hex(const Nonce& n) { return upper_hex(n.data(), n.size()); }

std::optional<Nonce> nonce_from_hex(std::string_view hex) {
  Nonce n{};
  if (!bytes_from_hex(hex, n.data(), n.size())) return std::nullopt;
  return n;
}

LinkKey session_key(const LinkKey& key, const Nonce& vehicle_nonce, const Nonce& bridge_nonce) {
  std::string message(kSessionLabel);
  message.append(reinterpret_cast<const char*>(vehicle_nonce.data()), vehicle_nonce.size());
  message.append(reinterpret_cast<const char*>(bridge_nonce.data()), bridge_nonce.size());
  Authenticator auth(key);
  auto mac = auth.mac(message);
  LinkKey k = LinkKey::from_bytes(mac.data(), mac.size());
  OPENSSL_cleanse(mac.data(), mac.size());
  return k;
}

}  // namespace auv::link
