#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "coder/xarm/frame_codec.h"
#include "coder/xarm/socket.h"

namespace coder {
namespace xarm {

/// Where and how patiently to talk to the controller's command port.
struct ClientOptions {
  std::string host = "192.168.1.185";
  int port = 502;
  std::chrono::milliseconds connect_timeout{1000};
  std::chrono::milliseconds reply_timeout{1000};
  std::chrono::milliseconds backoff_initial{100};  ///< first wait between connection attempts
  std::chrono::milliseconds backoff_max{2000};     ///< doubling stops here
  int connect_attempts = 5;                        ///< per connect() call
};

/// Request/response client of the command protocol (port 502). Assigns
/// transaction ids, matches replies to them (late replies to requests that
/// timed out are discarded), reconnects with exponential backoff. Thread-safe:
/// calls from several threads are serialised.
class Client {
 public:
  using Log = std::function<void(const std::string&)>;

  explicit Client(ClientOptions options, Log log = nullptr);

  /// Connects unless connected, trying connect_attempts times with backoff.
  /// @throws ConnectionError with the last reason.
  void connect();
  void disconnect();
  bool connected() const;

  /// Sends `request` (its transaction id is replaced) and returns the reply.
  /// Connects first when needed (one attempt).
  /// @throws ConnectionError on timeout or a dropped connection;
  ///         ProtocolError for a malformed reply (the connection is closed,
  ///         since its framing is lost, and the next call reconnects).
  Response call(Request request);

  const ClientOptions& options() const { return options_; }
  /// Replies that arrived for earlier, timed-out requests and were dropped.
  std::uint64_t staleReplies() const;

 private:
  void connectOnceLocked();
  ClientOptions options_;
  Log log_;
  mutable std::mutex mutex_;
  Socket socket_;
  std::vector<std::uint8_t> buffer_;
  std::uint16_t next_id_ = 1;
  std::uint64_t stale_ = 0;
};

}  // namespace xarm
}  // namespace coder
