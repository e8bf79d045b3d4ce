// SPDX-License-Identifier: MIT
#pragma once

// UDP datagram sockets for the FlightGear link (POSIX). IPv4 only: FlightGear's sockets
// (simgear) are IPv4, and "localhost" must mean 127.0.0.1 on both sides. Each socket is opened
// once (the only allocation: names and error text); sending and receiving allocate nothing and
// never block. Errors name the address and carry strerror's text.

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace b720::realtime {

/// Sends datagrams to one HOST:PORT (unconnected: an absent receiver is not an error).
class UdpSender {
 public:
  /// `host` is an IPv4 address or a name resolved once, here. Nullopt with `err` on failure.
  static std::optional<UdpSender> Open(const std::string& host, std::uint16_t port, std::string* err);

  UdpSender(UdpSender&& o) noexcept;
  UdpSender& operator=(UdpSender&&) = delete;
  UdpSender(const UdpSender&) = delete;
  ~UdpSender();

  /// Sends one datagram. False when the kernel refuses it: error() holds errno, and
  /// ErrorText() says what went wrong (that allocates; call it only on failure).
  bool Send(std::span<const std::uint8_t> bytes) noexcept;
  int error() const { return errno_; }
  [[nodiscard]] std::string ErrorText() const;
  const std::string& address() const { return address_; }  ///< "a.b.c.d:port"

 private:
  UdpSender() = default;
  int fd_ = -1;
  sockaddr_in to_{};
  std::string address_;
  int errno_ = 0;
};

/// Receives datagrams on a bound IPv4 address and port, without blocking.
class UdpReceiver {
 public:
  /// Binds `address` ("127.0.0.1" for the loopback, "0.0.0.0" for every interface) and `port`
  /// (0: any free port, see port()). Nullopt with `err` on failure (e.g. the port is taken).
  static std::optional<UdpReceiver> Open(const std::string& address, std::uint16_t port, std::string* err);

  UdpReceiver(UdpReceiver&& o) noexcept;
  UdpReceiver& operator=(UdpReceiver&&) = delete;
  UdpReceiver(const UdpReceiver&) = delete;
  ~UdpReceiver();

  enum class Status { kNone, kDatagram, kError };
  struct Received {
    Status status = Status::kNone;
    std::size_t bytes = 0;  ///< the datagram's real length, even when it did not fit
    bool truncated = false; ///< longer than the buffer: only buffer.size() bytes were kept
  };
  /// Takes the next waiting datagram into `buffer`; kNone when there is none. On kError,
  /// error() holds errno and ErrorText() explains.
  Received Receive(std::span<std::uint8_t> buffer) noexcept;
  int error() const { return errno_; }
  [[nodiscard]] std::string ErrorText() const;
  std::uint16_t port() const { return port_; }
  const std::string& address() const { return address_; }  ///< "a.b.c.d:port" as bound

 private:
  UdpReceiver() = default;
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::string address_;
  int errno_ = 0;
};

}  // namespace b720::realtime
