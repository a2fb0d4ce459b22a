#include "coder/xarm/socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace coder {
namespace xarm {

namespace {

std::string describe(const std::string& peer, const std::string& what, int err) {
  return "xarm connection to " + peer + ": " + what +
         (err != 0 ? ": " + std::string(std::strerror(err)) : "");
}

// Waits for `events` on fd; returns false on timeout. Retries on EINTR with
// the time that is left.
bool waitFor(int fd, short events, Socket::Duration timeout, const std::string& peer) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd p{fd, events, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::max<std::int64_t>(0, left.count())));
    if (n > 0) {
      return true;
    }
    if (n == 0) {
      return false;
    }
    if (errno != EINTR) {
      throw ConnectionError(describe(peer, "poll failed", errno));
    }
  }
}

}  // namespace

Socket::~Socket() { close(); }

Socket::Socket(Socket&& other) noexcept : fd_(other.fd_), peer_(std::move(other.peer_)) {
  other.fd_ = -1;
}

Socket& Socket::operator=(Socket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    peer_ = std::move(other.peer_);
    other.fd_ = -1;
  }
  return *this;
}

void Socket::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void Socket::shutdown() {
  if (fd_ >= 0) {
    ::shutdown(fd_, SHUT_RDWR);
  }
}

Socket Socket::connect(const std::string& host, int port, Duration timeout) {
  const std::string peer = host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw ConnectionError("xarm connection to " + peer +
                          ": cannot resolve the address: " + ::gai_strerror(rc));
  }
  sockaddr_in addr{};
  std::memcpy(&addr, found->ai_addr, sizeof(addr));
  ::freeaddrinfo(found);

  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) {
    throw ConnectionError(describe(peer, "socket() failed", errno));
  }
  Socket s(fd, peer);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    if (errno != EINPROGRESS) {
      throw ConnectionError(describe(peer, "connect failed", errno));
    }
    if (!waitFor(fd, POLLOUT, timeout, peer)) {
      throw ConnectionError(
          describe(peer, "no answer within " + std::to_string(timeout.count()) + " ms", 0));
    }
    int err = 0;
    socklen_t len = sizeof(err);
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
    if (err != 0) {
      throw ConnectionError(describe(peer, "connect failed", err));
    }
  }
  // Commands are small and latency-bound: send each at once.
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  return s;
}

Socket Socket::adopt(int fd, const std::string& peer) {
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  return Socket(fd, peer);
}

void Socket::sendAll(const std::uint8_t* data, std::size_t size, Duration timeout) {
  if (fd_ < 0) {
    throw ConnectionError(describe(peer_, "send on a closed connection", 0));
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::size_t sent = 0;
  while (sent < size) {
    const ssize_t n = ::send(fd_, data + sent, size - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      throw ConnectionError(describe(peer_, "send failed", errno));
    }
    const auto left =
        std::chrono::duration_cast<Duration>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || !waitFor(fd_, POLLOUT, left, peer_)) {
      throw ConnectionError(describe(peer_, "send timed out", 0));
    }
  }
}

std::size_t Socket::receiveSome(std::uint8_t* data, std::size_t capacity, Duration timeout) {
  if (fd_ < 0) {
    throw ConnectionError(describe(peer_, "receive on a closed connection", 0));
  }
  if (!waitFor(fd_, POLLIN, timeout, peer_)) {
    return 0;
  }
  for (;;) {
    const ssize_t n = ::recv(fd_, data, capacity, 0);
    if (n > 0) {
      return static_cast<std::size_t>(n);
    }
    if (n == 0) {
      throw ConnectionError(describe(peer_, "closed by the controller", 0));
    }
    if (errno == EINTR) {
      continue;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      return 0;
    }
    throw ConnectionError(describe(peer_, "receive failed", errno));
  }
}

Listener::Listener(int port) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    throw ConnectionError(describe("127.0.0.1", "socket() failed", errno));
  }
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || ::listen(fd_, 4) != 0) {
    const int err = errno;
    ::close(fd_);
    throw ConnectionError(describe("127.0.0.1:" + std::to_string(port), "cannot listen", err));
  }
  socklen_t len = sizeof(addr);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
}

Listener::~Listener() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

Socket Listener::accept(Socket::Duration timeout) {
  const std::string self = "127.0.0.1:" + std::to_string(port_);
  if (!waitFor(fd_, POLLIN, timeout, self)) {
    return Socket();
  }
  const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) {
    return Socket();
  }
  return Socket::adopt(fd, "client of " + self);
}

}  // namespace xarm
}  // namespace coder
