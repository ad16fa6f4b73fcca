// The byte pipe to the far end of the vehicle link: one small interface, two implementations (UDP
// datagrams, a serial tty). The bridge and the emulator hold a Transport and do not know which.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "link_config.hpp"

namespace auv::link {

class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReadResult {
  enum class Status { kData, kTimeout, kError } status = Status::kTimeout;
  std::string bytes;
  bool packet_end = false;                  // the bytes are whole datagrams: a line left open in one is truncated
  std::vector<std::size_t> datagram_sizes;  // packet_end: the datagrams back to back in bytes, in order
  std::string error;                        // kError: what went wrong (the transport stays usable)
};

// Calls f(chunk, packet_end) for each datagram of a UDP read, or once for the bytes of a serial read.
template <typename F>
void for_each_chunk(const ReadResult& r, F&& f) {
  if (!r.packet_end) {
    f(std::string_view(r.bytes), false);
    return;
  }
  std::size_t at = 0;
  for (std::size_t n : r.datagram_sizes) {
    f(std::string_view(r.bytes).substr(at, n), true);
    at += n;
  }
}

// Opened by its constructor (LinkError with a message a user can act on), closed by its destructor.
// receive() and send() may be called from two different threads (one reader, one writer).
class Transport {
 public:
  Transport() = default;
  virtual ~Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  // Sends complete lines. Returns false with error set when they could not go out (e.g. the peer
  // is not listening yet); the caller counts and logs it, the transport stays usable.
  virtual bool send(std::string_view bytes, std::string& error) = 0;
  // Waits at most timeout for bytes.
  virtual ReadResult receive(std::chrono::milliseconds timeout) = 0;
  virtual std::string describe() const = 0;
  // Datagrams the kernel dropped before this side could read them (a full receive buffer), as far
  // as the transport can tell (UDP: known when the next datagram after the drops is read); 0 where
  // it cannot.
  virtual std::uint64_t kernel_drops() const { return 0; }
};

// UDP on IPv4: binds the local endpoint, sends to (and accepts datagrams only from) the peer.
// Reads every datagram waiting, up to kBatch, in one call (recvmmsg), into a receive buffer of
// kReceiveBuffer bytes asked of the kernel, so a burst of junk does not overflow the socket before
// the valid datagrams behind it are read. The kernel's count of datagrams it dropped on a full
// buffer comes with each datagram (SO_RXQ_OVFL): a datagram lost there is counted, not unknown.
class UdpTransport final : public Transport {
 public:
  static constexpr std::size_t kBatch = 32;
  static constexpr int kReceiveBuffer = 4 << 20;
  UdpTransport(const UdpEndpoint& local, const UdpEndpoint& peer, int receive_buffer = kReceiveBuffer);
  ~UdpTransport() override;
  bool send(std::string_view bytes, std::string& error) override;
  ReadResult receive(std::chrono::milliseconds timeout) override;
  std::string describe() const override { return description_; }
  int receive_buffer_bytes() const { return receive_buffer_; }  // as the kernel granted it
  std::uint64_t kernel_drops() const override { return kernel_drops_; }

 private:
  int fd_ = -1;
  std::atomic<std::uint64_t> kernel_drops_{0};  // the latest SO_RXQ_OVFL count: drops since the socket opened
  int receive_buffer_ = 0;
  std::string description_;
  std::vector<char> buffers_;  // kBatch datagrams of up to 64 KiB
};

// A tty opened raw (8N1, no flow control, no echo) at the given baud rate.
class SerialTransport final : public Transport {
 public:
  SerialTransport(const std::string& device, int baud);
  ~SerialTransport() override;
  bool send(std::string_view bytes, std::string& error) override;
  ReadResult receive(std::chrono::milliseconds timeout) override;
  std::string describe() const override { return description_; }

 private:
  int fd_ = -1;
  std::string description_;
};

// The transport of this side of the link, as the config says.
std::unique_ptr<Transport> open_transport(const LinkConfig& config, LinkSide side);

}  // namespace auv::link
