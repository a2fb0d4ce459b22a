#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "coder/core/error.h"

namespace coder {
namespace xarm {

/// The connection to the controller failed, timed out or was closed. The
/// message names the peer and the operation.
class ConnectionError : public Error {
 public:
  explicit ConnectionError(const std::string& message) : Error(message) {}
};

/// A TCP socket with deadlines on every operation (no call blocks forever).
/// Move-only; closes on destruction. SIGPIPE is never raised: a write to a
/// closed peer throws ConnectionError.
class Socket {
 public:
  using Duration = std::chrono::milliseconds;

  Socket() = default;
  ~Socket();
  Socket(Socket&& other) noexcept;
  Socket& operator=(Socket&& other) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;

  /// Connects to host:port (IPv4 address or name) within `timeout`.
  /// @throws ConnectionError naming host, port and the reason.
  static Socket connect(const std::string& host, int port, Duration timeout);

  /// Wraps an accepted descriptor (server side); takes ownership.
  static Socket adopt(int fd, const std::string& peer);

  bool isOpen() const { return fd_ >= 0; }
  void close();
  /// Shuts both directions down so that a blocked reader elsewhere returns.
  void shutdown();
  const std::string& peer() const { return peer_; }

  /// Writes all bytes within `timeout`. @throws ConnectionError.
  void sendAll(const std::uint8_t* data, std::size_t size, Duration timeout);

  /// Reads up to `capacity` bytes, waiting at most `timeout` for the first.
  /// @return bytes read, 0 on timeout. @throws ConnectionError when the peer
  ///         closed the connection or the read failed.
  std::size_t receiveSome(std::uint8_t* data, std::size_t capacity, Duration timeout);

 private:
  Socket(int fd, std::string peer) : fd_(fd), peer_(std::move(peer)) {}
  int fd_ = -1;
  std::string peer_;
};

/// A listening TCP socket on the loopback interface (fake controller, tests).
class Listener {
 public:
  /// Binds 127.0.0.1:port; port 0 picks a free one. @throws ConnectionError.
  explicit Listener(int port);
  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  int port() const { return port_; }
  /// Waits up to `timeout` for a client. @return an open socket, or a closed
  /// one on timeout.
  Socket accept(Socket::Duration timeout);

 private:
  int fd_ = -1;
  int port_ = 0;
};

}  // namespace xarm
}  // namespace coder
