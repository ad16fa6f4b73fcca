#include "link_transport.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace auv::link {
namespace {

std::string os_error(const std::string& what) { return what + ": " + std::strerror(errno); }

sockaddr_in to_sockaddr(const UdpEndpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(e.port));
  if (inet_pton(AF_INET, e.host.c_str(), &a.sin_addr) != 1) throw LinkError("not an IPv4 address: " + e.host);
  return a;
}

std::string text(const UdpEndpoint& e) { return e.host + ":" + std::to_string(e.port); }

// Waits for fd to become readable. Returns 1 readable, 0 timeout, -1 error (errno set).
int wait_readable(int fd, std::chrono::milliseconds timeout) {
  pollfd p{fd, POLLIN, 0};
  const int n = poll(&p, 1, static_cast<int>(timeout.count()));
  if (n < 0) return errno == EINTR ? 0 : -1;
  return n;
}

speed_t speed_of(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      throw LinkError("unsupported baud rate " + std::to_string(baud));
  }
}

}  // namespace

UdpTransport::UdpTransport(const UdpEndpoint& local, const UdpEndpoint& peer, int receive_buffer)
    : description_("udp " + text(local) + " <-> " + text(peer)) {
  const sockaddr_in l = to_sockaddr(local), p = to_sockaddr(peer);
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw LinkError(os_error("cannot create a UDP socket"));
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&l), sizeof l) != 0) {
    const std::string e =
        os_error("cannot bind UDP " + text(local) + " (another run using this port? see link.udp in the link file)");
    close(fd_);
    throw LinkError(e);
  }
  // connect(): the kernel then delivers datagrams of the peer only, and send() needs no address.
  if (connect(fd_, reinterpret_cast<const sockaddr*>(&p), sizeof p) != 0) {
    const std::string e = os_error("cannot set the UDP peer " + text(peer));
    close(fd_);
    throw LinkError(e);
  }
  // A deep receive buffer: the kernel caps it at net.core.rmem_max (SO_RCVBUFFORCE passes the cap
  // where the process may, CAP_NET_ADMIN); what it granted is in the description.
  int want = receive_buffer;
  if (setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &want, sizeof want) != 0)
    setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &want, sizeof want);
  socklen_t len = sizeof receive_buffer_;
  getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_, &len);
  description_ += ", receive buffer " + std::to_string(receive_buffer_ / 1024) + " KiB";
  // Each datagram then carries the socket's count of datagrams dropped so far (Linux 2.6.33+).
  const int on = 1;
  if (setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) != 0) description_ += ", kernel drops not counted";
  buffers_.resize(kBatch * 65536);
}

UdpTransport::~UdpTransport() {
  if (fd_ >= 0) close(fd_);
}

bool UdpTransport::send(std::string_view bytes, std::string& error) {
  const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), 0);
  if (n == static_cast<ssize_t>(bytes.size())) return true;
  error = n < 0 ? os_error("UDP send") : "UDP send: short datagram";
  return false;
}

ReadResult UdpTransport::receive(std::chrono::milliseconds timeout) {
  ReadResult r;
  const int w = wait_readable(fd_, timeout);
  if (w == 0) return r;
  mmsghdr msgs[kBatch];
  iovec iov[kBatch];
  // Room for one SO_RXQ_OVFL control message per datagram, aligned as cmsghdr needs.
  union Control {
    char bytes[CMSG_SPACE(sizeof(std::uint32_t))];
    cmsghdr align;
  } control[kBatch];
  for (std::size_t i = 0; i < kBatch; ++i) {
    iov[i] = {buffers_.data() + i * 65536, 65536};
    msgs[i] = {};
    msgs[i].msg_hdr.msg_iov = &iov[i];
    msgs[i].msg_hdr.msg_iovlen = 1;
    msgs[i].msg_hdr.msg_control = control[i].bytes;
    msgs[i].msg_hdr.msg_controllen = sizeof control[i].bytes;
  }
  const int n = w < 0 ? -1 : recvmmsg(fd_, msgs, kBatch, MSG_DONTWAIT, nullptr);
  if (n < 0) {
    // ECONNREFUSED: an earlier datagram found no listener (the peer is not up yet); not fatal.
    if (errno == EAGAIN || errno == EINTR || errno == ECONNREFUSED) return r;
    r.status = ReadResult::Status::kError;
    r.error = os_error("UDP receive");
    return r;
  }
  if (n == 0) return r;
  r.status = ReadResult::Status::kData;
  r.packet_end = true;
  for (int i = 0; i < n; ++i) {
    r.bytes.append(buffers_.data() + static_cast<std::size_t>(i) * 65536, msgs[i].msg_len);
    r.datagram_sizes.push_back(msgs[i].msg_len);
    for (cmsghdr* c = CMSG_FIRSTHDR(&msgs[i].msg_hdr); c != nullptr; c = CMSG_NXTHDR(&msgs[i].msg_hdr, c)) {
      if (c->cmsg_level != SOL_SOCKET || c->cmsg_type != SO_RXQ_OVFL) continue;
      std::uint32_t dropped = 0;  // the kernel's counter wraps at 2^32; a flight does not get there
      std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
      if (dropped > kernel_drops_) kernel_drops_ = dropped;
    }
  }
  return r;
}

SerialTransport::SerialTransport(const std::string& device, int baud)
    : description_("serial " + device + " at " + std::to_string(baud) + " baud") {
  const speed_t speed = speed_of(baud);
  fd_ = open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw LinkError(os_error("cannot open the serial device " + device));
  termios t{};
  if (tcgetattr(fd_, &t) != 0) {
    const std::string e = os_error(device + " is not a tty");
    close(fd_);
    throw LinkError(e);
  }
  cfmakeraw(&t);  // 8 data bits, no parity, no echo, no line editing, no CR/LF translation
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (cfsetispeed(&t, speed) != 0 || cfsetospeed(&t, speed) != 0 || tcsetattr(fd_, TCSANOW, &t) != 0) {
    const std::string e = os_error("cannot configure " + device + " at " + std::to_string(baud) + " baud");
    close(fd_);
    throw LinkError(e);
  }
  tcflush(fd_, TCIFLUSH);  // bytes from before we opened belong to nobody
}

SerialTransport::~SerialTransport() {
  if (fd_ >= 0) close(fd_);
}

bool SerialTransport::send(std::string_view bytes, std::string& error) {
  // Non-blocking writes with a bounded wait: a stalled line must not stall the node for long.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  while (!bytes.empty()) {
    const ssize_t n = write(fd_, bytes.data(), bytes.size());
    if (n > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      error = os_error("serial write");
      return false;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(give_up - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      error = "serial write: the line is not draining (no reader at the far end?)";
      return false;
    }
    pollfd p{fd_, POLLOUT, 0};
    poll(&p, 1, static_cast<int>(left.count()));
  }
  return true;
}

ReadResult SerialTransport::receive(std::chrono::milliseconds timeout) {
  ReadResult r;
  const int w = wait_readable(fd_, timeout);
  if (w == 0) return r;
  char buf[4096];
  const ssize_t n = w < 0 ? -1 : read(fd_, buf, sizeof buf);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return r;
  if (n <= 0) {
    // Hung up or failed: report it, but not faster than the timeout, so a caller's loop cannot spin.
    r.status = ReadResult::Status::kError;
    r.error = n < 0 ? os_error("serial read") : "serial read: the far end hung up";
    usleep(static_cast<useconds_t>(timeout.count()) * 1000);
    return r;
  }
  r.status = ReadResult::Status::kData;
  r.bytes.assign(buf, static_cast<std::size_t>(n));
  return r;
}

std::unique_ptr<Transport> open_transport(const LinkConfig& c, LinkSide side) {
  const bool bridge = side == LinkSide::kBridge;
  if (c.transport == TransportKind::kUdp)
    return std::make_unique<UdpTransport>(bridge ? c.udp_bridge : c.udp_vehicle, bridge ? c.udp_vehicle : c.udp_bridge);
  return std::make_unique<SerialTransport>(bridge ? c.bridge_device : c.vehicle_device, c.baud);
}

}  // namespace auv::link
