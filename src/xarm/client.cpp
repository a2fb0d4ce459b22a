#include "coder/xarm/client.h"

#include <algorithm>
#include <thread>

namespace coder {
namespace xarm {

Client::Client(ClientOptions options, Log log)
    : options_(std::move(options)), log_(std::move(log)) {}

void Client::connectOnceLocked() {
  socket_ = Socket::connect(options_.host, options_.port, options_.connect_timeout);
  buffer_.clear();
}

void Client::connect() {
  auto wait = options_.backoff_initial;
  std::string last;
  for (int attempt = 1; attempt <= std::max(1, options_.connect_attempts); ++attempt) {
    {
      // The lock is not held while backing off, so that other threads (an
      // emergency stop) are not held up by a reconnecting one.
      std::lock_guard<std::mutex> lock(mutex_);
      if (socket_.isOpen()) {
        return;
      }
      try {
        connectOnceLocked();
        if (attempt > 1 && log_) {
          log_("xarm: connected to " + socket_.peer() + " after " + std::to_string(attempt) +
               " attempts");
        }
        return;
      } catch (const ConnectionError& e) {
        last = e.what();
      }
    }
    if (log_) {
      log_(last + " (attempt " + std::to_string(attempt) + " of " +
           std::to_string(options_.connect_attempts) + ")");
    }
    if (attempt < options_.connect_attempts) {
      std::this_thread::sleep_for(wait);
      wait = std::min(options_.backoff_max, wait * 2);
    }
  }
  throw ConnectionError(last);
}

void Client::disconnect() {
  std::lock_guard<std::mutex> lock(mutex_);
  socket_.close();
  buffer_.clear();
}

bool Client::connected() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return socket_.isOpen();
}

std::uint64_t Client::staleReplies() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stale_;
}

Response Client::call(Request request) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!socket_.isOpen()) {
    connectOnceLocked();
  }
  request.transaction_id = next_id_;
  next_id_ = static_cast<std::uint16_t>(next_id_ == 0xFFFF ? 1 : next_id_ + 1);
  const std::vector<std::uint8_t> frame = FrameCodec::encodeRequest(request);
  bool timed_out = false;
  try {
    socket_.sendAll(frame.data(), frame.size(), options_.reply_timeout);
    const auto deadline = std::chrono::steady_clock::now() + options_.reply_timeout;
    std::uint8_t chunk[2048];
    for (;;) {
      Response reply;
      std::size_t used = 0;
      while ((used = FrameCodec::decodeResponse(buffer_.data(), buffer_.size(), &reply)) > 0) {
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(used));
        if (reply.transaction_id == request.transaction_id) {
          if (reply.reg != request.reg) {
            throw ProtocolError("xarm reply to transaction " +
                                std::to_string(reply.transaction_id) + " is for register " +
                                std::to_string(reply.reg) + ", the request was " +
                                std::to_string(request.reg));
          }
          return reply;
        }
        ++stale_;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) {
        timed_out = true;
        throw ConnectionError("xarm connection to " + socket_.peer() + ": no reply to register " +
                              std::to_string(request.reg) + " within " +
                              std::to_string(options_.reply_timeout.count()) + " ms");
      }
      const std::size_t n = socket_.receiveSome(chunk, sizeof(chunk), left);
      buffer_.insert(buffer_.end(), chunk, chunk + n);
    }
  } catch (const ProtocolError&) {
    socket_.close();
    buffer_.clear();
    throw;
  } catch (const ConnectionError&) {
    // A timeout keeps the connection (a late reply is recognised by its id);
    // anything else leaves it unusable.
    if (!timed_out) {
      socket_.close();
      buffer_.clear();
    }
    throw;
  }
}

}  // namespace xarm
}  // namespace coder
