#pragma once

// Helpers shared by the rostest node tests: polling with a deadline, calling
// the arm's step service, and writing joystick events to a fake device.

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <unistd.h>

#include <coder/Step.h>

#include <array>
#include <cstdint>
#include <functional>

#include "coder/teleop/joystick_state.h"

namespace coder {
namespace rostest_util {

/// Polls `condition` every `poll_s` until it holds or `seconds` (wall time)
/// have passed or ROS shuts down; @return whether it holds at the end.
inline bool waitFor(const std::function<bool()>& condition, double seconds, double poll_s = 0.02) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < deadline && ros::ok()) {
    if (condition()) {
      return true;
    }
    ros::WallDuration(poll_s).sleep();
  }
  return condition();
}

/// Calls `xarm/step` (a failed call is a test failure) and returns the reply.
inline coder::Step::Response step(float dx, float dy, float dz, float gripper,
                                  std::uint64_t sequence = 0) {
  coder::Step srv;
  srv.request.sequence = sequence;
  srv.request.action.dx = dx;
  srv.request.action.dy = dy;
  srv.request.action.dz = dz;
  srv.request.action.gripper = gripper;
  EXPECT_TRUE(ros::service::call("xarm/step", srv));
  return srv.response;
}

/// Writes one Linux joystick event (as the kernel would) to `fd`.
inline void sendJoystickEvent(int fd, std::uint8_t type, std::uint8_t number, std::int16_t value) {
  teleop::JoystickEvent e;
  e.type = type;
  e.number = number;
  e.value = value;
  std::array<std::uint8_t, teleop::JoystickEvent::kSize> bytes{};
  e.encode(bytes.data());
  ASSERT_EQ(::write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
}

/// gtest main body of a rostest node: ROS init, `spinner_threads` spinning
/// threads, all tests.
inline int runTests(int argc, char** argv, const char* node_name, int spinner_threads = 1) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node_name);
  ros::AsyncSpinner spinner(spinner_threads);
  spinner.start();
  return RUN_ALL_TESTS();
}

}  // namespace rostest_util
}  // namespace coder
