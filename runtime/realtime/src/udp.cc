// SPDX-License-Identifier: MIT
#include "b720/realtime/udp.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace b720::realtime {
namespace {

std::string AddressText(const sockaddr_in& a) {
  char ip[INET_ADDRSTRLEN] = "?";
  ::inet_ntop(AF_INET, &a.sin_addr, ip, sizeof ip);
  return std::string(ip) + ":" + std::to_string(ntohs(a.sin_port));
}

/// The first IPv4 address of `host` (a dotted quad or a name). Empty on success, else the reason.
std::string Resolve(const std::string& host, std::uint16_t port, sockaddr_in* out) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &res);
  if (rc != 0 || res == nullptr) {
    return "cannot resolve '" + host + "' to an IPv4 address: " +
           (rc == EAI_SYSTEM ? std::string(std::strerror(errno)) : std::string(::gai_strerror(rc)));
  }
  std::memcpy(out, res->ai_addr, sizeof *out);
  ::freeaddrinfo(res);
  out->sin_port = htons(port);
  return {};
}

/// A non-blocking, close-on-exec UDP socket, or -1 with `err`.
int NewSocket(const std::string& what, std::string* err) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) *err = what + ": cannot create a UDP socket: " + std::strerror(errno);
  return fd;
}

}  // namespace

std::optional<UdpSender> UdpSender::Open(const std::string& host, std::uint16_t port, std::string* err) {
  UdpSender s;
  const std::string why = Resolve(host, port, &s.to_);
  if (!why.empty()) {
    *err = "UDP sender to " + host + ":" + std::to_string(port) + ": " + why;
    return std::nullopt;
  }
  s.address_ = AddressText(s.to_);
  s.fd_ = NewSocket("UDP sender to " + s.address_, err);
  if (s.fd_ < 0) return std::nullopt;
  return s;
}

UdpSender::UdpSender(UdpSender&& o) noexcept
    : fd_(o.fd_), to_(o.to_), address_(std::move(o.address_)), errno_(o.errno_) {
  o.fd_ = -1;
}

UdpSender::~UdpSender() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSender::Send(std::span<const std::uint8_t> bytes) noexcept {
  for (;;) {
    const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
    if (n >= 0) {
      if (static_cast<std::size_t>(n) == bytes.size()) return true;
      errno_ = EMSGSIZE;  // a datagram goes whole or not at all; a short count is a failure
      return false;
    }
    if (errno == EINTR) continue;
    errno_ = errno;
    return false;
  }
}

std::string UdpSender::ErrorText() const {
  return "UDP send to " + address_ + " failed: " + std::strerror(errno_);
}

std::optional<UdpReceiver> UdpReceiver::Open(const std::string& address, std::uint16_t port, std::string* err) {
  UdpReceiver r;
  sockaddr_in at{};
  const std::string what = "UDP receiver on " + address + ":" + std::to_string(port);
  const std::string why = Resolve(address, port, &at);
  if (!why.empty()) {
    *err = what + ": " + why;
    return std::nullopt;
  }
  r.fd_ = NewSocket(what, err);
  if (r.fd_ < 0) return std::nullopt;
  if (::bind(r.fd_, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0) {
    *err = "UDP receiver cannot bind " + AddressText(at) + ": " + std::strerror(errno);
    return std::nullopt;  // the destructor closes the socket
  }
  socklen_t len = sizeof at;
  if (::getsockname(r.fd_, reinterpret_cast<sockaddr*>(&at), &len) != 0) {
    *err = what + ": getsockname failed: " + std::strerror(errno);
    return std::nullopt;
  }
  r.port_ = ntohs(at.sin_port);
  r.address_ = AddressText(at);
  return r;
}

UdpReceiver::UdpReceiver(UdpReceiver&& o) noexcept
    : fd_(o.fd_), port_(o.port_), address_(std::move(o.address_)), errno_(o.errno_) {
  o.fd_ = -1;
}

UdpReceiver::~UdpReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

UdpReceiver::Received UdpReceiver::Receive(std::span<std::uint8_t> buffer) noexcept {
  iovec iov{buffer.data(), buffer.size()};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  for (;;) {
    // MSG_TRUNC (Linux): the return value is the datagram's real length even when it is cut.
    const ssize_t n = ::recvmsg(fd_, &msg, MSG_TRUNC);
    if (n >= 0) {
      Received r;
      r.status = Status::kDatagram;
      r.bytes = static_cast<std::size_t>(n);
      r.truncated = (msg.msg_flags & MSG_TRUNC) != 0 || r.bytes > buffer.size();
      return r;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Received{};
    errno_ = errno;
    return Received{Status::kError, 0, false};
  }
}

std::string UdpReceiver::ErrorText() const {
  return "UDP receive on " + address_ + " failed: " + std::strerror(errno_);
}

}  // namespace b720::realtime
