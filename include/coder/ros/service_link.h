#pragma once

#include <ros/ros.h>

#include <algorithm>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>

#include "coder/core/error.h"

namespace coder {
namespace bridge {

/// One persistent connection to a service, for callers that call it at step
/// rate: no master lookup and no new TCP connection per call (a connection
/// per call left thousands of sockets in TIME_WAIT and made calls fail under
/// load). A failed call (the server restarted, the connection broke)
/// reconnects and is retried with backoff until `retry_s` has passed, so the
/// server must tolerate a repeated request (xarm/step answers a repeated
/// sequence number from its last reply). Safe to call from several threads
/// (calls are serialised).
template <class Srv>
class ServiceLink {
 public:
  /// @param name service name, resolved like ros::service::call's
  /// @param retry_s [s] how long a failing call is retried before it throws
  ///        (0: one attempt; the next call reconnects)
  ServiceLink(std::string name, double retry_s) : name_(std::move(name)), retry_s_(retry_s) {}

  /// Calls the service, retrying as above.
  /// @throws Error naming the service when it did not answer within retry_s,
  ///         or when ROS shuts down meanwhile.
  void call(Srv* srv) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(retry_s_);
    double backoff = 0.05;  // [s]
    while (true) {
      if (!client_ || !client_.isValid()) {
        client_ = ros::NodeHandle().serviceClient<Srv>(name_, /*persistent=*/true);
      }
      if (client_.call(*srv)) {
        return;
      }
      client_.shutdown();
      client_ = ros::ServiceClient();
      if (!ros::ok()) {
        throw Error("shutting down during a call to " + name_);
      }
      if (ros::WallTime::now() > deadline) {
        std::ostringstream msg;
        msg << name_ << " did not answer";
        if (retry_s_ > 0.0) {
          msg << " for " << retry_s_ << " s";
        }
        msg << ": is its node running?";
        throw Error(msg.str());
      }
      ROS_WARN_STREAM_THROTTLE(5.0, name_ << " did not answer; reconnecting and retrying");
      ros::WallDuration(backoff).sleep();
      backoff = std::min(1.0, backoff * 2);
    }
  }

 private:
  std::string name_;
  double retry_s_;
  std::mutex mutex_;
  ros::ServiceClient client_;
};

}  // namespace bridge
}  // namespace coder
