// The teleop node fed js_event records through a FIFO: it waits for a missing
// device, then moves the simulated arm while the deadman is held, sends one
// zero action at release and reports button presses on teleop/command.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <coder/ArmState.h>
#include <coder/TeleopCommand.h>
#include <sensor_msgs/Joy.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "coder/teleop/joystick_state.h"
#include "rostest_util.h"

namespace {

using coder::rostest_util::sendJoystickEvent;
using coder::rostest_util::waitFor;

using coder::teleop::JoystickEvent;

class Listener {
 public:
  explicit Listener(ros::NodeHandle& nh)
      : state_(nh.subscribe("xarm/state", 10, &Listener::onState, this)),
        command_(nh.subscribe("teleop/command", 100, &Listener::onCommand, this)),
        joy_(nh.subscribe("joy", 100, &Listener::onJoy, this)) {}
  coder::ArmState state() {
    std::lock_guard<std::mutex> lock(mutex_);
    return state_msg_;
  }
  std::vector<coder::TeleopCommand> commands() {
    std::lock_guard<std::mutex> lock(mutex_);
    return commands_;
  }
  ros::WallTime lastState() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_state_;
  }
  bool connected() const { return command_.getNumPublishers() > 0; }
  int joys() {
    std::lock_guard<std::mutex> lock(mutex_);
    return joys_;
  }

 private:
  void onState(const coder::ArmState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    state_msg_ = *m;
    last_state_ = ros::WallTime::now();
  }
  void onCommand(const coder::TeleopCommand::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.push_back(*m);
  }
  void onJoy(const sensor_msgs::Joy::ConstPtr&) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++joys_;
  }
  std::mutex mutex_;
  coder::ArmState state_msg_;
  ros::WallTime last_state_;
  std::vector<coder::TeleopCommand> commands_;
  int joys_ = 0;
  ros::Subscriber state_, command_, joy_;
};

TEST(TeleopNode, DrivesTheArmWhileTheDeadmanIsHeld) {
  ros::NodeHandle nh;
  std::string device;  // the FIFO the launch file gives the teleop node too
  ASSERT_TRUE(ros::param::get("~device", device)) << "the test needs ~device";
  Listener listen(nh);
  ASSERT_TRUE(ros::service::waitForService("xarm/step", ros::Duration(60)));
  ASSERT_TRUE(waitFor([&] { return listen.state().header.stamp.toSec() > 0; }, 20.0));
  // The node is up although its device does not exist yet; now it appears.
  ASSERT_EQ(::mkfifo(device.c_str(), 0600), 0) << device;
  const int fd = ::open(device.c_str(), O_WRONLY);  // blocks until the node opens it
  ASSERT_GE(fd, 0);
  ASSERT_TRUE(waitFor([&] { return listen.connected(); }, 20.0))
      << "no publisher on teleop/command";
  const double x0 = listen.state().ee_position.x;

  sendJoystickEvent(fd, JoystickEvent::kButton, 4, 1);     // LB deadman
  sendJoystickEvent(fd, JoystickEvent::kAxis, 1, -32767);  // left stick forward: +x
  ASSERT_TRUE(waitFor([&] { return listen.state().ee_position.x > x0 + 0.04; }, 20.0))
      << "the arm did not move forward: x " << listen.state().ee_position.x << " from " << x0;
  sendJoystickEvent(fd, JoystickEvent::kButton, 4, 0);  // release
  ASSERT_TRUE(waitFor(
      [&] {
        const auto c = listen.commands();
        return !c.empty() && !c.back().deadman;
      },
      10.0));
  const auto commands = listen.commands();
  EXPECT_TRUE(std::any_of(commands.begin(), commands.end(), [](const coder::TeleopCommand& c) {
    return c.deadman && std::abs(c.action.dx - 1.0F) < 1e-3F;
  })) << "no command with the deadman held and the stick forward";
  EXPECT_FLOAT_EQ(commands.back().action.dx, 0.0F);  // the one zero action at release
  // With the deadman released no more steps come: the state falls quiet and
  // the arm stays where it is.
  ASSERT_TRUE(
      waitFor([&] { return (ros::WallTime::now() - listen.lastState()).toSec() > 0.3; }, 10.0));
  const double x1 = listen.state().ee_position.x;
  waitFor([] { return false; }, 0.5);
  EXPECT_NEAR(listen.state().ee_position.x, x1, 0.005);
  const std::size_t released = listen.commands().size();
  EXPECT_EQ(released, commands.size());  // nothing more without the deadman

  sendJoystickEvent(fd, JoystickEvent::kButton, 1, 1);  // B: success
  ASSERT_TRUE(waitFor(
      [&] {
        const auto c = listen.commands();
        return c.size() > released && c.back().success;
      },
      10.0));
  EXPECT_GT(listen.joys(), 0);
  ::close(fd);
  std::remove(device.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return coder::rostest_util::runTests(argc, argv, "test_teleop_node");
}
