// SPDX-License-Identifier: MIT
#include "b720/panel/http_gate.h"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstring>

namespace b720::panel {
namespace {

using Clock = std::chrono::steady_clock;

thread_local bool t_close_after = false;
thread_local bool* t_waiting = nullptr;  ///< the connection this thread serves: waiting for its request

int Millis(double s) {
  return static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(std::max(0.0, s))).count());
}

/// The numeric address of a socket's peer (getpeername) or its own (getsockname).
void Address(int fd, bool peer, std::string* ip, int* port) {
  sockaddr_storage a{};
  socklen_t n = sizeof a;
  ip->clear();
  *port = 0;
  if ((peer ? ::getpeername(fd, reinterpret_cast<sockaddr*>(&a), &n) : ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n)) != 0) return;
  std::array<char, NI_MAXHOST> host{};
  std::array<char, NI_MAXSERV> serv{};
  if (::getnameinfo(reinterpret_cast<sockaddr*>(&a), n, host.data(), host.size(), serv.data(), serv.size(), NI_NUMERICHOST | NI_NUMERICSERV) == 0) {
    *ip = host.data();
    *port = std::atoi(serv.data());
  }
}

/// One connection's byte stream for httplib's parser: reads bounded by the request's deadline,
/// writes by the write timeout; one buffer for the connection's life, so that a pipelined
/// request's bytes are not lost between two requests.
class GatedStream final : public httplib::Stream {
 public:
  GatedStream(int fd, const GateLimits& l) : fd_(fd), limits_(l) {}

  /// Waits up to the idle time for a request's first byte (in slices, so that a stopping server
  /// is not kept waiting by an idle browser connection); its deadline starts then.
  bool WaitForRequest(const std::atomic<socket_t>& listening) {
    const auto idle_end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits_.idle_s));
    bool ready = off_ < size_;
    while (!ready && listening != INVALID_SOCKET && Clock::now() < idle_end) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(idle_end - Clock::now()).count();
      ready = Poll(POLLIN, static_cast<int>(std::clamp<long long>(left, 0, 100)));
    }
    if (ready) {
      deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits_.request_deadline_s));
      return true;
    }
    return false;
  }

  bool is_readable() const override { return off_ < size_ || Poll(POLLIN, RemainingMs()); }
  bool is_writable() const override { return Poll(POLLOUT, Millis(limits_.write_timeout_s)); }

  ssize_t read(char* ptr, size_t size) override {
    if (off_ >= size_) {
      if (!Poll(POLLIN, RemainingMs())) return -1;  // the deadline passed: the request is dropped
      const ssize_t n = ::recv(fd_, buf_.data(), buf_.size(), 0);
      if (n <= 0) return n;
      off_ = 0;
      size_ = static_cast<std::size_t>(n);
    }
    const std::size_t k = std::min(size, size_ - off_);
    std::memcpy(ptr, buf_.data() + off_, k);
    off_ += k;
    return static_cast<ssize_t>(k);
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!is_writable()) return -1;
    return ::send(fd_, ptr, size, MSG_NOSIGNAL);  // a closed reader is an error, not SIGPIPE
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override { Address(fd_, true, &ip, &port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { Address(fd_, false, &ip, &port); }
  socket_t socket() const override { return fd_; }

 private:
  int RemainingMs() const {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
    return static_cast<int>(std::max<long long>(0, left));
  }
  bool Poll(short events, int ms) const {
    pollfd p{fd_, events, 0};
    for (;;) {
      const int r = ::poll(&p, 1, ms);
      if (r < 0 && errno == EINTR) continue;
      return r > 0 && (p.revents & (events | POLLHUP)) != 0 && (p.revents & POLLNVAL) == 0;
    }
  }

  int fd_;
  GateLimits limits_;
  Clock::time_point deadline_ = Clock::now();
  std::array<char, 4096> buf_{};
  std::size_t off_ = 0, size_ = 0;
};

void Refuse503(int fd) {
  static constexpr char kBusy[] =
      "HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain\r\nConnection: close\r\nContent-Length: 52\r\n\r\n"
      "this address holds the panel's most connections now\n";
  (void)::send(fd, kBusy, sizeof kBusy - 1, MSG_NOSIGNAL | MSG_DONTWAIT);
}

}  // namespace

void GatedServer::CloseAfterResponse() { t_close_after = true; }

void GatedServer::RequestParsed() {
  if (t_waiting == nullptr) return;
  // Under m_ in effect: a bool's store, read by Admit under m_; a torn read is impossible and a
  // stale one only picks another waiting connection.
  __atomic_store_n(t_waiting, false, __ATOMIC_RELEASE);
}

bool GatedServer::Admit(int fd, const std::string& client, std::list<Connection>::iterator* it) {
  const std::lock_guard<std::mutex> lock(m_);
  int held = 0;
  auto oldest_waiting = connections_.end();
  for (auto c = connections_.begin(); c != connections_.end(); ++c) {
    if (c->client != client) continue;
    ++held;
    if (__atomic_load_n(&c->waiting, __ATOMIC_ACQUIRE) && oldest_waiting == connections_.end()) oldest_waiting = c;
  }
  if (held >= limits_.per_client_max) {
    if (oldest_waiting == connections_.end()) return false;
    // Its thread's poll returns and closes it; the fd stays valid while listed (Leave holds m_).
    ::shutdown(oldest_waiting->fd, SHUT_RDWR);
    oldest_waiting->waiting = false;  // not chosen twice
  }
  *it = connections_.insert(connections_.end(), Connection{fd, client, true});
  return true;
}

void GatedServer::SetWaiting(std::list<Connection>::iterator it, bool waiting) {
  const std::lock_guard<std::mutex> lock(m_);
  __atomic_store_n(&it->waiting, waiting, __ATOMIC_RELEASE);
}

void GatedServer::Leave(std::list<Connection>::iterator it) {
  const std::lock_guard<std::mutex> lock(m_);
  ::shutdown(it->fd, SHUT_RDWR);
  ::close(it->fd);
  connections_.erase(it);
}

bool GatedServer::process_and_close_socket(socket_t sock) {
  std::string client;
  int port = 0;
  Address(sock, true, &client, &port);
  std::list<Connection>::iterator self;
  if (!Admit(sock, client, &self)) {
    Refuse503(sock);
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
    return false;
  }
  GatedStream strm(sock, limits_);
  bool ok = false;
  for (std::size_t count = keep_alive_max_count_; count > 0 && svr_sock_ != INVALID_SOCKET; --count) {
    if (!strm.WaitForRequest(svr_sock_)) break;
    bool closed = false;
    t_close_after = false;
    // Waiting (closable for a newer connection) until the routing sees the parsed request
    // (RequestParsed); the handler's time (a state stream's) is the client's, bounded by the
    // streams' own cap.
    t_waiting = &self->waiting;
    ok = process_request(strm, count == 1, closed, nullptr);
    t_waiting = nullptr;
    SetWaiting(self, true);
    if (!ok || closed || t_close_after) break;
  }
  Leave(self);
  return ok;
}

}  // namespace b720::panel
